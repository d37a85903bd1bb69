#pragma once
// A HerkuleX bus emulator on a pseudo-terminal, for tests and for trying the driver without a
// hand. The driver opens port_path() like any serial port; a thread answers as N servos would:
//   - RAM (74 bytes) and EEP (54 bytes) registers, RAM loaded from EEP at start and on REBOOT;
//     model numbers in EEP 0/1; ROLLBACK restores factory EEP (id 0xFD unless skipped);
//   - ACK policy (RAM 1): none / reads only / all; STAT always answers; broadcasts get no answer
//     except STAT (every servo answers, in id order: collisions are not modelled);
//   - a request with a bad checksum or garbage sets status_error 0x08 (invalid packet) and
//     status_detail 0x04 / 0x20 on the servo(s) addressed; an unknown command 0x08, a register
//     range overrun 0x10;
//   - JOGs move only with torque on (0x60); the position moves linearly from where it is to the
//     goal over the playtime (scaled by time_scale), with status_detail moving / in position;
//     read-back positions of 0101/0201 models carry stray bits 0x6000, as real ones do (drivers
//     must mask to 10 bits); the raw temperature is a room value (0x6F, about 25 C);
//   - torque on holds the current position; an error bit in the torque policy (overload, driver
//     fault, voltage, temperature) releases torque and latches it until RAM 48 is cleared.
// With wire pacing on, bytes take 10 bits / baud to arrive and to be answered, as on a UART.
//
// Faults, per servo, take effect when injected (thread-safe):
//   kNoAnswer        the servo obeys but its answers are lost (a broken TX wire);
//   kCorruptChecksum its next `count` answers (0: all) carry a wrong cs1;
//   kDelayedBytes    its answers come in two halves, `delay_s` apart;
//   kOverload        status_error 0x10 now: torque released and latched off;
//   kVoltageDrop     input voltage falls to `volts`, status_error 0x01: torque released;
//   kStatOnly        it answers STAT but no read (EEP_READ, RAM_READ): half a working line.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "graspkit/herkulex/protocol.hpp"

namespace graspkit::herkulex {

struct EmulatorOptions {
  int servo_count = 9;
  int first_id = 1;  // ids first_id .. first_id + servo_count - 1
  std::string model = "DRS-0201";
  int baud = 115200;  // for wire pacing only (a pty has no baud)
  bool wire_pacing = false;
  double time_scale = 1.0;  // servo motion runs this many times faster than real time
  int initial_count = -1;   // -1: the model's centre
  double volts = 7.4;
};

enum class FaultKind {
  kNoAnswer,
  kCorruptChecksum,
  kDelayedBytes,
  kOverload,
  kVoltageDrop,
  kStatOnly
};
const char* to_string(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kNoAnswer;
  int count = 0;          // kCorruptChecksum: answers to corrupt, 0 = all
  double delay_s = 0.01;  // kDelayedBytes
  double volts = 5.0;     // kVoltageDrop
};

struct EmulatorStats {
  std::size_t packets = 0;  // valid packets received
  std::size_t answers = 0;
  std::size_t discarded_bytes = 0;  // garbage / bad checksums seen
  std::size_t s_jogs = 0;
  std::size_t torque_off_writes = 0;  // RAM_WRITE of torque free/brake, any id
  std::size_t broadcast_torque_off = 0;
};

class Emulator {
 public:
  explicit Emulator(EmulatorOptions options = {});
  ~Emulator();  // stops the thread
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  const std::string& port_path() const { return slave_path_; }
  void start();  // runs the bus in its own thread
  void stop();

  void inject(int id, const Fault& fault);
  void clear_faults(int id);

  // Register access for tests (thread-safe). Positions are computed at the call time.
  std::uint8_t ram(int id, std::uint8_t addr);
  std::uint16_t ram16(int id, std::uint8_t addr);
  std::uint8_t eep(int id, std::uint8_t addr);
  bool torque_on(int id);
  int position(int id);  // counts, unmasked
  int goal(int id);
  void set_position(int id, int count);
  EmulatorStats stats();
  std::vector<int> ids() const;

 private:
  struct Impl;
  void run();

  EmulatorOptions options_;
  int master_ = -1;
  int slave_ = -1;  // kept open so the pty never hangs up between driver sessions
  std::string slave_path_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspkit::herkulex
