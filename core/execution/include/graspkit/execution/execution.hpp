#pragma once
// Executing a plan on an Actuator (the host side of the lifecycle in graspkit/actuator.hpp):
//
//   configure(setup from the plan) -> activate() -> command(q targets, duration)
//   -> { wait(period); read() } until read().busy is false, the timeout, or a stop request
//   -> report() -> deactivate()
//
// The actuator is left inactive (torque off) on every path: success, timeout, stop request
// (Ctrl-C), a fault, or an exception from the plugin (rethrown as PluginError naming it). An
// infeasible plan, or one without joint targets, is not executed: the result says why.
// The host records the commanded and the read joint angles at every poll.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {

// The `execution:` section of a config (docs/config.md); all times in s, on the actuator's
// clock (wall time for hardware, simulated time for a simulator).
struct ExecutionOptions {
  double duration_s = 1.0;  // playtime of the command: the servos reach the targets over it
  double period_s = 0.01;   // poll period: wait(period) then read()
  double timeout_s = 60.0;  // give up (and deactivate) when the actuator is still busy
};
ExecutionOptions execution_options(const Config& config);

struct JointSample {
  double t_s = 0.0;           // the actuator's stamp
  std::vector<double> q_rad;  // read
  bool busy = false;
};

struct ExecutionResult {
  bool executed = false;  // the actuator was commanded
  StageStatus status = StageStatus::kOk;
  std::string reason;  // why not executed, or what went wrong
  bool timed_out = false;
  bool interrupted = false;
  std::string interrupted_by;  // the signal's name ("SIGTERM") when a stop signal was given
  ExecutionReport report;      // the actuator's own account (empty when not executed)
  std::vector<double> q_command_rad;
  std::vector<JointSample> samples;
  double max_final_joint_error_rad = 0.0;  // |q_read - q_command| at the end
  std::vector<std::string> faults;         // from read()
};

// The ActuatorSetup a plan gives: hand, hand file, problem, palm pose, contacts, forces,
// targets, IK joint targets. Throws std::invalid_argument when the plan has no hand or no IK.
ActuatorSetup actuator_setup(const PlanResult& plan, const std::filesystem::path& output_dir,
                             const std::string& run_name);

// `plugin` names the actuator in errors. `stop` (may be null) is polled before every wait and
// after every read: set it from a signal handler to stop cleanly. `stop_signal` (may be null)
// holds the number of the signal that set it, which the result then names.
ExecutionResult execute_plan(const PlanResult& plan, Actuator& actuator, const std::string& plugin,
                             const ExecutionOptions& options,
                             const std::filesystem::path& output_dir, const std::string& run_name,
                             const std::atomic<bool>* stop = nullptr,
                             const std::atomic<int>* stop_signal = nullptr);

// "SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT", else "signal N".
std::string signal_name(int sig);

// The commanded and read joint angles as CSV: t_s, busy, then q_cmd_k and q_k per joint.
std::string joint_samples_csv(const ExecutionResult& result);

}  // namespace graspkit
