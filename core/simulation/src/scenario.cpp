#include "graspkit/simulation/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspkit::simulation {

Scenario::Scenario(ScenarioParams scenario, const SimWorld& world) : p_(scenario) { record(world); }

void Scenario::command(SimWorld& world, const std::vector<double>& q_goal, double duration_s) {
  world.command(q_goal, duration_s);
  phase_ = Phase::kMoving;
  phase_start_ = command_time_ = world.time();
  hold_done_ = false;
  first_touch_.assign(world.contacts().size(), -1.0);
  closed_ = false;
  X_WO_command_ = world.X_WO();
}

void Scenario::advance(SimWorld& world, double seconds) {
  t_goal_ += seconds;
  // Half a step of slack: a float sum of periods must not skip or add a step.
  while (world.time() + 0.5 * p_.dt_s <= t_goal_) step_once(world);
}

int touching(const SimWorld& world) {
  int n = 0;
  for (const ContactForce& c : world.contacts()) n += c.mode != ContactMode::kNone ? 1 : 0;
  return n;
}

void Scenario::step_once(SimWorld& world) {
  const double t = world.time();
  switch (phase_) {
    case Phase::kMoving:
      if (!world.servos().moving(t)) {
        phase_ = Phase::kHold;
        phase_start_ = hold_start_ = t;
        window_speed_ = window_angular_ = 0.0;
      }
      break;
    case Phase::kHold:
      if (t - phase_start_ >= p_.hold_s - 0.5 * p_.dt_s) {
        hold_done_ = true;
        X_WO_hold_ = world.X_WO();
        contacts_hold_ = touching(world);
        phase_start_ = t;
        phase_ = p_.lift_height_m > 0 ? Phase::kLift : Phase::kDone;
      }
      break;
    case Phase::kLift: {
      const double T = p_.lift_height_m / p_.lift_speed_m_s;
      const double s = std::min(1.0, (t - phase_start_) / T);
      world.set_hand_lift(p_.lift_height_m * (1 - std::cos(std::numbers::pi * s)) / 2);
      if (s >= 1.0) {
        phase_ = Phase::kLiftHold;
        phase_start_ = t;
      }
      break;
    }
    case Phase::kLiftHold:
      if (t - phase_start_ >= p_.lift_hold_s - 0.5 * p_.dt_s) phase_ = Phase::kDone;
      break;
    case Phase::kIdle:
    case Phase::kDone:
      break;
  }
  world.step(p_.dt_s);
  ++steps_;
  if (!closed_ && (phase_ == Phase::kMoving || phase_ == Phase::kHold)) track_closing(world);
  // Over the lift and its hold (the hold without a lift): what carrying the weight takes from
  // the limit surfaces, not the closing's twist (docs/simulation.md, "Torsion").
  const bool carrying = p_.lift_height_m > 0
                            ? phase_ == Phase::kLift || phase_ == Phase::kLiftHold ||
                                  (phase_ == Phase::kDone && hold_done_)
                            : phase_ == Phase::kHold;
  if (world.torsional_friction() && carrying) {
    const std::vector<ContactForce>& contacts = world.contacts();
    if (max_moment_.size() != contacts.size()) {
      max_moment_.assign(contacts.size(), 0.0);
      max_torsion_use_.assign(contacts.size(), 0.0);
      max_friction_use_.assign(contacts.size(), 0.0);
    }
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const ContactForce& c = contacts[i];
      if (c.mode == ContactMode::kNone) continue;
      max_moment_[i] = std::max(max_moment_[i], std::abs(c.moment_nm));
      max_torsion_use_[i] = std::max(max_torsion_use_[i], c.torsion_use);
      max_friction_use_[i] = std::max(max_friction_use_[i], c.friction_use);
    }
  }
  if (phase_ == Phase::kHold && world.time() >= hold_start_ + p_.hold_s - p_.settle_window_s) {
    window_speed_ = std::max(window_speed_, world.body().v_WBcm.norm());
    window_angular_ = std::max(window_angular_, world.body().w_WB.norm());
  }
  if (world.time() + 1e-12 >= next_record_) record(world);
}

void Scenario::track_closing(const SimWorld& world) {
  const std::vector<ContactForce>& contacts = world.contacts();
  bool all = true;
  for (std::size_t i = 0; i < contacts.size() && i < first_touch_.size(); ++i) {
    if (first_touch_[i] < 0 && contacts[i].mode != ContactMode::kNone)
      first_touch_[i] = world.time() - command_time_;
    all = all && first_touch_[i] >= 0;
  }
  if (all) {
    closed_ = true;
    X_WO_closed_ = world.X_WO();
  }
}

void Scenario::record(const SimWorld& world) {
  Sample s;
  s.t_s = world.time();
  const Eigen::Isometry3d X = world.X_WO();
  s.p_WO = X.translation();
  s.rpy = rpy_of(X.linear());
  s.hand_lift_m = world.hand_lift();
  for (std::size_t i = 0; i < world.contacts().size(); ++i) {
    const ContactForce& c = world.contacts()[i];
    s.fingers.push_back({c.normal_n, c.tangential_W.norm(), c.depth_m,
                         world.contact_memory()[i].slip_m, static_cast<int>(c.mode), c.moment_nm,
                         c.friction_use});
  }
  samples_.push_back(std::move(s));
  max_torque_ratio_ = std::max(max_torque_ratio_, world.torque_ratio());
  next_record_ += p_.record_period_s;
}

SimSummary Scenario::summary(const SimWorld& world) const {
  SimSummary out;
  out.simulated_s = world.time();
  out.steps = steps_;
  out.max_torque_ratio = max_torque_ratio_;
  out.torsion = world.torsional_friction();
  out.max_moment_nm = max_moment_;
  out.max_torsion_use = max_torsion_use_;
  out.max_friction_use = max_friction_use_;
  for (const ContactMemory& m : world.contact_memory())
    out.max_slip_m = std::max(out.max_slip_m, m.slip_m);
  out.contacts_at_end = touching(world);
  const std::size_t fingers = world.contacts().size();
  const Eigen::Isometry3d X_end = hold_done_ ? X_WO_hold_ : world.X_WO();
  out.final_position_m = X_end.translation();
  out.final_rpy_rad = rpy_of(X_end.linear());
  out.final_position_error_m = X_end.translation().norm();
  out.final_rotation_error_rad = Eigen::AngleAxisd(X_end.linear()).angle();
  out.contacts_at_hold_end = hold_done_ ? contacts_hold_ : out.contacts_at_end;
  out.max_speed_in_window_m_s = window_speed_;
  out.max_angular_speed_in_window_rad_s = window_angular_;
  // Settling: the last sample from the command to the end of the hold outside the band around
  // the hold's final pose.
  double last_out = command_time_;
  for (const Sample& s : samples_) {
    if (s.t_s < command_time_ || (hold_done_ && s.t_s > hold_start_ + p_.hold_s)) continue;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const double dp = (s.p_WO - X_end.translation()).norm();
    const double da = Eigen::AngleAxisd(R.transpose() * X_end.linear()).angle();
    if (dp > p_.settle_band_m || da > p_.settle_band_rad) last_out = s.t_s;
  }
  out.settling_time_s = last_out - command_time_;
  out.report_closing = p_.report_closing;
  out.first_touch_s = first_touch_;
  out.closed = closed_;
  if (closed_ && !first_touch_.empty()) {
    const auto [lo, hi] = std::minmax_element(first_touch_.begin(), first_touch_.end());
    out.touch_spread_s = *hi - *lo;
  }
  const Eigen::Isometry3d X_close = closed_ ? X_WO_closed_ : X_end;
  out.closing_slide_m = (X_close.translation() - X_WO_command_.translation()).norm();
  out.closing_rotation_rad =
      Eigen::AngleAxisd(X_WO_command_.linear().transpose() * X_close.linear()).angle();
  std::vector<std::string> why;
  const bool hold_reached = hold_done_ || phase_ == Phase::kHold;
  if (!hold_reached) why.push_back("the hold phase was not reached");
  out.converged = hold_reached && out.contacts_at_hold_end == static_cast<int>(fingers) &&
                  window_speed_ < p_.converged_speed_m_s &&
                  window_angular_ < p_.converged_angular_speed_rad_s;
  if (hold_reached && !out.converged) {
    why.push_back(fmt::format(
        "not converged: {} of {} fingers touch at the end of the hold, speed up to {:.3g} m/s "
        "(limit {:.3g}), angular speed up to {:.3g} rad/s (limit {:.3g}) in the last {:.3g} s",
        out.contacts_at_hold_end, fingers, window_speed_, p_.converged_speed_m_s, window_angular_,
        p_.converged_angular_speed_rad_s, p_.settle_window_s));
  }
  // Where the object should be if it moved with the hand since the end of the hold.
  Eigen::Vector3d expected = X_end.translation();
  expected.z() += world.hand_lift();
  const double off = (world.X_WO().translation() - expected).norm();
  out.lost = out.contacts_at_end < 2 || off > p_.lost_distance_m;
  if (out.lost) {
    why.push_back(
        fmt::format("object lost: {} of {} fingers touch at the end, {:.4g} m from "
                    "where the hand carried it (limit {:.3g} m)",
                    out.contacts_at_end, fingers, off, p_.lost_distance_m));
  }
  if (p_.lift_height_m > 0) {
    out.lift_error_m = off;
    const bool lifted = phase_ == Phase::kDone && hold_done_;
    out.held = lifted && !out.lost && off <= p_.held_tolerance_m;
    if (!lifted) {
      why.push_back("the lift did not finish");
    } else if (!*out.held && !out.lost) {
      why.push_back(
          fmt::format("dropped: the object is {:.4g} m from where the hand carried it "
                      "(limit {:.3g} m)",
                      off, p_.held_tolerance_m));
    }
  }
  for (const auto& w : why) out.reason += (out.reason.empty() ? "" : "; ") + w;
  return out;
}

}  // namespace graspkit::simulation
