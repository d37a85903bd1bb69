// The servo bus on the emulator's pty at 115200 baud with wire pacing (each byte takes 10 bits
// / baud to arrive and to be answered, as on a UART), against the bytes' wire time:
//   command cycle: one S_JOG for 9 servos, until the emulator has applied it: 44 bytes;
//   read cycle:    9 x RAM_READ of the position (9 + 13 bytes each): 198 bytes;
//   state read:    9 x RAM_READ of RAM 48..59, what the actuator reads (9 + 23 bytes each).
// `ratio` = measured / wire time (the goal is <= 1.5). The emulator answers with no processing
// delay; a real servo adds its own (docs/servo.md).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

#include "graspkit/herkulex/bus.hpp"
#include "graspkit/herkulex/codec.hpp"
#include "graspkit/herkulex/emulator.hpp"
#include "graspkit/herkulex/serial_port.hpp"

namespace hx = graspkit::herkulex;

namespace {

constexpr int kBaud = 115200;

struct Rig {
  hx::Emulator emulator{{.servo_count = 9, .baud = kBaud, .wire_pacing = true}};
  std::unique_ptr<hx::Bus> bus;
  Rig() {
    emulator.start();
    bus = std::make_unique<hx::Bus>(std::make_unique<hx::SerialPort>(emulator.port_path(), kBaud),
                                    hx::BusOptions{0.1, 0});
    bus->send(hx::encode_torque(hx::kBroadcastId, hx::kTorqueOn));
  }
};

Rig& rig() {
  static Rig r;
  return r;
}

void report(benchmark::State& state, double seconds, std::size_t bytes) {
  const double per = seconds / static_cast<double>(state.iterations());
  const double wire = hx::Bus::wire_time_s(bytes, kBaud);
  state.counters["measured_ms"] = per * 1e3;
  state.counters["wire_ms"] = wire * 1e3;
  state.counters["ratio"] = per / wire;
}

// CPU baseline in the same process: encoding the 9-servo S_JOG that a command cycle sends. The
// cycles themselves are judged against the bytes' wire time (their counters), not this.
void BM_Baseline_EncodeSJog(benchmark::State& state) {
  std::vector<hx::JogEntry> entries;
  for (std::uint8_t id = 1; id <= 9; ++id) entries.push_back({static_cast<std::uint16_t>(500 + id), 0, id, 0});
  for (auto _ : state) benchmark::DoNotOptimize(hx::encode_s_jog(45, entries));
}
BENCHMARK(BM_Baseline_EncodeSJog);

void BM_CommandCycle(benchmark::State& state) {
  Rig& r = rig();
  std::vector<hx::JogEntry> e;
  for (int id = 1; id <= 9; ++id) e.push_back({512, 0, std::uint8_t(id), 0});
  double total = 0, writing = 0;
  std::size_t bytes = 0;
  int k = 0;
  for (auto _ : state) {
    for (auto& j : e) j.value = std::uint16_t(500 + (k % 2) * 20);
    ++k;
    const auto packet = hx::encode_s_jog(10, e);
    const std::size_t before = r.emulator.stats().s_jogs;
    const auto t0 = std::chrono::steady_clock::now();
    r.bus->send(packet);
    writing += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    while (r.emulator.stats().s_jogs == before) std::this_thread::yield();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bytes = packet.size();
  }
  report(state, total, bytes);
  // The host's own share: encoding aside, the write(2) into the tty buffer.
  state.counters["write_us"] = writing / static_cast<double>(state.iterations()) * 1e6;
}
BENCHMARK(BM_CommandCycle)->Unit(benchmark::kMillisecond)->UseRealTime();

void read_cycle(benchmark::State& state, std::uint8_t addr, std::uint8_t len) {
  Rig& r = rig();
  double total = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint8_t id = 1; id <= 9; ++id) {
      auto ack = r.bus->ram_read(id, addr, len);
      if (!ack) state.SkipWithError("no answer");
      benchmark::DoNotOptimize(ack);
    }
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  report(state, total, 9 * (9 + 11 + std::size_t(len)));
}

void BM_ReadPositions(benchmark::State& state) {
  read_cycle(state, hx::ram::kCalibratedPosition, 2);
}
BENCHMARK(BM_ReadPositions)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadState(benchmark::State& state) { read_cycle(state, hx::ram::kStatusError, 12); }
BENCHMARK(BM_ReadState)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
