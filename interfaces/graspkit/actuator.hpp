#pragma once
// Actuators (servo drivers, simulators) follow a lifecycle modelled on ros2_control's hardware
// components:
//
//   kUnconfigured --configure()--> kInactive --activate()--> kActive (torque on)
//        kActive --deactivate()--> kInactive (torque off)      any --finalize()--> kFinalized
//
// The public calls are non-virtual: they check the state, call the plugin's on_* hook, and on
// any exception from a hook they run on_deactivate() (torque off) before rethrowing, so the
// hardware ends in a safe state whatever the plugin does. command() and read() are refused
// unless the actuator is active. The host's handle calls finalize() before destroying the
// object, so an actuator always ends deactivated, on errors too.
//
// A host executes a plan as: configure(setup), activate(), command(targets), then
// { wait(period); read() } until read().busy is false, then report(), deactivate(). wait() is
// the actuator's clock: hardware sleeps in real time, a simulator integrates that long.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <variant>

#include "graspkit/export.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

// What the host knows when it configures an actuator: the hand, the problem (object, fingertip,
// friction), where the palm is, and the plan it is about to execute. A servo driver needs only
// the hand (servo data, limits); a simulator needs all of it.
struct ActuatorSetup {
  std::shared_ptr<const HandModel> hand;
  std::filesystem::path hand_file;  // the hand YAML (servo ids, offsets, limits): see load_hand
  GraspProblem problem;
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();  // palm frame H in the object frame O
  ContactSet contacts;
  ForcePlan forces;
  std::vector<Eigen::Vector3d> fingertip_targets_O;  // Eq. 9, fingertip centres in O
  std::vector<double> q_target_rad;                  // all fingers' joints in order
  std::filesystem::path output_dir;                  // where to write files; empty: write none
  std::string run_name;                              // stem for file names
};

// The actuator's own account of an execution, in the order it wants it printed. Values are
// JSON-like: null, bool, number or string. A file it wrote is a string field (e.g. "csv" -> path).
using ReportValue = std::variant<std::monostate, bool, double, std::string>;
struct ExecutionReport {
  StageStatus status = StageStatus::kOk;  // kFailed: the execution did not do what was asked
  std::string reason;
  std::vector<std::pair<std::string, ReportValue>> fields;
  std::vector<std::string> faults;
};

class GRASPKIT_EXPORT Actuator {
 public:
  static constexpr const char* kInterfaceName = "graspkit.Actuator";
  static constexpr unsigned kVersionMajor = 2;
  static constexpr unsigned kVersionMinor = 0;

  enum class State { kUnconfigured, kInactive, kActive, kFinalized };

  virtual ~Actuator();

  void configure(const ActuatorSetup& setup);
  void activate();
  void command(const JointCommand& command);
  JointState read();
  void wait(double seconds);  // active only; advances the actuator's clock
  ExecutionReport report();   // any state after configure
  void deactivate() noexcept;
  void finalize() noexcept;
  State state() const noexcept { return state_; }

 protected:
  virtual void on_configure(const ActuatorSetup& setup) = 0;
  virtual void on_activate() = 0;
  virtual void on_command(const JointCommand& command) = 0;
  virtual JointState on_read() = 0;
  // Must not fail: it is the safe-state path. Turn torque off, release what can be released.
  virtual void on_deactivate() noexcept = 0;
  virtual void on_finalize() noexcept {}
  // Default: sleep in real time. A simulator overrides it to integrate `seconds`.
  virtual void on_wait(double seconds);
  virtual ExecutionReport on_report() { return {}; }

 private:
  void require(State wanted, const char* call) const;
  State state_ = State::kUnconfigured;
};

GRASPKIT_EXPORT const char* to_string(Actuator::State state);

}  // namespace graspkit
