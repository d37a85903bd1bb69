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
  const JointPath* path = p_.approach_path.get();
  on_path_ = path && path->size() >= 2 && path->front() == q_ && path->back() == q_goal;
  if (!on_path_) return;
  // Even steps along the path, each at least as long as its largest joint move takes at the
  // speed limit: the reference never outruns the servo, so every joint keeps to the same clock.
  const std::size_t segments = path->size() - 1;
  path_t_.assign(path->size(), 0.0);
  for (std::size_t i = 1; i < path->size(); ++i) {
    double dq = 0.0;
    for (std::size_t k = 0; k < q_.size(); ++k)
      dq = std::max(dq, std::abs((*path)[i][k] - (*path)[i - 1][k]));
    path_t_[i] = path_t_[i - 1] +
                 std::max(duration_ / static_cast<double>(segments), dq / p_.max_speed_rad_s);
  }
  duration_ = path_t_.back();
  segment_ = 0;
}

void ServoBank::step(double t_s, double dt) {
  // The exact first-order update over dt (stable for any dt, unlike (ref - q) dt / tau).
  const double alpha = 1.0 - std::exp(-dt / p_.time_constant_s);
  if (on_path_) {
    const JointPath& path = *p_.approach_path;
    const double tau = std::clamp(t_s + dt - t0_, 0.0, duration_);
    while (segment_ + 2 < path_t_.size() && tau > path_t_[segment_ + 1]) ++segment_;
    const double t_a = path_t_[segment_], t_b = path_t_[segment_ + 1];
    const double s = t_b > t_a ? std::clamp((tau - t_a) / (t_b - t_a), 0.0, 1.0) : 1.0;
    const std::vector<double>&a = path[segment_], &b = path[segment_ + 1];
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const double ref = a[k] + s * (b[k] - a[k]);
      const double dq =
          std::clamp(alpha * (ref - q_[k]), -p_.max_speed_rad_s * dt, p_.max_speed_rad_s * dt);
      q_[k] += dq;
      qdot_[k] = dq / dt;
    }
    return;
  }
  const double s = duration_ > 0 ? std::clamp((t_s + dt - t0_) / duration_, 0.0, 1.0) : 1.0;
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
