#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "graspkit/interfaces.hpp"

namespace graspkit {

Actuator::~Actuator() = default;

const char* to_string(Actuator::State state) {
  switch (state) {
    case Actuator::State::kUnconfigured: return "unconfigured";
    case Actuator::State::kInactive: return "inactive";
    case Actuator::State::kActive: return "active";
    case Actuator::State::kFinalized: return "finalized";
  }
  return "?";
}

void Actuator::require(State wanted, const char* call) const {
  if (state_ != wanted) {
    throw std::logic_error(std::string("Actuator::") + call + " needs state " + to_string(wanted) +
                           ", but the actuator is " + to_string(state_));
  }
}

void Actuator::configure(const ActuatorSetup& setup) {
  require(State::kUnconfigured, "configure");
  on_configure(setup);
  state_ = State::kInactive;
}

void Actuator::activate() {
  require(State::kInactive, "activate");
  try {
    on_activate();
  } catch (...) {
    on_deactivate();
    throw;
  }
  state_ = State::kActive;
}

void Actuator::command(const JointCommand& command) {
  require(State::kActive, "command");
  try {
    on_command(command);
  } catch (...) {
    deactivate();
    throw;
  }
}

JointState Actuator::read() {
  require(State::kActive, "read");
  try {
    return on_read();
  } catch (...) {
    deactivate();
    throw;
  }
}

void Actuator::wait(double seconds) {
  require(State::kActive, "wait");
  try {
    on_wait(seconds);
  } catch (...) {
    deactivate();
    throw;
  }
}

ExecutionReport Actuator::report() {
  if (state_ == State::kUnconfigured) {
    throw std::logic_error("Actuator::report needs a configured actuator");
  }
  return on_report();
}

void Actuator::on_wait(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

void Actuator::deactivate() noexcept {
  if (state_ == State::kActive) {
    on_deactivate();
    state_ = State::kInactive;
  }
}

void Actuator::finalize() noexcept {
  if (state_ == State::kFinalized) return;
  deactivate();
  on_finalize();
  state_ = State::kFinalized;
}

}  // namespace graspkit
