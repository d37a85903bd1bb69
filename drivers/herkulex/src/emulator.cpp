#include "graspkit/herkulex/emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <stdexcept>

#include "graspkit/herkulex/codec.hpp"
#include "graspkit/herkulex/servo_map.hpp"
#include "graspkit/herkulex/stream_parser.hpp"

namespace graspkit::herkulex {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kTorquePolicyDefault = error_bit::kInputVoltage | error_bit::kTemperature |
                                              error_bit::kOverload | error_bit::kDriverFault;
// Real DRS-0101/0201 position read-backs carry bits 13 and 14 (raw 0x621F for count 543); a
// driver that masked only some of them would pass here and read 25119 on hardware.
constexpr std::uint16_t kStrayBits = 0x6000;
// Raw temperature at room temperature. The DRS tables put raw 0x3C near -3 C and the factory
// maximum-temperature limit 0xDF at 85 C; between the two about 0.54 C per count, so about 25 C
// is raw 0x6F.
constexpr std::uint8_t kRoomTemperatureRaw = 0x6F;

struct Servo {
  std::uint8_t id = 0;
  ModelSpec model;
  std::array<std::uint8_t, eep::kSize> eep{};
  std::array<std::uint8_t, ram::kSize> ram{};
  double pos = 0;  // counts, continuous
  double from = 0, to = 0;
  Clock::time_point t0{};
  double duration_s = 0;  // motion time at time_scale 1
  bool moving = false;
  std::vector<Fault> faults;
  int corrupt_left = 0;

  bool has(FaultKind k) const {
    return std::any_of(faults.begin(), faults.end(), [k](const Fault& f) { return f.kind == k; });
  }
  const Fault* find(FaultKind k) const {
    for (const Fault& f : faults) {
      if (f.kind == k) return &f;
    }
    return nullptr;
  }
  void put16(std::uint8_t addr, int v) {
    ram[addr] = std::uint8_t(v & 0xFF);
    ram[addr + 1] = std::uint8_t((v >> 8) & 0xFF);
  }
};

void factory_eep(Servo& s, const std::pair<std::uint8_t, std::uint8_t>& numbers, bool keep_id,
                 bool keep_baud) {
  const std::uint8_t id = s.eep[eep::kId];
  const std::uint8_t baud = s.eep[eep::kBaudRate];
  s.eep.fill(0);
  s.eep[eep::kModelNo1] = numbers.first;
  s.eep[eep::kModelNo2] = numbers.second;
  s.eep[eep::kBaudRate] = keep_baud ? baud : baud_code(115200);
  s.eep[eep::kId] = keep_id ? id : kFactoryId;
  s.eep[eep::kAckPolicy] = kAckReads;
  s.eep[eep::kRamMirrorOffset + ram::kAlarmLedPolicy] = 0x7F;
  s.eep[eep::kRamMirrorOffset + ram::kTorquePolicy] = kTorquePolicyDefault;
}

void load_ram(Servo& s) {
  s.ram.fill(0);
  for (std::size_t a = 0; a + eep::kRamMirrorOffset < eep::kSize; ++a) {
    s.ram[a] = s.eep[a + eep::kRamMirrorOffset];
  }
  s.id = s.ram[ram::kId];
  s.moving = false;
  s.to = s.from = s.pos;
}

}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNoAnswer:
      return "no_answer";
    case FaultKind::kCorruptChecksum:
      return "corrupt_checksum";
    case FaultKind::kDelayedBytes:
      return "delayed_bytes";
    case FaultKind::kOverload:
      return "overload";
    case FaultKind::kVoltageDrop:
      return "voltage_drop";
    case FaultKind::kStatOnly:
      return "stat_only";
  }
  return "?";
}

struct Emulator::Impl {
  EmulatorOptions options;
  std::vector<Servo> servos;
  StreamParser parser;
  EmulatorStats stats;
  struct Out {
    Clock::time_point at;
    Bytes bytes;
  };
  std::deque<Out> out;
  Clock::time_point rx_free{}, tx_free{};

  double wire_s(std::size_t n) const {
    return options.wire_pacing ? 10.0 * double(n) / options.baud : 0.0;
  }

  Servo* by_id(int id) {
    for (Servo& s : servos) {
      if (s.id == id) return &s;
    }
    return nullptr;
  }

  void update(Servo& s, Clock::time_point now) {
    if (s.moving) {
      const double t = std::chrono::duration<double>(now - s.t0).count() * options.time_scale;
      const double frac = s.duration_s <= 0 ? 1.0 : std::min(1.0, t / s.duration_s);
      s.pos = s.from + (s.to - s.from) * frac;
      if (frac >= 1.0) s.moving = false;
    }
    const int count = static_cast<int>(std::lround(s.pos));
    s.put16(ram::kCalibratedPosition, count);
    s.put16(ram::kAbsolutePosition, count);
    s.put16(ram::kDesiredTrajectoryPosition,
            static_cast<int>(std::lround(s.moving ? s.pos : s.to)));
    std::uint8_t& d = s.ram[ram::kStatusDetail];
    d &= ~(detail_bit::kMoving | detail_bit::kInPosition | detail_bit::kMotorOn);
    if (s.moving) d |= detail_bit::kMoving;
    if (!s.moving && std::abs(s.pos - s.to) < 1.0) d |= detail_bit::kInPosition;
    if (s.ram[ram::kTorqueControl] == kTorqueOn) d |= detail_bit::kMotorOn;
  }

  // An error bit named by the torque policy releases torque and latches it off.
  void apply_policy(Servo& s, Clock::time_point now) {
    if ((s.ram[ram::kStatusError] & s.ram[ram::kTorquePolicy]) == 0) return;
    update(s, now);
    s.ram[ram::kTorqueControl] = kTorqueFree;
    s.moving = false;
    s.to = s.from = s.pos;
    update(s, now);
  }

  void flag(Servo& s, std::uint8_t error, std::uint8_t detail) {
    s.ram[ram::kStatusError] |= error;
    s.ram[ram::kStatusDetail] |= detail;
  }

  void answer(Servo& s, std::uint8_t cmd, Bytes data, Clock::time_point now) {
    update(s, now);
    data.push_back(s.ram[ram::kStatusError]);
    data.push_back(s.ram[ram::kStatusDetail]);
    if (s.has(FaultKind::kNoAnswer)) return;
    if (s.has(FaultKind::kStatOnly) && cmd != static_cast<std::uint8_t>(Cmd::kStat)) return;
    Bytes bytes = encode(s.id, cmd | kAckBit, data);
    if (s.has(FaultKind::kCorruptChecksum)) {
      const Fault* f = s.find(FaultKind::kCorruptChecksum);
      if (f->count == 0 || s.corrupt_left > 0) {
        bytes[5] ^= 0x02;
        if (s.corrupt_left > 0 && --s.corrupt_left == 0) {
          std::erase_if(s.faults,
                        [](const Fault& x) { return x.kind == FaultKind::kCorruptChecksum; });
        }
      }
    }
    const Clock::time_point start = std::max(now, tx_free);
    tx_free = start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(wire_s(bytes.size())));
    ++stats.answers;
    if (const Fault* f = s.find(FaultKind::kDelayedBytes)) {
      const std::size_t half = bytes.size() / 2;
      out.push_back({tx_free, Bytes(bytes.begin(), bytes.begin() + static_cast<long>(half))});
      out.push_back({tx_free + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(f->delay_s)),
                     Bytes(bytes.begin() + static_cast<long>(half), bytes.end())});
      std::stable_sort(out.begin(), out.end(),
                       [](const Out& a, const Out& b) { return a.at < b.at; });
    } else {
      out.push_back({tx_free, std::move(bytes)});
    }
  }

  void jog(Servo& s, const JogEntry& e, double playtime_s, Clock::time_point now) {
    if (e.set & jog_set::kInvalid) return;
    update(s, now);
    s.ram[ram::kLed] = (e.set >> 2) & 0x07;
    if (s.ram[ram::kTorqueControl] != kTorqueOn) return;  // free or brake: JOGs are ignored
    if (e.set & jog_set::kStop) {
      s.moving = false;
      s.to = s.from = s.pos;
      return;
    }
    if (e.set & jog_set::kTurnMode) return;  // continuous rotation is not emulated
    const int goal = e.value & 0x7FFF;
    if (goal > s.model.max_count) {
      flag(s, error_bit::kPositionLimit, 0);
      return;
    }
    s.put16(ram::kAbsoluteGoalPosition, goal);
    s.from = s.pos;
    s.to = goal;
    s.t0 = now;
    s.duration_s = playtime_s;
    s.moving = true;
    update(s, now);
  }

  void write_regs(Servo& s, bool is_ram, const Packet& p, Clock::time_point now) {
    if (p.data.size() < 2 || p.data.size() != std::size_t(p.data[1]) + 2) {
      flag(s, error_bit::kInvalidPacket, detail_bit::kUnknownCommand);
      return;
    }
    const std::size_t addr = p.data[0], len = p.data[1];
    const std::size_t limit = is_ram ? std::size_t(ram::kLed) + 1 : eep::kSize;
    if (addr + len > limit) {
      flag(s, error_bit::kInvalidPacket, detail_bit::kRangeExceeded);
      return;
    }
    update(s, now);
    const bool latched = (s.ram[ram::kStatusError] & s.ram[ram::kTorquePolicy]) != 0;
    for (std::size_t i = 0; i < len; ++i) {
      const std::size_t a = addr + i;
      const std::uint8_t v = p.data[2 + i];
      if (!is_ram) {
        s.eep[a] = v;
        continue;
      }
      if (a == ram::kTorqueControl) {
        if (v != kTorqueOn) {
          ++stats.torque_off_writes;
          if (p.id == kBroadcastId) ++stats.broadcast_torque_off;
          s.moving = false;
          s.to = s.from = s.pos;
          s.ram[a] = v;
        } else if (!latched || (addr <= ram::kStatusError && ram::kStatusError < addr + len)) {
          if (s.ram[a] != kTorqueOn) {  // torque on holds where the servo is
            s.moving = false;
            s.to = s.from = s.pos;
          }
          s.ram[a] = v;
        }
        continue;
      }
      if (a == ram::kStatusDetail) {
        // Only the latched diagnostic bits are writable; moving/in-position/motor-on are state.
        s.ram[a] =
            (s.ram[a] & (detail_bit::kMoving | detail_bit::kInPosition | detail_bit::kMotorOn)) |
            (v & ~(detail_bit::kMoving | detail_bit::kInPosition | detail_bit::kMotorOn));
        continue;
      }
      s.ram[a] = v;
      if (a == ram::kId) s.id = v;
    }
    if (is_ram) {
      // A voltage fault that persists sets its bit again at once.
      if (const Fault* f = s.find(FaultKind::kVoltageDrop)) {
        (void)f;
        s.ram[ram::kStatusError] |= error_bit::kInputVoltage;
      }
      apply_policy(s, now);
    }
  }

  void read_regs(Servo& s, bool is_ram, const Packet& p, Clock::time_point now) {
    if (p.data.size() != 2) {
      flag(s, error_bit::kInvalidPacket, detail_bit::kUnknownCommand);
      return;
    }
    const std::size_t addr = p.data[0], len = p.data[1];
    const std::size_t size = is_ram ? ram::kSize : eep::kSize;
    if (addr + len > size || len > kMaxPacketSize - 13) {
      flag(s, error_bit::kInvalidPacket, detail_bit::kRangeExceeded);
      return;
    }
    update(s, now);
    Bytes data{std::uint8_t(addr), std::uint8_t(len)};
    for (std::size_t i = 0; i < len; ++i) {
      std::uint8_t v = is_ram ? s.ram[addr + i] : s.eep[addr + i];
      const bool pos_msb = is_ram && (addr + i == ram::kCalibratedPosition + 1 ||
                                      addr + i == ram::kAbsolutePosition + 1);
      if (pos_msb && s.model.position_mask == 0x03FF) v |= kStrayBits >> 8;
      data.push_back(v);
    }
    const bool ack = s.ram[ram::kAckPolicy] >= kAckReads;
    if (ack) answer(s, p.cmd, std::move(data), now);
  }

  void handle(const Packet& p, Clock::time_point now) {
    ++stats.packets;
    const bool broadcast = p.id == kBroadcastId;
    const auto cmd = p.cmd;
    if (cmd == std::uint8_t(Cmd::kSJog) || cmd == std::uint8_t(Cmd::kIJog)) {
      ++stats.s_jogs;
      const bool s_jog = cmd == std::uint8_t(Cmd::kSJog);
      auto entries = s_jog ? decode_s_jog(p) : decode_i_jog(p);
      if (!entries) {
        for (Servo& s : servos) {
          if (broadcast || s.id == p.id)
            flag(s, error_bit::kInvalidPacket, detail_bit::kUnknownCommand);
        }
        return;
      }
      for (const JogEntry& e : *entries) {
        if (Servo* s = by_id(e.id)) jog(*s, e, e.playtime * kTickS, now);
      }
      for (Servo& s : servos) {
        if (!broadcast && s.id == p.id && s.ram[ram::kAckPolicy] == kAckAll)
          answer(s, cmd, {}, now);
      }
      return;
    }
    for (Servo& s : servos) {
      if (!broadcast && s.id != p.id) continue;
      switch (cmd) {
        case std::uint8_t(Cmd::kStat):
          answer(s, cmd, {}, now);
          continue;
        case std::uint8_t(Cmd::kRamRead):
        case std::uint8_t(Cmd::kEepRead):
          if (!broadcast) read_regs(s, cmd == std::uint8_t(Cmd::kRamRead), p, now);
          continue;
        case std::uint8_t(Cmd::kRamWrite):
        case std::uint8_t(Cmd::kEepWrite):
          write_regs(s, cmd == std::uint8_t(Cmd::kRamWrite), p, now);
          break;
        case std::uint8_t(Cmd::kRollback):
          if (p.data.size() == 2) {
            factory_eep(s, {s.eep[eep::kModelNo1], s.eep[eep::kModelNo2]}, p.data[0] != 0,
                        p.data[1] != 0);
          }
          break;
        case std::uint8_t(Cmd::kReboot):
          update(s, now);
          load_ram(s);
          update(s, now);
          break;
        default:
          flag(s, error_bit::kInvalidPacket, detail_bit::kUnknownCommand);
          continue;
      }
      if (!broadcast && s.ram[ram::kAckPolicy] == kAckAll) answer(s, cmd, {}, now);
    }
  }

  void discarded(const ParseEvent& e) {
    stats.discarded_bytes += e.discarded;
    for (Servo& s : servos) {
      if (e.bad_checksum_id >= 0) {
        if (e.bad_checksum_id == s.id || e.bad_checksum_id == kBroadcastId) {
          flag(s, error_bit::kInvalidPacket, detail_bit::kChecksumError);
        }
      } else {
        flag(s, error_bit::kInvalidPacket, detail_bit::kGarbage);
      }
    }
  }
};

Emulator::Emulator(EmulatorOptions options) : options_(std::move(options)), impl_(new Impl) {
  const auto model = model_by_name(options_.model);
  const auto numbers = model_numbers(options_.model);
  if (!model || !numbers)
    throw std::invalid_argument("emulator: unknown servo model " + options_.model);
  if (options_.servo_count < 1 || options_.first_id < 0 ||
      options_.first_id + options_.servo_count - 1 > kMaxServoId) {
    throw std::invalid_argument("emulator: ids " + std::to_string(options_.first_id) + ".." +
                                std::to_string(options_.first_id + options_.servo_count - 1) +
                                " are not within 0..253");
  }
  impl_->options = options_;
  for (int i = 0; i < options_.servo_count; ++i) {
    Servo s;
    s.model = *model;
    s.eep[eep::kId] = std::uint8_t(options_.first_id + i);
    factory_eep(s, *numbers, true, false);
    s.pos = options_.initial_count >= 0 ? options_.initial_count : model->center_count;
    load_ram(s);
    s.ram[ram::kVoltage] = std::uint8_t(std::lround(options_.volts / 0.074));
    s.ram[ram::kTemperature] = kRoomTemperatureRaw;
    impl_->update(s, Clock::now());
    impl_->servos.push_back(s);
  }
  char name[256] = {};
  if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("emulator: openpty: ") + std::strerror(errno));
  }
  slave_path_ = name;
  termios tio{};
  tcgetattr(slave_, &tio);
  cfmakeraw(&tio);
  tcsetattr(slave_, TCSANOW, &tio);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  fcntl(master_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_, F_SETFD, FD_CLOEXEC);
}

Emulator::~Emulator() {
  stop();
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
}

void Emulator::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void Emulator::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void Emulator::run() {
  std::array<std::uint8_t, 512> buf{};
  while (!stop_) {
    int wait_ms = 2;
    {
      std::lock_guard lock(mutex_);
      if (!impl_->out.empty()) {
        const auto dt = impl_->out.front().at - Clock::now();
        wait_ms =
            std::clamp(static_cast<int>(std::chrono::duration<double>(dt).count() * 1000), 0, 2);
      }
    }
    pollfd pfd{master_, POLLIN, 0};
    const int r = ::poll(&pfd, 1, wait_ms);
    if (r > 0 && (pfd.revents & POLLIN)) {
      const ssize_t n = ::read(master_, buf.data(), buf.size());
      if (n > 0) {
        auto now = Clock::now();
        if (options_.wire_pacing) {
          std::unique_lock lock(mutex_);
          impl_->rx_free = std::max(now, impl_->rx_free) +
                           std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(impl_->wire_s(std::size_t(n))));
          const auto until = impl_->rx_free;
          lock.unlock();
          std::this_thread::sleep_until(until);
          now = Clock::now();
        }
        std::lock_guard lock(mutex_);
        impl_->parser.feed(std::span<const std::uint8_t>(buf.data(), std::size_t(n)));
        while (auto e = impl_->parser.next()) {
          if (e->kind == ParseEvent::Kind::kPacket) {
            impl_->handle(e->packet, now);
          } else {
            impl_->discarded(*e);
          }
        }
      }
    }
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    while (!impl_->out.empty() && impl_->out.front().at <= now) {
      const Bytes& b = impl_->out.front().bytes;
      [[maybe_unused]] const ssize_t w = ::write(master_, b.data(), b.size());
      impl_->out.pop_front();
    }
  }
}

void Emulator::inject(int id, const Fault& fault) {
  std::lock_guard lock(mutex_);
  Servo* s = impl_->by_id(id);
  if (!s) throw std::invalid_argument("emulator: no servo with id " + std::to_string(id));
  const auto now = Clock::now();
  switch (fault.kind) {
    case FaultKind::kOverload:
      impl_->update(*s, now);
      s->ram[ram::kStatusError] |= error_bit::kOverload;
      impl_->apply_policy(*s, now);
      return;
    case FaultKind::kVoltageDrop:
      impl_->update(*s, now);
      s->ram[ram::kVoltage] = std::uint8_t(std::clamp(std::lround(fault.volts / 0.074), 0L, 255L));
      s->ram[ram::kStatusError] |= error_bit::kInputVoltage;
      s->faults.push_back(fault);
      impl_->apply_policy(*s, now);
      return;
    case FaultKind::kCorruptChecksum:
      s->corrupt_left = fault.count;
      break;
    default:
      break;
  }
  s->faults.push_back(fault);
}

void Emulator::clear_faults(int id) {
  std::lock_guard lock(mutex_);
  if (Servo* s = impl_->by_id(id)) {
    s->faults.clear();
    s->corrupt_left = 0;
  }
}

namespace {
Servo& must(Servo* s, int id) {
  if (!s) throw std::invalid_argument("emulator: no servo with id " + std::to_string(id));
  return *s;
}
}  // namespace

std::uint8_t Emulator::ram(int id, std::uint8_t addr) {
  std::lock_guard lock(mutex_);
  Servo& s = must(impl_->by_id(id), id);
  impl_->update(s, Clock::now());
  return s.ram.at(addr);
}

std::uint16_t Emulator::ram16(int id, std::uint8_t addr) {
  std::lock_guard lock(mutex_);
  Servo& s = must(impl_->by_id(id), id);
  impl_->update(s, Clock::now());
  return std::uint16_t(s.ram.at(addr) | (s.ram.at(addr + 1u) << 8));
}

std::uint8_t Emulator::eep(int id, std::uint8_t addr) {
  std::lock_guard lock(mutex_);
  return must(impl_->by_id(id), id).eep.at(addr);
}

bool Emulator::torque_on(int id) { return ram(id, ram::kTorqueControl) == kTorqueOn; }

int Emulator::position(int id) { return ram16(id, ram::kCalibratedPosition); }

int Emulator::goal(int id) {
  std::lock_guard lock(mutex_);
  Servo& s = must(impl_->by_id(id), id);
  return static_cast<int>(std::lround(s.to));
}

void Emulator::set_position(int id, int count) {
  std::lock_guard lock(mutex_);
  Servo& s = must(impl_->by_id(id), id);
  s.pos = s.from = s.to = count;
  s.moving = false;
  impl_->update(s, Clock::now());
}

EmulatorStats Emulator::stats() {
  std::lock_guard lock(mutex_);
  return impl_->stats;
}

std::vector<int> Emulator::ids() const {
  std::vector<int> out;
  for (const auto& s : impl_->servos) out.push_back(s.id);
  return out;
}

}  // namespace graspkit::herkulex
