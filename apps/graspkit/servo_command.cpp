// `graspkit servo`: talk to HerkuleX servos one at a time (scan, read, move, torque-off) and
// run the bus emulator (emulate). docs/servo.md and docs/cli.md describe the commands.
#include <fmt/format.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/herkulex/bus.hpp"
#include "graspkit/herkulex/emulator.hpp"
#include "graspkit/herkulex/serial_port.hpp"
#include "graspkit/herkulex/servo_map.hpp"
#include "graspkit/herkulex/torque_off_guard.hpp"

namespace graspkit::cli {
namespace {

namespace hx = graspkit::herkulex;

struct BusArgs {
  std::string port;
  int baud = 115200;
  double timeout_s = 0.025;
  int retries = 2;
  bool dry_run = false;
  bool json = false;
};

void add_bus_options(CLI::App* cmd, BusArgs& a, bool port_required = true) {
  auto* port = cmd->add_option("--port", a.port, "serial device, e.g. /dev/ttyUSB0");
  if (port_required) port->required();
  cmd->add_option("--baud", a.baud, "baud rate: " + hx::supported_bauds_text())
      ->check(
          CLI::IsMember(std::vector<int>(std::begin(hx::kBaudRates), std::end(hx::kBaudRates))));
  cmd->add_option("--timeout", a.timeout_s, "seconds to wait for one answer")
      ->check(CLI::Range(0.001, 1.0));
  cmd->add_option("--retries", a.retries, "extra attempts for reads")->check(CLI::Range(0, 10));
  cmd->add_flag("--dry-run", a.dry_run, "print the packets in hex instead of opening the port");
}

std::unique_ptr<hx::Bus> open_bus(const BusArgs& a) {
  std::unique_ptr<hx::Transport> t;
  if (a.dry_run) {
    t = std::make_unique<hx::DryRunTransport>(stdout, "tx ");
  } else {
    t = std::make_unique<hx::SerialPort>(a.port, a.baud);
  }
  return std::make_unique<hx::Bus>(std::move(t), hx::BusOptions{a.timeout_s, a.retries});
}

struct ServoInfo {
  int id = 0;
  std::string model;
  std::uint8_t error = 0, detail = 0;
  std::optional<int> count;
  std::optional<double> angle_deg;  // from the model's centre count
  std::optional<double> volts;
  std::optional<int> temperature_raw;
  std::optional<std::uint8_t> torque;
  std::vector<std::string> failed_reads;  // answered STAT, then not these reads
};

std::optional<hx::ModelSpec> read_model(hx::Bus& bus, std::uint8_t id, std::string& name) {
  auto m = bus.eep_read(id, hx::eep::kModelNo1, 2);
  if (!m) return std::nullopt;
  name = hx::model_name(m->bytes[0], m->bytes[1]);
  return hx::model_by_name(name);
}

std::optional<ServoInfo> probe(hx::Bus& bus, std::uint8_t id, bool full) {
  const auto st = bus.stat(id);
  if (!st) return std::nullopt;
  ServoInfo s;
  s.id = id;
  s.error = st->error;
  s.detail = st->detail;
  const auto model = read_model(bus, id, s.model);
  if (s.model.empty()) s.failed_reads.push_back("EEP_READ 0-1 (model number)");
  if (auto r = bus.ram_read(id, hx::ram::kStatusError,
                            hx::ram::kCalibratedPosition + 2 - hx::ram::kStatusError)) {
    const auto& b = r->bytes;
    const int lo = hx::ram::kCalibratedPosition - hx::ram::kStatusError;
    const int raw = b[lo] | (b[lo + 1] << 8);
    s.count = model ? raw & model->position_mask : raw;
    if (model) s.angle_deg = (*s.count - model->center_count) * model->deg_per_count;
    if (full) {
      s.torque = b[hx::ram::kTorqueControl - hx::ram::kStatusError];
      if (model && model->voltage_known)
        s.volts = 0.074 * b[hx::ram::kVoltage - hx::ram::kStatusError];
      s.temperature_raw = b[hx::ram::kTemperature - hx::ram::kStatusError];
    }
  } else {
    s.failed_reads.push_back("RAM_READ 48-59 (status, torque, voltage, temperature, position)");
  }
  return s;
}

nlohmann::json to_json(const ServoInfo& s) {
  nlohmann::json j{{"id", s.id},
                   {"model", s.model},
                   {"status_error", s.error},
                   {"status_error_bits", hx::error_bits_text(s.error)},
                   {"status_detail", s.detail},
                   {"status_detail_bits", hx::detail_bits_text(s.detail)}};
  j["position_count"] = s.count ? nlohmann::json(*s.count) : nlohmann::json(nullptr);
  j["angle_deg"] = s.angle_deg ? nlohmann::json(*s.angle_deg) : nlohmann::json(nullptr);
  if (s.torque) j["torque_control"] = *s.torque;
  if (s.volts) j["voltage_v"] = *s.volts;
  if (s.temperature_raw) j["temperature_raw"] = *s.temperature_raw;
  j["failed_reads"] = s.failed_reads;
  return j;
}

void print_row(const ServoInfo& s) {
  fmt::print("{:>4}  {:<9} {:>6} {:>8.1f}  {:<24} {}\n", s.id, s.model,
             s.count ? std::to_string(*s.count) : "?", s.angle_deg.value_or(NAN),
             s.error ? hx::error_bits_text(s.error) : "ok", hx::detail_bits_text(s.detail));
}

// CLI::Range lets "nan" through (every comparison with NaN is false): check finiteness first.
CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a number";
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || v > hi) return fmt::format("{} is outside {} .. {}", text, lo, hi);
        return "";
      },
      fmt::format("FINITE in [{} - {}]", lo, hi));
}

std::uint8_t checked_id(int id) {
  if (id < 0 || id > hx::kMaxServoId)
    throw std::invalid_argument(fmt::format("--id {} is not 0..253", id));
  return static_cast<std::uint8_t>(id);
}

void add_scan(CLI::App* servo, int& exit_code) {
  struct Args : BusArgs {
    int from = 0, to = hx::kMaxServoId;
  };
  auto a = std::make_shared<Args>();
  a->timeout_s = 0.010;
  a->retries = 0;
  CLI::App* cmd = servo->add_subcommand("scan", "STAT every id and list the servos that answer");
  add_bus_options(cmd, *a);
  cmd->add_option("--from", a->from, "first id")->check(CLI::Range(0, 253));
  cmd->add_option("--to", a->to, "last id")->check(CLI::Range(0, 253));
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a, &exit_code] {
    exit_code = run_guarded([&] {
      if (a->from > a->to) {
        throw CLI::ValidationError(
            "--from/--to",
            fmt::format("--from {} is after --to {}: no id to scan", a->from, a->to));
      }
      auto bus = open_bus(*a);
      std::vector<ServoInfo> found;
      for (int id = a->from; id <= a->to; ++id) {
        if (auto s = probe(*bus, std::uint8_t(id), false)) found.push_back(*s);
      }
      if (a->dry_run) return kOk;
      if (a->json) {
        nlohmann::json all = nlohmann::json::array();
        for (const auto& s : found) all.push_back(to_json(s));
        fmt::print("{}\n", all.dump(2));
      } else if (!found.empty()) {
        fmt::print("{:>4}  {:<9} {:>6} {:>8}  {:<24} {}\n", "id", "model", "count", "deg", "status",
                   "detail");
        for (const auto& s : found) print_row(s);
      }
      if (found.empty()) {
        fmt::print(stderr,
                   "graspkit: no servo answered on {} at {} baud (ids {}..{}): check power, wiring "
                   "(TX/RX crossed, common ground) and the baud rate (factory 115200)\n",
                   a->port, a->baud, a->from, a->to);
        return kRuntimeError;
      }
      return kOk;
    });
  });
}

void add_read(CLI::App* servo, int& exit_code) {
  struct Args : BusArgs {
    int id = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      servo->add_subcommand("read", "Status, position, voltage, temperature of one servo");
  add_bus_options(cmd, *a);
  cmd->add_option("--id", a->id, "servo id")->required();
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a, &exit_code] {
    exit_code = run_guarded([&] {
      auto bus = open_bus(*a);
      const auto s = probe(*bus, checked_id(a->id), true);
      if (a->dry_run) return kOk;
      if (!s)
        throw std::runtime_error(
            fmt::format("no answer from servo {} on {}", a->id, bus->transport().description()));
      if (a->json) {
        fmt::print("{}\n", to_json(*s).dump(2));
      } else if (!s->failed_reads.empty()) {
        // Half a reading would print as "count -1 angle nan": print nothing but the error.
      } else {
        fmt::print(
            "id {}  model {}  count {}  angle {:.1f} deg  torque {}  voltage {}  temperature raw "
            "{}\n"
            "status_error 0x{:02X} {}\nstatus_detail 0x{:02X} {}\n",
            s->id, s->model, s->count.value_or(-1), s->angle_deg.value_or(NAN),
            s->torque ? fmt::format("0x{:02X}", *s->torque) : "?",
            s->volts ? fmt::format("{:.2f} V", *s->volts) : "?", s->temperature_raw.value_or(-1),
            s->error, s->error ? hx::error_bits_text(s->error) : "ok", s->detail,
            hx::detail_bits_text(s->detail));
      }
      if (!s->failed_reads.empty()) {
        std::string failed;
        for (const auto& r : s->failed_reads) failed += (failed.empty() ? "" : "; ") + r;
        throw std::runtime_error(
            fmt::format("servo {} answered STAT but not: {} (check the baud "
                        "rate and the line; --retries for a noisy one)",
                        a->id, failed));
      }
      return kOk;
    });
  });
}

void add_move(CLI::App* servo, int& exit_code) {
  struct Args : BusArgs {
    int id = 0;
    std::optional<int> count;
    std::optional<double> deg;
    double playtime_s = 1.0;
    bool hold = false;
    std::string model = "DRS-0201";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = servo->add_subcommand(
      "move", "Move one servo (within its model's default limits), then torque off unless --hold");
  add_bus_options(cmd, *a);
  cmd->add_option("--id", a->id, "servo id")->required();
  auto* c = cmd->add_option("--count", a->count, "goal position in counts");
  auto* d = cmd->add_option("--deg", a->deg, "goal angle in degrees from the centre count")
                ->check(finite_in(-360.0, 360.0));
  c->excludes(d);
  // The herkulex actuator's floor (min_playtime_s): a shorter S_JOG slams the finger.
  cmd->add_option("--playtime", a->playtime_s, "seconds to reach the goal (0.1 .. 2.856)")
      ->check(finite_in(0.1, 2.856));
  cmd->add_flag("--hold", a->hold, "leave torque on at the goal");
  cmd->add_option("--model", a->model, "model for --dry-run (a real servo reports its own)");
  cmd->callback([a, &exit_code] {
    exit_code = run_guarded([&] {
      if (!a->count && !a->deg) throw std::invalid_argument("move needs --count or --deg");
      const std::uint8_t id = checked_id(a->id);
      auto bus = open_bus(*a);
      std::string name = a->model;
      std::optional<hx::ModelSpec> model = hx::model_by_name(a->model);
      if (!a->dry_run) {
        if (!bus->stat(id))
          throw std::runtime_error(
              fmt::format("no answer from servo {} on {}", a->id, bus->transport().description()));
        model = read_model(*bus, id, name);
      }
      if (!model)
        throw std::runtime_error("servo " + std::to_string(a->id) + ": unknown model " + name);
      const int goal =
          a->count
              ? *a->count
              : static_cast<int>(std::lround(model->center_count + *a->deg / model->deg_per_count));
      if (goal < model->default_min_count || goal > model->default_max_count) {
        throw std::invalid_argument(
            fmt::format("goal count {} is outside {}'s default limits {}..{}", goal, model->name,
                        model->default_min_count, model->default_max_count));
      }
      const std::uint8_t zero2[] = {0, 0};
      bus->send(hx::encode_ram_write(id, hx::ram::kStatusError, zero2));
      hx::TorqueOffGuard guard;
      if (!a->dry_run) guard.arm(bus->transport().native_handle(), hx::torque_off_packets({id}));
      bus->send(hx::encode_torque(id, hx::kTorqueOn));
      const int ticks = static_cast<int>(std::ceil(a->playtime_s / hx::kTickS - 1e-9));
      const hx::JogEntry e[] = {{static_cast<std::uint16_t>(goal), hx::jog_set::kGreen, id, 0}};
      bus->send(hx::encode_s_jog(static_cast<std::uint8_t>(ticks), e));
      int exit = kOk;
      if (!a->dry_run) {
        const auto until = std::chrono::steady_clock::now() +
                           std::chrono::duration<double>(ticks * hx::kTickS + 0.5);
        std::optional<ServoInfo> s;
        do {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          s = probe(*bus, id, false);
        } while (
            s && !(s->error & ~hx::error_bit::kInvalidPacket) &&
            !(s->detail & hx::detail_bit::kInPosition && !(s->detail & hx::detail_bit::kMoving)) &&
            std::chrono::steady_clock::now() < until);
        if (!s) throw std::runtime_error(fmt::format("servo {} stopped answering", a->id));
        fmt::print("id {}  goal {}  reached {}  status {}\n", a->id, goal, s->count.value_or(-1),
                   s->error ? hx::error_bits_text(s->error) : "ok");
        if (s->error & ~hx::error_bit::kInvalidPacket) exit = kRuntimeError;
      }
      if (!a->hold || exit != kOk) bus->send(hx::encode_torque(id, hx::kTorqueFree));
      return exit;
    });
  });
}

void add_torque_off(CLI::App* servo, int& exit_code) {
  struct Args : BusArgs {
    std::optional<int> id;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = servo->add_subcommand("torque-off", "Release one servo, or all (broadcast)");
  add_bus_options(cmd, *a);
  cmd->add_option("--id", a->id, "servo id; without it, the broadcast id (every servo)");
  cmd->callback([a, &exit_code] {
    exit_code = run_guarded([&] {
      auto bus = open_bus(*a);
      const std::uint8_t id = a->id ? checked_id(*a->id) : hx::kBroadcastId;
      bus->send(hx::encode_torque(id, hx::kTorqueFree));
      if (a->dry_run || !a->id) return kOk;
      const auto st = bus->stat(id);
      if (!st)
        throw std::runtime_error(fmt::format("servo {} did not answer after torque off", *a->id));
      if (st->detail & hx::detail_bit::kMotorOn)
        throw std::runtime_error(fmt::format("servo {} still reports motor on", *a->id));
      fmt::print("id {}  torque off\n", *a->id);
      return kOk;
    });
  });
}

// "5:overload", "3:no_answer@2", "7:corrupt_checksum:1", "4:delayed_bytes:0.05",
// "2:voltage_drop:5.5@1"
std::pair<double, std::pair<int, hx::Fault>> parse_fault(const std::string& text) {
  std::string spec = text;
  double at = 0;
  if (const auto p = spec.find('@'); p != std::string::npos) {
    at = std::stod(spec.substr(p + 1));
    spec = spec.substr(0, p);
  }
  const auto c1 = spec.find(':');
  if (c1 == std::string::npos)
    throw std::invalid_argument("--faults '" + text + "': expected ID:KIND[:VALUE][@SECONDS]");
  const int id = std::stoi(spec.substr(0, c1));
  std::string kind = spec.substr(c1 + 1), value;
  if (const auto c2 = kind.find(':'); c2 != std::string::npos) {
    value = kind.substr(c2 + 1);
    kind = kind.substr(0, c2);
  }
  hx::Fault f;
  if (kind == "no_answer") {
    f.kind = hx::FaultKind::kNoAnswer;
  } else if (kind == "corrupt_checksum") {
    f.kind = hx::FaultKind::kCorruptChecksum;
    if (!value.empty()) f.count = std::stoi(value);
  } else if (kind == "delayed_bytes") {
    f.kind = hx::FaultKind::kDelayedBytes;
    if (!value.empty()) f.delay_s = std::stod(value);
  } else if (kind == "overload") {
    f.kind = hx::FaultKind::kOverload;
  } else if (kind == "voltage_drop") {
    f.kind = hx::FaultKind::kVoltageDrop;
    if (!value.empty()) f.volts = std::stod(value);
  } else if (kind == "stat_only") {
    f.kind = hx::FaultKind::kStatOnly;
  } else {
    throw std::invalid_argument(
        "--faults '" + text + "': unknown kind '" + kind +
        "' (no_answer, corrupt_checksum, delayed_bytes, overload, voltage_drop, stat_only)");
  }
  return {at, {id, f}};
}

void add_emulate(CLI::App* servo, int& exit_code) {
  struct Args {
    int servos = 9, first_id = 1, baud = 115200;
    std::string model = "DRS-0201";
    bool no_pacing = false;
    double time_scale = 1.0;
    std::vector<std::string> faults;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      servo->add_subcommand("emulate", "Run the servo-bus emulator on a pty until Ctrl-C");
  cmd->add_option("--servos", a->servos, "number of servos")->check(CLI::Range(1, 254));
  cmd->add_option("--first-id", a->first_id, "id of the first servo")->check(CLI::Range(0, 253));
  cmd->add_option("--model", a->model,
                  "DRS-0101, DRS-0201, DRS-0401, DRS-0601, DRS-0402, DRS-0602");
  cmd->add_option("--baud", a->baud, "baud rate the wire pacing models");
  cmd->add_flag("--no-pacing", a->no_pacing, "answer at once instead of at the wire's pace");
  cmd->add_option("--time-scale", a->time_scale, "servo motion runs this many times faster")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--faults", a->faults, "ID:KIND[:VALUE][@SECONDS], comma-separated")
      ->delimiter(',');
  cmd->callback([a, &exit_code] {
    exit_code = run_guarded([&] {
      std::vector<std::pair<double, std::pair<int, hx::Fault>>> faults;
      for (const auto& f : a->faults) faults.push_back(parse_fault(f));
      hx::Emulator emu({.servo_count = a->servos,
                        .first_id = a->first_id,
                        .model = a->model,
                        .baud = a->baud,
                        .wire_pacing = !a->no_pacing,
                        .time_scale = a->time_scale});
      for (const auto& [at, f] : faults) {
        const auto ids = emu.ids();
        if (std::find(ids.begin(), ids.end(), f.first) == ids.end()) {
          throw std::invalid_argument(fmt::format("--faults: no servo with id {}", f.first));
        }
      }
      // Signals are taken synchronously (sigtimedwait) so the emulator stops cleanly.
      sigset_t set;
      sigemptyset(&set);
      sigaddset(&set, SIGINT);
      sigaddset(&set, SIGTERM);
      pthread_sigmask(SIG_BLOCK, &set, nullptr);
      emu.start();
      fmt::print("{}\n", emu.port_path());
      std::fflush(stdout);
      fmt::print(stderr, "graspkit: emulating {} x {} (ids {}..{}) on {}; Ctrl-C stops\n",
                 a->servos, a->model, a->first_id, a->first_id + a->servos - 1, emu.port_path());
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<bool> applied(faults.size(), false);
      for (;;) {
        const timespec tick{0, 10'000'000};
        const int sig = sigtimedwait(&set, nullptr, &tick);
        if (sig == SIGINT || sig == SIGTERM) break;
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (std::size_t i = 0; i < faults.size(); ++i) {
          if (applied[i] || t < faults[i].first) continue;
          emu.inject(faults[i].second.first, faults[i].second.second);
          applied[i] = true;
          fmt::print(stderr, "graspkit: t={:.2f} s: servo {}: {}\n", t, faults[i].second.first,
                     hx::to_string(faults[i].second.second.kind));
        }
      }
      emu.stop();
      const auto s = emu.stats();
      fmt::print(
          stderr,
          "graspkit: emulator stopped: {} packets, {} answers, {} JOGs, {} discarded bytes\n",
          s.packets, s.answers, s.s_jogs, s.discarded_bytes);
      return kOk;
    });
  });
}

}  // namespace

void add_servo_command(CLI::App& app, int& exit_code) {
  CLI::App* servo =
      app.add_subcommand("servo", "HerkuleX servos: scan, read, move, torque-off, emulate");
  servo->require_subcommand(1);
  add_scan(servo, exit_code);
  add_read(servo, exit_code);
  add_move(servo, exit_code);
  add_torque_off(servo, exit_code);
  add_emulate(servo, exit_code);
}

}  // namespace graspkit::cli
