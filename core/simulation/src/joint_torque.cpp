#include "graspkit/simulation/joint_torque.hpp"

#include <algorithm>
#include <span>

#include "graspkit/kinematics/forward.hpp"

namespace graspkit::simulation {

double joint_torque_ratio(const HandModel& hand, const Eigen::Isometry3d& X_WH,
                          const std::vector<double>& q, const std::vector<ContactForce>& contacts,
                          double stall_torque_nm) {
  double worst = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < hand.fingers.size() && i < contacts.size(); ++i) {
    const FingerModel& f = hand.fingers[i];
    const auto qi = std::span<const double>(q.data() + k, f.joints.size());
    k += f.joints.size();
    if (contacts[i].mode == ContactMode::kNone) continue;
    const Eigen::Matrix3Xd J = kinematics::position_jacobian(f, qi);
    // The object pushes back on the fingertip with -F; expressed in H for H's Jacobian.
    const Eigen::Vector3d f_H = X_WH.linear().transpose() * -contacts[i].force_on_object_W;
    Eigen::VectorXd torque = J.transpose() * f_H;
    if (contacts[i].moment_nm != 0.0) {
      // The moment about the normal (torsional friction) loads joint k through its axis z_k:
      // the rotational Jacobian's column. The object gets m n_hat (n_hat = -n_out), the fingertip
      // -m n_hat = m n_out.
      const kinematics::FingerPose pose = kinematics::forward_kinematics(f, qi);
      const Eigen::Vector3d m_H =
          X_WH.linear().transpose() * (contacts[i].moment_nm * contacts[i].n_out_W);
      for (std::size_t k2 = 0; k2 < f.joints.size(); ++k2) {
        torque(static_cast<Eigen::Index>(k2)) +=
            (pose.X_HJ[k2].linear() * f.joints[k2].axis_J).dot(m_H);
      }
    }
    worst = std::max(worst, torque.cwiseAbs().maxCoeff() / stall_torque_nm);
  }
  return worst;
}

}  // namespace graspkit::simulation
