#pragma once
// Forward kinematics of one finger (a serial revolute chain from the palm frame H to the
// fingertip centre F, graspkit::FingerModel), and its 3xN position Jacobian.
//
// Convention (docs/hand.md): joint k's frame after its rotation is
//   X_HJk(q) = X_HJ(k-1)(q) * X_PJk * AngleAxis(q_k, axis_Jk),   X_HJ(-1) = identity,
// so its origin o_k does not depend on q_k and its axis in H is z_k = R_HJk axis_Jk. The
// fingertip centre is p_HF = X_HJ(N-1) * p_LF. Column k of the position Jacobian is
// z_k x (p_HF - o_k) (analytic, no finite differences).
//
// Joint values are in rad; positions in m, in H. Joint limits are not applied here.
// Every function throws std::invalid_argument when q.size() != finger.joints.size().
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "graspkit/types.hpp"

#include "graspkit/hand.hpp"
#include "graspkit/params.hpp"

namespace graspkit::kinematics {

struct FingerPose {
  std::vector<Eigen::Isometry3d> X_HJ;             // one per joint, after its own rotation
  Eigen::Vector3d p_HF = Eigen::Vector3d::Zero();  // the fingertip centre in H
};

[[nodiscard]] FingerPose forward_kinematics(const FingerModel& finger, std::span<const double> q);

// The fingertip centre only; allocation-free.
[[nodiscard]] Eigen::Vector3d fingertip_position(const FingerModel& finger,
                                                 std::span<const double> q);

// The same centre and the last link's orientation in H (one walk of the chain; R_HL is the
// identity for a finger without joints).
[[nodiscard]] Eigen::Vector3d fingertip_position(const FingerModel& finger,
                                                 std::span<const double> q, Eigen::Matrix3d& R_HL);

// 3 x N, column k = d p_HF / d q_k.
[[nodiscard]] Eigen::Matrix3Xd position_jacobian(const FingerModel& finger,
                                                 std::span<const double> q);

// Both at once, allocation-free: J must already be 3 x N (throws std::invalid_argument if not).
void fingertip_and_jacobian(const FingerModel& finger, std::span<const double> q,
                            Eigen::Vector3d& p_HF, Eigen::Ref<Eigen::Matrix3Xd> J);

// Total joint count of a hand, and the offset of finger i's first joint in the flat q vector
// (IkRequest::q_seed_rad, IkResult::q_rad).
[[nodiscard]] std::size_t joint_count(const HandModel& hand) noexcept;
[[nodiscard]] std::size_t joint_offset(const HandModel& hand, std::size_t finger) noexcept;

// `reach_tolerance`, declared alike by the shipped IK plugins. The pipeline reads it from the ik
// stage's parameters to size the palm search's reach prefilter, so its name and meaning are shared.
inline constexpr ParamDecl kReachToleranceParam = {
    .name = "reach_tolerance",
    .type = ParamType::kDouble,
    .default_yaml = "1e-6",
    .unit = "m",
    .min = 0.0,
    .max = 1.0,
    .doc = "a finger is reachable when |FK(q) - target| is at most this"};

// Why an IkRequest cannot be served (no hand, one target per finger missing, a seed of the
// wrong length), or "" when it is well-formed. Shared by the IK plugins.
[[nodiscard]] std::string check_ik_request(const IkRequest& request);

// The early exit of IkRequest::stop_at_unreachable, shared by the IK plugins: finger `finger`
// cannot reach its target, so the fingers after it are not solved. Sets their residual_m to NaN
// (residual_m must already hold one entry per finger), status kInfeasible and the reason naming
// the finger; q_rad and reachable are left as the solver filled them. Returns result.
IkResult& stop_at_unreachable_finger(const HandModel& hand, std::size_t finger, IkResult& result);

// True when lower - tol <= q_k <= upper + tol for every joint.
[[nodiscard]] bool within_limits(const FingerModel& finger, std::span<const double> q,
                                 double tol = 0.0) noexcept;

// Moves q (within the joint limits, clamped first) towards the configuration whose fingertip is
// nearest to p_HF_target: a bounded Levenberg-Marquardt (joints at a limit whose gradient
// pushes outwards are frozen for the step) for at most max_iterations steps, stopping when the
// distance or the step falls below 1e-13 m / 1e-14 rad. Returns |FK(q) - target| at the end: a
// local minimum, so an upper bound on the distance from the target to the reachable set.
double descend_within_limits(const FingerModel& finger, const Eigen::Vector3d& p_HF_target,
                             std::span<double> q, int max_iterations = 100);

}  // namespace graspkit::kinematics
