#include "graspkit/simulation/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace graspkit::simulation {

Eigen::Isometry3d object_pose(const BodyState& s, const MassProperties& m) {
  const Eigen::Matrix3d R = s.q_WO.toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = s.p_WBcm - R * m.p_OBcm;
  return X;
}

BodyState state_at(const Eigen::Isometry3d& X_WO, const MassProperties& m) {
  BodyState s;
  s.q_WO = Eigen::Quaterniond(X_WO.linear()).normalized();
  s.p_WBcm = X_WO * m.p_OBcm;
  return s;
}

Eigen::Vector3d point_velocity(const BodyState& s, const Eigen::Vector3d& p_W) {
  return s.v_WBcm + s.w_WB.cross(p_W - s.p_WBcm);
}

double kinetic_energy(const BodyState& s, const MassProperties& m) {
  const Eigen::Matrix3d R = s.q_WO.toRotationMatrix();
  const Eigen::Matrix3d I_W = R * m.I_Bcm_O * R.transpose();
  return 0.5 * m.mass_kg * s.v_WBcm.squaredNorm() + 0.5 * s.w_WB.dot(I_W * s.w_WB);
}

void step_semi_implicit(BodyState& s, const MassProperties& m, const Eigen::Vector3d& F_W,
                        const Eigen::Vector3d& tau_W, double dt) {
  const Eigen::Matrix3d R = s.q_WO.toRotationMatrix();
  const Eigen::Matrix3d I_W = R * m.I_Bcm_O * R.transpose();
  s.v_WBcm += F_W / m.mass_kg * dt;
  s.w_WB += I_W.ldlt().solve(tau_W - s.w_WB.cross(I_W * s.w_WB)) * dt;
  s.p_WBcm += s.v_WBcm * dt;
  const double angle = s.w_WB.norm() * dt;
  if (angle > 0.0) {
    s.q_WO = Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.w_WB.normalized())) * s.q_WO;
    s.q_WO.normalize();
  }
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace graspkit::simulation
