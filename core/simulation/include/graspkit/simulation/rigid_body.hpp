#pragma once
// The object as a free 6-DOF rigid body in the world frame W (W = the object frame O the plan
// assumed: gravity along -z of W). The state is kept at the centre of mass Bcm; the object frame
// O is rigidly attached (p_OBcm from its mass properties).
#include <Eigen/Geometry>

#include "graspkit/simulation/mass_properties.hpp"

namespace graspkit::simulation {

struct BodyState {
  Eigen::Vector3d p_WBcm = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();  // orientation of O (and B) in W
  Eigen::Vector3d v_WBcm = Eigen::Vector3d::Zero();          // m/s, in W
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();            // angular velocity, rad/s, in W
};

// Pose of the object frame O in W.
[[nodiscard]] Eigen::Isometry3d object_pose(const BodyState& s, const MassProperties& m);
// A state at rest whose object frame O is at X_WO.
[[nodiscard]] BodyState state_at(const Eigen::Isometry3d& X_WO, const MassProperties& m);
// Velocity in W of the body point at p_W.
[[nodiscard]] Eigen::Vector3d point_velocity(const BodyState& s, const Eigen::Vector3d& p_W);
[[nodiscard]] double kinetic_energy(const BodyState& s, const MassProperties& m);

// One semi-implicit (symplectic) Euler step under the total force F_W (applied at Bcm) and the
// torque tau_W about Bcm: velocities first from the current forces, then the pose from the new
// velocities. The gyroscopic term w x I w is explicit; the orientation is advanced by the exact
// rotation exp(w dt) and renormalised, so it stays a rotation.
void step_semi_implicit(BodyState& s, const MassProperties& m, const Eigen::Vector3d& F_W,
                        const Eigen::Vector3d& tau_W, double dt);

// Roll, pitch, yaw (fixed axes x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll)), as palm_rpy.
[[nodiscard]] Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R);

}  // namespace graspkit::simulation
