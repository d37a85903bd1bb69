#pragma once
// The joint torques the fingertip contact forces demand from the servos (tau = J^T f per finger,
// plus z_k . m for a contact's moment about its normal with torsional friction),
// as a ratio to the stall torque: > 1 means a real servo would give way.
#include <Eigen/Geometry>
#include <vector>

#include "graspkit/hand.hpp"
#include "graspkit/simulation/soft_contact.hpp"

namespace graspkit::simulation {

// X_WH the palm pose (lift included), q all joints in finger order, contacts one per finger.
[[nodiscard]] double joint_torque_ratio(const HandModel& hand, const Eigen::Isometry3d& X_WH,
                                        const std::vector<double>& q,
                                        const std::vector<ContactForce>& contacts,
                                        double stall_torque_nm);

}  // namespace graspkit::simulation
