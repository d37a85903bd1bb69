#include "graspkit/pipeline/palm_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspkit {

double joint_limit_margin(const HandModel& hand, const std::vector<double>& q_rad) {
  double margin = std::numeric_limits<double>::infinity();
  std::size_t k = 0;
  for (const FingerModel& f : hand.fingers) {
    for (const JointModel& j : f.joints) {
      if (k >= q_rad.size()) return -std::numeric_limits<double>::infinity();
      margin = std::min({margin, q_rad[k] - j.lower_rad, j.upper_rad - q_rad[k]});
      ++k;
    }
  }
  return margin;
}

Eigen::Isometry3d palm_down_pose(const Eigen::Vector3d& xyz, double yaw_rad) {
  return Eigen::Translation3d(xyz) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
}

std::vector<FingerReach> finger_reach_spheres(const HandModel& hand, double slack_m) {
  std::vector<FingerReach> reach;
  for (const FingerModel& f : hand.fingers) {
    FingerReach r{Eigen::Vector3d::Zero(), f.p_LF.norm() + slack_m};
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const Eigen::Vector3d t = f.joints[k].X_PJ.translation();
      if (k == 0) {
        r.base_H = t;
      } else {
        r.max_m += t.norm();
      }
    }
    reach.push_back(r);
  }
  return reach;
}

HandSpan hand_span_bounds(const HandModel& hand, double slack_m) {
  const std::vector<FingerReach> reach = finger_reach_spheres(hand, slack_m);
  HandSpan span;
  if (reach.empty()) return span;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const FingerReach& r : reach) centroid += r.base_H;
  centroid /= static_cast<double>(reach.size());
  for (std::size_t i = 0; i < reach.size(); ++i) {
    span.reach_m = std::max(span.reach_m, (reach[i].base_H - centroid).norm() + reach[i].max_m);
    for (std::size_t j = i + 1; j < reach.size(); ++j) {
      span.span_m = std::max(span.span_m, (reach[i].base_H - reach[j].base_H).norm() +
                                              reach[i].max_m + reach[j].max_m);
    }
  }
  return span;
}

PalmSearchResult search_palm_pose(const std::shared_ptr<const HandModel>& hand, IkSolver& ik,
                                  const HandCollisionChecker& collision,
                                  const std::vector<Eigen::Vector3d>& targets_O,
                                  const std::vector<double>& tip_deformation_m,
                                  const PalmSearchOptions& options) {
  PalmSearchResult result;
  if (targets_O.empty()) {
    result.reason = "no fingertip targets";
    return result;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : targets_O) centroid += p;
  centroid /= static_cast<double>(targets_O.size());

  // The reach prefilter (PalmSearchOptions::reach_slack_m). Without one target per finger there
  // is none (the IK stage reports the mismatch).
  const std::vector<FingerReach> reach = targets_O.size() == hand->fingers.size()
                                             ? finger_reach_spheres(*hand, options.reach_slack_m)
                                             : std::vector<FingerReach>{};
  const auto out_of_reach = [&reach](const std::vector<Eigen::Vector3d>& p_HF) {
    for (std::size_t i = 0; i < reach.size(); ++i) {
      if ((p_HF[i] - reach[i].base_H).norm() > reach[i].max_m) return true;
    }
    return false;
  };

  struct Candidate {
    double yaw, height, margin;
    IkResult ik;
  };
  std::vector<Candidate> reachable;
  const int yaw_steps =
      std::max(1, static_cast<int>(std::lround(2 * std::numbers::pi / options.yaw_step_rad)));
  const int height_steps = std::max(
      1, static_cast<int>(std::floor(
             (options.height_max_m - options.height_min_m) / options.height_step_m + 1e-9)) +
             1);
  IkRequest request;
  request.hand = hand;
  request.stop_at_unreachable = true;
  for (int iy = 0; iy < yaw_steps; ++iy) {
    const double yaw = -std::numbers::pi + 2 * std::numbers::pi * iy / yaw_steps;
    for (int ih = 0; ih < height_steps; ++ih) {
      const double height = options.height_min_m + ih * options.height_step_m;
      ++result.poses;
      const Eigen::Isometry3d X_HO =
          palm_down_pose({centroid.x(), centroid.y(), height}, yaw).inverse();
      request.p_HF_targets.clear();
      for (const Eigen::Vector3d& p : targets_O) request.p_HF_targets.push_back(X_HO * p);
      if (out_of_reach(request.p_HF_targets)) {
        ++result.out_of_reach_poses;
        continue;
      }
      IkResult solved = ik.solve(request);
      if (solved.status != StageStatus::kOk) continue;
      ++result.reachable_poses;
      const double margin = joint_limit_margin(*hand, solved.q_rad);
      reachable.push_back({yaw, height, margin, std::move(solved)});
    }
  }
  if (reachable.empty()) {
    result.reason = fmt::format(
        "no palm pose in the search reaches every target ({} poses: yaw step {:.3g} rad, height "
        "{:.3g}..{:.3g} m step {:.3g} m)",
        result.poses, options.yaw_step_rad, options.height_min_m, options.height_max_m,
        options.height_step_m);
    return result;
  }
  // Stable: ties keep grid order, so the result does not depend on the sort implementation.
  std::stable_sort(reachable.begin(), reachable.end(),
                   [](const Candidate& a, const Candidate& b) { return a.margin > b.margin; });
  std::string first_collision;
  for (Candidate& c : reachable) {
    const Eigen::Isometry3d X_OH = palm_down_pose({centroid.x(), centroid.y(), c.height}, c.yaw);
    HandCollisionReport report = collision.check(X_OH, c.ik.q_rad, tip_deformation_m);
    ++result.collision_checked;
    if (!report.collision_free) {
      if (first_collision.empty()) first_collision = report.reason;
      continue;
    }
    result.found = true;
    result.X_OH = X_OH;
    result.rpy = {std::numbers::pi, 0.0, c.yaw};
    result.ik = std::move(c.ik);
    result.collision = std::move(report);
    result.joint_margin_rad = c.margin;
    return result;
  }
  result.reason = fmt::format("{} palm poses reach every target but all collide (the best: {})",
                              result.reachable_poses, first_collision);
  return result;
}

}  // namespace graspkit
