#include "graspkit/simulation/servo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspkit::simulation {

ServoBank::ServoBank(ServoParams params, std::vector<double> q0)
    : p_(params), q_(q0), qdot_(q0.size(), 0.0), start_(q0), goal_(std::move(q0)) {}

void ServoBank::command(const std::vector<double>& q_goal, double duration_s, double t_s) {
  if (q_goal.size() != q_.size()) {
    throw std::invalid_argument("servo command has " + std::to_string(q_goal.size()) +
                                " joints, the hand " + std::to_string(q_.size()));
  }
  start_ = q_;
  goal_ = q_goal;
  t0_ = t_s;
  duration_ = std::max(0.0, duration_s);
}

void ServoBank::step(double t_s, double dt) {
  const double s = duration_ > 0 ? std::clamp((t_s + dt - t0_) / duration_, 0.0, 1.0) : 1.0;
  // The exact first-order update over dt (stable for any dt, unlike (ref - q) dt / tau).
  const double alpha = 1.0 - std::exp(-dt / p_.time_constant_s);
  for (std::size_t k = 0; k < q_.size(); ++k) {
    const double ref = start_[k] + s * (goal_[k] - start_[k]);
    const double dq =
        std::clamp(alpha * (ref - q_[k]), -p_.max_speed_rad_s * dt, p_.max_speed_rad_s * dt);
    q_[k] += dq;
    qdot_[k] = dq / dt;
  }
}

bool ServoBank::moving(double t_s) const {
  if (t_s < t0_ + duration_) return true;
  for (std::size_t k = 0; k < q_.size(); ++k) {
    if (std::abs(q_[k] - goal_[k]) > p_.goal_tolerance_rad) return true;
  }
  return false;
}

}  // namespace graspkit::simulation
