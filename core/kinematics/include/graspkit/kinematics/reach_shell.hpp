#pragma once
// A necessary condition for a fingertip target to be reachable, cheaper than IK: the target must
// lie in the finger's workspace shell. Used by the spatial palm search to reject a (finger,
// target) pair before asking the IK stage (core/pipeline/src/spatial_palm_search.cpp); it only
// rejects targets that no joint values within the limits bring within `tolerance_m`, so it never
// rejects what IK accepts (tests/unit/kinematics/reach_shell_test.cpp).
//
// For fingers made of an abduction joint followed by two parallel flexion joints perpendicular to
// it (the reference hand; the analytic IK plugin's structure), in the first joint's frame A
// (X_PJ of joint 1) with z the abduction axis and y the flexion axis:
//   - every fingertip position is P(q) = Rz(q1) (Im c, e, Re c), c = o2 + e^{i q2} w(q3) in the
//     flexion plane (c = z + i x; e the constant offset along y), w = c23 + e^{i s q3} c3t;
//   - so P lies at distance |w(q3)| from Q(q1) = Rz(q1) (Im o2, e, Re o2), a point on the circle
//     of radius rho = sqrt(Im o2^2 + e^2) about z at height Re o2 (the flexion axis's foot);
//   - |w(q3)|^2 = l1^2 + l2^2 + 2 l1 l2 cos(s q3 - b12) (b12 = arg c23 - arg c3t), whose range
//     over q3's limits is [w_min, w_max] (the elbow's inner and outer radius);
//   - the abduction q1 keeps the tip in the half-planes at azimuth q1 + atan2(e, +-|Im c|).
// A target T reachable within tol has a q with |P(q) - T| <= tol, so the distance from T to the
// circle is at most w_max + tol and its farthest distance at least w_min - tol; and T's azimuth
// about z lies within the abduction's range widened by the angle tol subtends (below). Tested
// with the full circle for the radii (any q1) and with the abduction limits for the azimuth.
#include <Eigen/Geometry>

#include "graspkit/hand.hpp"

namespace graspkit::kinematics {

class FingerReachShell {
 public:
  // The finger's shell; `valid()` is false when the finger lacks the structure above (within
  // `structure_tolerance` on |a1 . a2| and |a2 x a3|), and then may_reach is always true.
  explicit FingerReachShell(const FingerModel& finger, double structure_tolerance = 1e-9);

  [[nodiscard]] bool valid() const noexcept { return valid_; }
  // False only when no joint values within the limits put the fingertip within tolerance_m of
  // p_H (a point in the palm frame H).
  [[nodiscard]] bool may_reach(const Eigen::Vector3d& p_H, double tolerance_m) const noexcept;

  [[nodiscard]] double inner_radius_m() const noexcept { return w_min_; }
  [[nodiscard]] double outer_radius_m() const noexcept { return w_max_; }

 private:
  bool valid_ = false;
  Eigen::Isometry3d X_AH_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d x_ = Eigen::Vector3d::UnitX(), y_ = Eigen::Vector3d::UnitY(),
                  z_ = Eigen::Vector3d::UnitZ();
  double height_ = 0;  // Re o2: the circle's height along z
  double rho_ = 0;     // the circle's radius
  double w_min_ = 0, w_max_ = 0;
  // The abduction's range and the largest |q1 - azimuth| offset between the joint angle and the
  // tip's azimuth about z (atan2(e, +-|Im c|), |Im c| >= 0 free): the azimuths the tip can take
  // are within [lo, hi] + [-offset, offset] or that interval turned by pi (Im c < 0).
  double q1_lo_ = 0, q1_hi_ = 0;
  double e_ = 0;
  bool azimuth_test_ = false;
};

}  // namespace graspkit::kinematics
