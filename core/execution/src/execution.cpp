#include "graspkit/execution/execution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <stdexcept>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/pipeline/result_checks.hpp"

namespace graspkit {
namespace {

constexpr ParamDecl kExecutionKeys[] = {
    {.name = "duration",
     .type = ParamType::kDouble,
     .default_yaml = "1.0",
     .unit = "s",
     .min = 0.0,
     .max = 3600.0,
     .doc = "playtime of the joint command"},
    {.name = "period",
     .type = ParamType::kDouble,
     .default_yaml = "0.01",
     .unit = "s",
     .min = 1e-4,
     .max = 10.0,
     .doc = "poll period: wait(period), then read()"},
    {.name = "timeout",
     .type = ParamType::kDouble,
     .default_yaml = "60.0",
     .unit = "s",
     .min = 1e-3,
     .max = 86400.0,
     .doc = "stop when the actuator is still busy after this long"},
};

// Deactivates on every way out of the execution, exceptions included.
class TorqueOffGuard {
 public:
  explicit TorqueOffGuard(Actuator& a) : a_(a) {}
  ~TorqueOffGuard() { a_.deactivate(); }
  TorqueOffGuard(const TorqueOffGuard&) = delete;
  TorqueOffGuard& operator=(const TorqueOffGuard&) = delete;

 private:
  Actuator& a_;
};

template <class F>
auto guarded(const std::string& plugin, const char* call, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw PluginError(PluginError::Kind::kPluginThrew,
                      "plugin '" + plugin + "' (stage actuator) " + call + "() threw: " + e.what());
  }
}

}  // namespace

ExecutionOptions execution_options(const Config& config) {
  const Params p =
      bind_params(param_infos(kExecutionKeys), config.root()["execution"], config, "execution");
  return {p.get_double("duration"), p.get_double("period"), p.get_double("timeout")};
}

ActuatorSetup actuator_setup(const PlanResult& plan, const std::filesystem::path& output_dir,
                             const std::string& run_name) {
  if (!plan.hand) throw std::invalid_argument("the plan has no hand (config key hand:)");
  if (!plan.ik) throw std::invalid_argument("the plan has no joint targets (config key stages.ik)");
  ActuatorSetup s;
  s.hand = plan.hand;
  s.hand_file = plan.hand_file;
  s.problem = plan.problem;
  s.X_OH = plan.X_OH;
  s.contacts = plan.contacts;
  s.forces = plan.forces;
  s.fingertip_targets_O = plan.fingertip_targets_O;
  s.q_target_rad = plan.ik->q_rad;
  s.output_dir = output_dir;
  s.run_name = run_name;
  return s;
}

ExecutionResult execute_plan(const PlanResult& plan, Actuator& actuator, const std::string& plugin,
                             const ExecutionOptions& options,
                             const std::filesystem::path& output_dir, const std::string& run_name,
                             const std::atomic<bool>* stop, const std::atomic<int>* stop_signal) {
  ExecutionResult result;
  auto not_executed = [&](std::string why) {
    result.status = StageStatus::kInfeasible;
    result.reason = "not executed: " + std::move(why);
    return result;
  };
  if (!plan.feasible) return not_executed("the plan is infeasible (" + plan.reason + ")");
  if (!plan.hand) return not_executed("the plan has no hand (add hand: to the config)");
  if (!plan.ik) return not_executed("the plan has no joint targets (add stages.ik to the config)");
  const ActuatorSetup setup = actuator_setup(plan, output_dir, run_name);
  result.q_command_rad = setup.q_target_rad;

  guarded(plugin, "configure", [&] { actuator.configure(setup); });
  TorqueOffGuard torque_off(actuator);
  guarded(plugin, "activate", [&] { actuator.activate(); });
  if (stop && stop->load()) {
    result.interrupted = true;
  } else {
    guarded(plugin, "command", [&] { actuator.command({setup.q_target_rad, options.duration_s}); });
    result.executed = true;
    double waited = 0.0;
    while (true) {
      if (stop && stop->load()) {
        result.interrupted = true;
        break;
      }
      guarded(plugin, "wait", [&] { actuator.wait(options.period_s); });
      waited += options.period_s;
      const JointState state = guarded(plugin, "read", [&] { return actuator.read(); });
      result.samples.push_back({state.stamp_s, state.q_rad, state.busy});
      for (const auto& f : state.faults) {
        if (std::find(result.faults.begin(), result.faults.end(), f) == result.faults.end()) {
          result.faults.push_back(f);
        }
      }
      // A signal during wait() or read() (the actuator may have turned torque off for it):
      // this poll is the last, and the run ends as interrupted, not as whatever it looked like.
      if (stop && stop->load()) {
        result.interrupted = true;
        break;
      }
      if (!state.busy) break;
      if (waited >= options.timeout_s - 0.5 * options.period_s) {
        result.timed_out = true;
        break;
      }
    }
  }
  result.report = guarded(plugin, "report", [&] { return actuator.report(); });
  // torque_off deactivates on leaving; do it now so that the report below is after it.
  actuator.deactivate();

  if (!result.samples.empty()) {
    const auto& q = result.samples.back().q_rad;
    for (std::size_t k = 0; k < q.size() && k < result.q_command_rad.size(); ++k) {
      result.max_final_joint_error_rad =
          std::max(result.max_final_joint_error_rad, std::abs(q[k] - result.q_command_rad[k]));
    }
  }
  std::vector<std::string> why;
  if (result.interrupted && stop_signal && stop_signal->load() != 0) {
    result.interrupted_by = signal_name(stop_signal->load());
    why.push_back("interrupted by " + result.interrupted_by + "; the actuator was deactivated");
  } else if (result.interrupted) {
    why.push_back("interrupted (stop requested); the actuator was deactivated");
  }
  if (result.timed_out) {
    why.push_back(
        fmt::format("timeout: still busy after {:.6g} s (execution.timeout)", options.timeout_s));
  }
  if (!result.faults.empty()) {
    std::string f;
    for (const auto& x : result.faults) f += (f.empty() ? "" : ", ") + x;
    why.push_back("faults: " + f);
  }
  // The report against the Actuator contract (result_checks.hpp), naming the plugin's library
  // when the plan built it (compare's `simulate:` actuators are not among the plan's stages).
  if (const std::string bad = check_execution_report(result.report); !bad.empty()) {
    StageInfo stage{"actuator", plugin, {}, {}};
    for (const StageInfo& s : plan.stages) {
      if (s.stage == "actuator" && s.plugin == plugin) stage.library = s.library;
    }
    why.push_back(stage.library.empty() ? "actuator plugin '" + plugin + "': " + bad
                                        : plugin_violation(stage, bad));
  }
  if (result.report.status != StageStatus::kOk) {
    why.push_back(result.report.reason.empty() ? std::string("the actuator reports a failure")
                                               : result.report.reason);
  }
  for (const auto& w : why) result.reason += (result.reason.empty() ? "" : "; ") + w;
  if (!why.empty()) result.status = StageStatus::kFailed;
  return result;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGQUIT:
      return "SIGQUIT";
    default:
      return "signal " + std::to_string(sig);
  }
}

std::string joint_samples_csv(const ExecutionResult& r) {
  std::string out = "t_s,busy";
  for (std::size_t k = 1; k <= r.q_command_rad.size(); ++k) out += fmt::format(",q_cmd_{}_rad", k);
  for (std::size_t k = 1; k <= r.q_command_rad.size(); ++k) out += fmt::format(",q_{}_rad", k);
  out += '\n';
  for (const JointSample& s : r.samples) {
    out += fmt::format("{:.10g},{}", s.t_s, s.busy ? 1 : 0);
    for (double q : r.q_command_rad) out += fmt::format(",{:.10g}", q);
    for (double q : s.q_rad) out += fmt::format(",{:.10g}", q);
    out += '\n';
  }
  return out;
}

}  // namespace graspkit
