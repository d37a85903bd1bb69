// Actuator `herkulex`: the hand's joints on HerkuleX servos (docs/servo.md).
//
// configure: servo data from the hand YAML; open the port; STAT every servo (naming the ids and
//   joints that do not answer); read model numbers (the position scale comes from the model);
//   torque off, ACK policy "reads only", error bits cleared and checked cleared.
// activate:  every joint must be within its limits; arm the signal guard; torque on, checked.
// command:   limits refused or clamped (limit_policy); ONE S_JOG for all joints, playtime from
//   duration_s (at least min_playtime_s, at most 255 ticks = 2.856 s: long_motion).
// read:      one RAM_READ of 48..59 per servo: status, torque, voltage, temperature, position.
//   An error bit (other than "invalid packet", which is noise on the line: logged, cleared)
//   stops everything: torque off, the fault names servo, joint and bit, later commands refused.
// deactivate: torque off by broadcast and per id, checked by STAT and repeated once for any
//   servo still on; never throws.
// ACK policy 1 keeps writes unanswered (the bus stays quiet and a write is never repeated
// blindly); every write that matters is verified by a read.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "graspkit/util/atomic_file.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/herkulex/bus.hpp"
#include "graspkit/herkulex/serial_port.hpp"
#include "graspkit/herkulex/servo_map.hpp"
#include "graspkit/herkulex/torque_off_guard.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

namespace hx = graspkit::herkulex;
using Clock = std::chrono::steady_clock;

// RAM 48..59 in one read: status error/detail, policies, torque, LED, voltage, temperature,
// mode, tick, calibrated position.
constexpr std::uint8_t kStateAddr = hx::ram::kStatusError;
constexpr std::uint8_t kStateLen = hx::ram::kCalibratedPosition + 2 - hx::ram::kStatusError;
constexpr std::uint8_t kStopBits = static_cast<std::uint8_t>(~hx::error_bit::kInvalidPacket & 0x7F);

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

std::string hex2(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v & 0xFFu);
  return buf;
}

struct Sample {
  double t_s;
  std::vector<double> q_cmd;
  std::vector<double> q_read;
};

}  // namespace

class HerkulexActuator final : public Actuator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "port",
       .type = ParamType::kString,
       .default_yaml = nullptr,
       .doc = "serial device of the servo bus, e.g. /dev/ttyUSB0 (or the emulator's pty)"},
      {.name = "baud",
       .type = ParamType::kInt,
       .default_yaml = "115200",
       .unit = "1/s",
       .min = 57600,
       .max = 666666,
       .doc = "57600, 115200 (factory), 200000, 250000, 400000, 500000 or 666666"},
      {.name = "limit_policy",
       .type = ParamType::kString,
       .default_yaml = "refuse",
       .choices = "refuse|clamp",
       .doc = "a target outside a joint's limits: refuse or clamp"},
      {.name = "timeout_s",
       .type = ParamType::kDouble,
       .default_yaml = "0.025",
       .unit = "s",
       .min = 0.001,
       .max = 1.0,
       .doc = "wait for one answer (per attempt)"},
      {.name = "retries",
       .type = ParamType::kInt,
       .default_yaml = "2",
       .min = 0,
       .max = 10,
       .doc = "extra attempts for reads and STAT (writes are never repeated blindly)"},
      {.name = "min_playtime_s",
       .type = ParamType::kDouble,
       .default_yaml = "0.1",
       .unit = "s",
       .min = 0.0,
       .max = 2.856,
       .doc = "shortest motion time; duration_s 0 uses it"},
      {.name = "long_motion",
       .type = ParamType::kString,
       .default_yaml = "clamp",
       .choices = "clamp|refuse",
       .doc = "duration_s above 2.856 s (255 ticks): move in 2.856 s, or refuse"},
      {.name = "settle_s",
       .type = ParamType::kDouble,
       .default_yaml = "0.05",
       .unit = "s",
       .min = 0.0,
       .max = 5.0,
       .doc = "busy this long after the playtime has elapsed"},
      {.name = "tracking_tolerance_rad",
       .type = ParamType::kDouble,
       .default_yaml = "0.035",
       .unit = "rad",
       .min = 0.0,
       .max = 1.0,
       .doc = "final |read - commanded| above this marks the execution failed"},
      {.name = "dry_run",
       .type = ParamType::kBool,
       .default_yaml = "false",
       .doc = "print the packets in hex on stdout instead of opening the port"},
  };

  explicit HerkulexActuator(const Params& p)
      : port_(p.get_string("port")),
        baud_(static_cast<int>(p.get_int("baud"))),
        policy_(p.get_string("limit_policy") == "clamp" ? hx::LimitPolicy::kClamp
                                                        : hx::LimitPolicy::kRefuse),
        bus_options_{p.get_double("timeout_s"), static_cast<int>(p.get_int("retries"))},
        min_playtime_s_(p.get_double("min_playtime_s")),
        refuse_long_(p.get_string("long_motion") == "refuse"),
        settle_s_(p.get_double("settle_s")),
        tolerance_rad_(p.get_double("tracking_tolerance_rad")),
        dry_run_(p.get_bool("dry_run")) {
    if (!hx::is_supported_baud(baud_)) {
      throw ParamError("baud", std::to_string(baud_) +
                                   " is not a HerkuleX baud rate; choose one of " +
                                   hx::supported_bauds_text());
    }
    if (port_.empty() && !dry_run_) throw ParamError("port", "is empty");
  }

 protected:
  void on_configure(const ActuatorSetup& setup) override;
  void on_activate() override;
  void on_command(const JointCommand& command) override;
  JointState on_read() override;
  void on_deactivate() noexcept override;
  void on_finalize() noexcept override { bus_.reset(); }
  ExecutionReport on_report() override;

 private:
  void load_servos(const std::filesystem::path& hand_file, const HandModel* hand);
  void check_answers();
  void torque_off_all() noexcept;
  void stop_after_fault(const std::vector<std::string>& faults) noexcept;
  double now_s() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  std::vector<std::uint8_t> ids() const {
    std::vector<std::uint8_t> out;
    for (const auto& j : joints_) out.push_back(j.id);
    return out;
  }

  std::string port_;
  int baud_;
  hx::LimitPolicy policy_;
  hx::BusOptions bus_options_;
  double min_playtime_s_;
  bool refuse_long_;
  double settle_s_;
  double tolerance_rad_;
  bool dry_run_;

  std::vector<hx::JointServo> joints_;
  std::unique_ptr<hx::Bus> bus_;
  hx::TorqueOffGuard guard_;
  std::filesystem::path output_dir_;
  std::string run_name_;
  Clock::time_point t0_ = Clock::now();

  bool commanded_ = false;
  bool fault_latched_ = false;
  double t_cmd_s_ = 0;
  double playtime_s_ = 0;
  double duration_requested_s_ = 0;
  std::vector<double> q_cmd_, q_read_, q_prev_;
  std::vector<double> volts_, temperature_raw_;
  double t_prev_s_ = -1;
  std::vector<Sample> samples_;
  std::vector<std::string> faults_;
  std::vector<std::string> notes_;
  std::set<std::string> status_seen_;
};

void HerkulexActuator::load_servos(const std::filesystem::path& hand_file, const HandModel* hand) {
  if (hand_file.empty()) {
    throw std::runtime_error(
        "herkulex: ActuatorSetup.hand_file is empty; the driver needs the hand YAML's servo data");
  }
  const kinematics::HandLoadResult loaded = kinematics::load_hand(hand_file);
  if (loaded.servos.empty()) {
    throw std::runtime_error("herkulex: " + hand_file.string() +
                             " has no servo data (a `servos:` list per finger, docs/hand.md)");
  }
  const auto& info = loaded.servo_model;
  const auto model = hx::model_by_name(info.model);
  if (!model) {
    throw std::runtime_error("herkulex: " + hand_file.string() + ": servo_model.model '" +
                             info.model +
                             "' is not a HerkuleX model this driver knows (DRS-0101, DRS-0201, "
                             "DRS-0401, DRS-0601, DRS-0402, DRS-0602)");
  }
  if (std::abs(info.counts_per_rad / model->counts_per_rad() - 1.0) > 0.005 ||
      info.center_count != model->center_count) {
    std::ostringstream m;
    m << "herkulex: " << hand_file.string() << ": servo_model says counts_per_rad "
      << info.counts_per_rad << ", center_count " << info.center_count << " but a " << model->name
      << " has " << model->counts_per_rad() << " and " << model->center_count;
    throw std::runtime_error(m.str());
  }
  if (info.min_count < 0 || info.max_count > model->max_count || info.min_count >= info.max_count) {
    throw std::runtime_error("herkulex: " + hand_file.string() + ": servo_model counts " +
                             std::to_string(info.min_count) + ".." +
                             std::to_string(info.max_count) + " are not within 0.." +
                             std::to_string(model->max_count));
  }
  joints_.clear();
  for (const auto& finger : loaded.servos) {
    for (const auto& s : finger) {
      hx::JointServo j;
      j.joint = s.joint;
      j.id = static_cast<std::uint8_t>(s.id);
      j.offset_rad = s.offset_rad;
      j.direction = s.direction;
      j.lower_rad = s.lower_rad;
      j.upper_rad = s.upper_rad;
      j.min_count = info.min_count;
      j.max_count = info.max_count;
      j.model = *model;
      joints_.push_back(j);
    }
  }
  if (hand) {
    std::size_t n = 0;
    for (const auto& f : hand->fingers) n += f.joints.size();
    if (n != joints_.size()) {
      throw std::runtime_error("herkulex: the hand has " + std::to_string(n) + " joints but " +
                               hand_file.string() + " lists " + std::to_string(joints_.size()) +
                               " servos");
    }
  }
}

void HerkulexActuator::check_answers() {
  std::vector<std::string> missing;
  for (const auto& j : joints_) {
    if (!bus_->stat(j.id)) missing.push_back(j.label());
  }
  if (!missing.empty()) {
    throw std::runtime_error(
        "herkulex: no answer from " + join(missing, ", ") + " on " +
        bus_->transport().description() + " (" + std::to_string(1 + bus_options_.retries) +
        " attempts of " + std::to_string(int(bus_options_.timeout_s * 1000 + 0.5)) +
        " ms): check power, wiring, the ids in the hand file and the baud rate; `graspkit servo "
        "scan --port " +
        port_ + "` lists the servos that answer");
  }
}

void HerkulexActuator::on_configure(const ActuatorSetup& setup) {
  load_servos(setup.hand_file, setup.hand.get());
  output_dir_ = setup.output_dir;
  run_name_ = setup.run_name;
  t0_ = Clock::now();
  std::unique_ptr<hx::Transport> transport;
  if (dry_run_) {
    transport = std::make_unique<hx::DryRunTransport>(stdout, "herkulex dry run: ");
  } else {
    transport = std::make_unique<hx::SerialPort>(port_, baud_);
  }
  bus_ = std::make_unique<hx::Bus>(std::move(transport), bus_options_);
  // Whatever answers, nothing moves until activate().
  bus_->send(hx::torque_off_packets(ids()));
  const std::size_t n = joints_.size();
  q_cmd_.assign(n, 0.0);
  q_read_.assign(n, 0.0);
  volts_.assign(n, std::nan(""));
  temperature_raw_.assign(n, std::nan(""));

  if (!dry_run_) {
    check_answers();
    for (auto& j : joints_) {
      auto ack = bus_->eep_read(j.id, hx::eep::kModelNo1, 2);
      if (!ack)
        throw std::runtime_error("herkulex: " + j.label() +
                                 " answered STAT but not EEP_READ of its model numbers");
      const std::string name = hx::model_name(ack->bytes[0], ack->bytes[1]);
      const auto model = hx::model_by_name(name);
      if (!model) {
        throw std::runtime_error("herkulex: " + j.label() + " reports model " + name +
                                 " (EEP 0-1 = " + hex2(ack->bytes[0]) + " " + hex2(ack->bytes[1]) +
                                 "), which this driver does not know");
      }
      if (!hx::same_scale(*model, j.model)) {
        throw std::runtime_error("herkulex: " + j.label() + " is a " + name +
                                 " but the hand file's servo_model is " + j.model.name +
                                 " (another position scale): fix servo_model in " +
                                 setup.hand_file.string());
      }
      j.model = *model;
    }
  }
  // A safe start whatever the last session left: torque off, quiet writes, errors cleared.
  const std::uint8_t ack_policy[] = {hx::kAckReads};
  const std::uint8_t zero2[] = {0, 0};
  for (const auto& j : joints_) {
    bus_->send(hx::encode_torque(j.id, hx::kTorqueFree));
    bus_->send(hx::encode_ram_write(j.id, hx::ram::kAckPolicy, ack_policy));
    bus_->send(hx::encode_ram_write(j.id, hx::ram::kStatusError, zero2));
  }
  if (dry_run_) return;
  std::vector<std::string> stuck;
  for (const auto& j : joints_) {
    const auto st = bus_->stat(j.id);
    if (!st)
      throw std::runtime_error("herkulex: " + j.label() + " stopped answering during configure");
    if (st->error != 0) {
      stuck.push_back(j.label() + ": " + hx::error_bits_text(st->error) + " (status_error " +
                      hex2(st->error) + ")");
    }
  }
  if (!stuck.empty()) {
    throw std::runtime_error("herkulex: error bits stay set after clearing: " + join(stuck, "; ") +
                             " (see docs/servo.md, troubleshooting)");
  }
}

void HerkulexActuator::on_activate() {
  if (fault_latched_)
    throw std::runtime_error("herkulex: not activating after a fault: " + join(faults_, "; "));
  const std::size_t n = joints_.size();
  std::vector<std::string> outside;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& j = joints_[i];
    if (dry_run_) {
      q_read_[i] = std::clamp(0.0, j.lowest_rad(), j.highest_rad());
      continue;
    }
    auto ack = bus_->ram_read(j.id, hx::ram::kCalibratedPosition, 2);
    if (!ack)
      throw std::runtime_error("herkulex: no answer from " + j.label() + " to a position read");
    const int count = (ack->bytes[0] | (ack->bytes[1] << 8)) & j.model.position_mask;
    q_read_[i] = j.angle(count);
    // One count of slack: a joint resting on its limit reads back within a count of it.
    const double slack = 1.0 / j.model.counts_per_rad();
    if (q_read_[i] < j.lowest_rad() - slack || q_read_[i] > j.highest_rad() + slack) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s is at %.4f rad (count %d), outside [%.4f, %.4f]",
                    j.joint.c_str(), q_read_[i], count, j.lowest_rad(), j.highest_rad());
      outside.push_back(buf);
    }
  }
  if (!outside.empty()) {
    throw std::runtime_error("herkulex: not turning torque on: " + join(outside, "; ") +
                             "; move the joints into range by hand (torque is off)");
  }
  if (!dry_run_) guard_.arm(bus_->transport().native_handle(), hx::torque_off_packets(ids()));
  for (const auto& j : joints_) bus_->send(hx::encode_torque(j.id, hx::kTorqueOn));
  q_cmd_ = q_read_;
  if (dry_run_) return;
  for (const auto& j : joints_) {
    const auto st = bus_->stat(j.id);
    if (!st || (st->detail & hx::detail_bit::kMotorOn) == 0) {
      throw std::runtime_error(
          "herkulex: " + j.label() + " did not turn torque on (" +
          (st ? "status_error " + hex2(st->error) + ", status_detail " + hex2(st->detail)
              : std::string("no answer")) +
          ")");
    }
  }
}

void HerkulexActuator::on_command(const JointCommand& command) {
  if (fault_latched_) {
    throw std::runtime_error("herkulex: refusing a command after a fault: " + join(faults_, "; "));
  }
  const std::size_t n = joints_.size();
  if (command.q_rad.size() != n) {
    throw std::invalid_argument("herkulex: command has " + std::to_string(command.q_rad.size()) +
                                " joint values, the hand has " + std::to_string(n));
  }
  std::vector<double> q(n);
  std::vector<std::string> refused;
  for (std::size_t i = 0; i < n; ++i) {
    const hx::LimitCheck c = hx::check_limits(joints_[i], command.q_rad[i], policy_);
    if (c.refused) refused.push_back(c.message);
    if (c.clamped) notes_.push_back(c.message);
    q[i] = c.q_rad;
  }
  if (!refused.empty()) throw std::invalid_argument("herkulex: " + join(refused, "; "));
  if (!std::isfinite(command.duration_s) || command.duration_s < 0) {
    throw std::invalid_argument("herkulex: duration_s must be >= 0");
  }
  const double d = std::max(command.duration_s, min_playtime_s_);
  int ticks = static_cast<int>(std::ceil(d / hx::kTickS - 1e-9));
  if (ticks > hx::kMaxPlaytimeTicks) {
    if (refuse_long_) {
      throw std::invalid_argument(
          "herkulex: duration_s " + std::to_string(command.duration_s) +
          " s is longer than one S_JOG can take (2.856 s; long_motion refuse)");
    }
    notes_.push_back("duration_s " + std::to_string(command.duration_s) + " s clamped to 2.856 s");
    ticks = hx::kMaxPlaytimeTicks;
  }
  std::vector<hx::JogEntry> entries;
  for (std::size_t i = 0; i < n; ++i) {
    entries.push_back({static_cast<std::uint16_t>(joints_[i].command_count(q[i])),
                       hx::jog_set::kGreen, joints_[i].id, 0});
  }
  bus_->send(hx::encode_s_jog(static_cast<std::uint8_t>(ticks), entries));
  q_cmd_ = q;
  t_cmd_s_ = now_s();
  playtime_s_ = ticks * hx::kTickS;
  duration_requested_s_ = command.duration_s;
  commanded_ = true;
  samples_.push_back({t_cmd_s_, q_cmd_, q_read_});
}

JointState HerkulexActuator::on_read() {
  const std::size_t n = joints_.size();
  JointState st;
  st.q_rad.resize(n);
  st.qdot_rad_s.assign(n, 0.0);
  bool moving = false;
  std::vector<std::string> faults;
  std::vector<std::uint8_t> to_clear;
  const double t = now_s();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& j = joints_[i];
    auto ack = bus_->ram_read(j.id, kStateAddr, kStateLen);
    if (!ack) {
      if (!dry_run_) {
        faults.push_back(j.label() + ": no answer to RAM_READ (" +
                         std::to_string(1 + bus_options_.retries) + " attempts of " +
                         std::to_string(int(bus_options_.timeout_s * 1000 + 0.5)) + " ms)");
      } else {
        q_read_[i] = q_cmd_[i];
      }
      st.q_rad[i] = q_read_[i];
      continue;
    }
    const auto& b = ack->bytes;
    const std::uint8_t error = b[0], detail = b[1];
    const std::uint8_t torque = b[hx::ram::kTorqueControl - kStateAddr];
    volts_[i] = j.model.voltage_known ? 0.074 * b[hx::ram::kVoltage - kStateAddr] : std::nan("");
    temperature_raw_[i] = b[hx::ram::kTemperature - kStateAddr];
    const int lo = hx::ram::kCalibratedPosition - kStateAddr;
    const int count = (b[lo] | (b[lo + 1] << 8)) & j.model.position_mask;
    q_read_[i] = j.angle(count);
    st.q_rad[i] = q_read_[i];
    if (detail & hx::detail_bit::kMoving) moving = true;
    if (error != 0) status_seen_.insert(j.label() + ": " + hx::error_bits_text(error));
    const std::uint8_t diag =
        detail & (hx::detail_bit::kChecksumError | hx::detail_bit::kUnknownCommand |
                  hx::detail_bit::kRangeExceeded | hx::detail_bit::kGarbage);
    if (diag != 0) status_seen_.insert(j.label() + ": " + hx::detail_bits_text(diag));
    if (error & kStopBits) {
      faults.push_back(j.label() + ": " + hx::error_bits_text(error & kStopBits) +
                       " (status_error " + hex2(error) + ")");
    } else if (error != 0 || diag != 0) {
      to_clear.push_back(j.id);
    } else if (torque != hx::kTorqueOn && hx::TorqueOffGuard::fired_signal() == 0) {
      // (After a signal the guard itself turned torque off: the host ends the run as
      // interrupted, and no servo is to blame.)
      faults.push_back(j.label() + ": torque went off (torque control " + hex2(torque) + ")");
    }
  }
  // Line noise ("invalid packet" and its details) is logged and cleared, not a reason to stop.
  const std::uint8_t zero2[] = {0, 0};
  for (std::uint8_t id : to_clear)
    bus_->send(hx::encode_ram_write(id, hx::ram::kStatusError, zero2));
  if (t_prev_s_ >= 0 && t > t_prev_s_ && q_prev_.size() == n) {
    for (std::size_t i = 0; i < n; ++i)
      st.qdot_rad_s[i] = (q_read_[i] - q_prev_[i]) / (t - t_prev_s_);
  }
  q_prev_ = q_read_;
  t_prev_s_ = t;
  st.stamp_s = t;
  if (!faults.empty()) stop_after_fault(faults);
  st.faults = faults_;
  st.busy = !fault_latched_ && commanded_ && (t < t_cmd_s_ + playtime_s_ + settle_s_ || moving);
  samples_.push_back({t, q_cmd_, q_read_});
  return st;
}

void HerkulexActuator::torque_off_all() noexcept {
  try {
    if (!bus_) return;
    bus_->send(hx::torque_off_packets(ids()));
  } catch (...) {
  }
}

void HerkulexActuator::stop_after_fault(const std::vector<std::string>& faults) noexcept {
  fault_latched_ = true;
  torque_off_all();
  try {
    for (const auto& f : faults) {
      if (std::find(faults_.begin(), faults_.end(), f) == faults_.end()) faults_.push_back(f);
    }
  } catch (...) {
  }
}

void HerkulexActuator::on_deactivate() noexcept {
  torque_off_all();
  try {
    if (bus_ && !dry_run_) {
      // Verify, and repeat the (idempotent) torque-off once for a servo that still has it on.
      for (const auto& j : joints_) {
        const auto st = bus_->stat(j.id, false);
        if (st && (st->detail & hx::detail_bit::kMotorOn)) {
          bus_->send(hx::encode_torque(j.id, hx::kTorqueFree));
          notes_.push_back(j.label() + ": torque off repeated");
        }
      }
    }
  } catch (...) {
  }
  guard_.disarm();
}

ExecutionReport HerkulexActuator::on_report() {
  ExecutionReport r;
  const std::size_t n = joints_.size();
  r.fields.emplace_back("port", dry_run_ ? std::string("dry run") : port_);
  r.fields.emplace_back("baud", double(baud_));
  r.fields.emplace_back("servos", double(n));
  std::set<std::string> models;
  for (const auto& j : joints_) models.insert(j.model.name);
  r.fields.emplace_back("models",
                        join(std::vector<std::string>(models.begin(), models.end()), ", "));
  double max_err = 0;
  std::string worst;
  if (commanded_) {
    r.fields.emplace_back("duration_requested_s", duration_requested_s_);
    r.fields.emplace_back("playtime_s", playtime_s_);
    for (std::size_t i = 0; i < n; ++i) {
      const double e = q_read_[i] - q_cmd_[i];
      r.fields.emplace_back("tracking_error_rad." + joints_[i].joint, e);
      if (std::abs(e) > max_err) {
        max_err = std::abs(e);
        worst = joints_[i].joint;
      }
    }
    r.fields.emplace_back("max_tracking_error_rad", max_err);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(volts_[i])) r.fields.emplace_back("voltage_v." + joints_[i].joint, volts_[i]);
  }
  r.fields.emplace_back(
      "status_bits_seen",
      join(std::vector<std::string>(status_seen_.begin(), status_seen_.end()), "; "));
  const auto& s = bus_ ? bus_->stats() : hx::BusStats{};
  r.fields.emplace_back("bus_retries", double(s.retries));
  r.fields.emplace_back("bus_timeouts", double(s.timeouts));
  r.fields.emplace_back("bus_failed_requests", double(s.failed_requests));
  r.fields.emplace_back("bus_discarded_bytes", double(s.discarded_bytes));
  const int guard_signal = hx::TorqueOffGuard::fired_signal();
  std::vector<std::string> notes = notes_;
  if (guard_signal != 0) {
    notes.push_back("torque turned off by the signal guard (" + signal_name(guard_signal) + ")");
  }
  r.fields.emplace_back("notes", join(notes, "; "));
  if (!output_dir_.empty() && !samples_.empty()) {
    std::string csv = "t_s";
    for (const auto& j : joints_) csv += "," + j.joint + "_cmd_rad," + j.joint + "_read_rad";
    csv += "\n";
    char buf[64];
    for (const Sample& sm : samples_) {
      std::snprintf(buf, sizeof buf, "%.6f", sm.t_s);
      csv += buf;
      for (std::size_t i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, ",%.6f,%.6f", sm.q_cmd[i], sm.q_read[i]);
        csv += buf;
      }
      csv += "\n";
    }
    const auto path =
        output_dir_ / ((run_name_.empty() ? std::string("herkulex") : run_name_) + "_servo.csv");
    write_file_atomically(path, csv);
    r.fields.emplace_back("csv", path.string());
  }
  r.faults = faults_;
  if (!faults_.empty()) {
    r.status = StageStatus::kFailed;
    r.reason = "stopped after a fault, torque off: " + join(faults_, "; ");
  } else if (guard_signal != 0) {
    // Stopped mid-motion by a signal: the tracking error says where it stopped, not a failure.
  } else if (commanded_ && !dry_run_ && max_err > tolerance_rad_) {
    r.status = StageStatus::kFailed;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "tracking error %.4f rad at %s exceeds tracking_tolerance_rad %.4f", max_err,
                  worst.c_str(), tolerance_rad_);
    r.reason = buf;
  }
  return r;
}

}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::HerkulexActuator, graspkit::Actuator, "herkulex",
    "HerkuleX smart servos over a serial port (S_JOG, torque off on any fault or signal)"))
