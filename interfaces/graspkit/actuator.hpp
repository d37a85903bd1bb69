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
#include <string>

#include "graspkit/export.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

class GRASPKIT_EXPORT Actuator {
 public:
  static constexpr const char* kInterfaceName = "graspkit.Actuator";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 0;

  enum class State { kUnconfigured, kInactive, kActive, kFinalized };

  virtual ~Actuator();

  void configure();
  void activate();
  void command(const JointCommand& command);
  JointState read();
  void deactivate() noexcept;
  void finalize() noexcept;
  State state() const noexcept { return state_; }

 protected:
  virtual void on_configure() = 0;
  virtual void on_activate() = 0;
  virtual void on_command(const JointCommand& command) = 0;
  virtual JointState on_read() = 0;
  // Must not fail: it is the safe-state path. Turn torque off, release what can be released.
  virtual void on_deactivate() noexcept = 0;
  virtual void on_finalize() noexcept {}

 private:
  void require(State wanted, const char* call) const;
  State state_ = State::kUnconfigured;
};

GRASPKIT_EXPORT const char* to_string(Actuator::State state);

}  // namespace graspkit
