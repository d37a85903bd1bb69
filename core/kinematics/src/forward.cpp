#include "graspkit/kinematics/forward.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace graspkit::kinematics {
namespace {

void check_size(const FingerModel& finger, std::span<const double> q) {
  if (q.size() != finger.joints.size()) {
    throw std::invalid_argument("finger '" + finger.name + "' has " +
                                std::to_string(finger.joints.size()) + " joints, got " +
                                std::to_string(q.size()) + " joint values");
  }
}

// Walks the chain; calls visit(k, R_HJk, o_k) for every joint, returns the fingertip centre.
template <class Visit>
Eigen::Vector3d walk(const FingerModel& finger, std::span<const double> q, Visit&& visit) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < finger.joints.size(); ++k) {
    const JointModel& j = finger.joints[k];
    t += R * j.X_PJ.translation();
    R = R * j.X_PJ.linear() * Eigen::AngleAxisd(q[k], j.axis_J).toRotationMatrix();
    visit(k, R, t);
  }
  return t + R * finger.p_LF;
}

}  // namespace

FingerPose forward_kinematics(const FingerModel& finger, std::span<const double> q) {
  check_size(finger, q);
  FingerPose pose;
  pose.X_HJ.resize(finger.joints.size());
  pose.p_HF =
      walk(finger, q, [&](std::size_t k, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
        pose.X_HJ[k].linear() = R;
        pose.X_HJ[k].translation() = t;
      });
  return pose;
}

Eigen::Vector3d fingertip_position(const FingerModel& finger, std::span<const double> q) {
  check_size(finger, q);
  return walk(finger, q, [](std::size_t, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
}

Eigen::Vector3d fingertip_position(const FingerModel& finger, std::span<const double> q,
                                   Eigen::Matrix3d& R_HL) {
  check_size(finger, q);
  R_HL.setIdentity();
  return walk(finger, q,
              [&](std::size_t, const Eigen::Matrix3d& R, const Eigen::Vector3d&) { R_HL = R; });
}

void fingertip_and_jacobian(const FingerModel& finger, std::span<const double> q,
                            Eigen::Vector3d& p_HF, Eigen::Ref<Eigen::Matrix3Xd> J) {
  check_size(finger, q);
  if (J.cols() != static_cast<Eigen::Index>(q.size())) {
    throw std::invalid_argument("fingertip_and_jacobian: J has " + std::to_string(J.cols()) +
                                " columns, finger '" + finger.name + "' has " +
                                std::to_string(q.size()) + " joints");
  }
  // Two passes, no buffer: the first leaves the axes z_k in J's columns and finds p, the second
  // revisits the origins o_k and turns column k into z_k x (p - o_k).
  p_HF = walk(finger, q, [&](std::size_t k, const Eigen::Matrix3d& R, const Eigen::Vector3d&) {
    J.col(static_cast<Eigen::Index>(k)) = R * finger.joints[k].axis_J;
  });
  const Eigen::Vector3d p = p_HF;
  walk(finger, q, [&](std::size_t k, const Eigen::Matrix3d&, const Eigen::Vector3d& o) {
    const Eigen::Vector3d z = J.col(static_cast<Eigen::Index>(k));
    J.col(static_cast<Eigen::Index>(k)) = z.cross(p - o);
  });
}

Eigen::Matrix3Xd position_jacobian(const FingerModel& finger, std::span<const double> q) {
  Eigen::Matrix3Xd J(3, static_cast<Eigen::Index>(finger.joints.size()));
  Eigen::Vector3d p;
  fingertip_and_jacobian(finger, q, p, J);
  return J;
}

std::size_t joint_count(const HandModel& hand) noexcept {
  std::size_t n = 0;
  for (const FingerModel& f : hand.fingers) n += f.joints.size();
  return n;
}

std::size_t joint_offset(const HandModel& hand, std::size_t finger) noexcept {
  std::size_t n = 0;
  for (std::size_t i = 0; i < finger && i < hand.fingers.size(); ++i) {
    n += hand.fingers[i].joints.size();
  }
  return n;
}

bool within_limits(const FingerModel& finger, std::span<const double> q, double tol) noexcept {
  if (q.size() != finger.joints.size()) return false;
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (!(q[k] >= finger.joints[k].lower_rad - tol && q[k] <= finger.joints[k].upper_rad + tol)) {
      return false;
    }
  }
  return true;
}

double descend_within_limits(const FingerModel& finger, const Eigen::Vector3d& p_HF_target,
                             std::span<double> q, int max_iterations) {
  check_size(finger, q);
  const auto n = static_cast<Eigen::Index>(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    q[k] = std::clamp(q[k], finger.joints[k].lower_rad, finger.joints[k].upper_rad);
  }
  Eigen::Matrix3Xd J(3, n);
  Eigen::Vector3d p;
  fingertip_and_jacobian(finger, q, p, J);
  Eigen::Vector3d r = p - p_HF_target;
  double cost = r.squaredNorm();
  double lambda = 1e-6;
  std::vector<double> trial(q.size());
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd g(n);
  for (int it = 0; it < max_iterations && cost > 1e-26; ++it) {
    g = J.transpose() * r;
    // Free joints: not at a limit that the descent direction -g pushes against.
    std::vector<Eigen::Index> free;
    for (Eigen::Index k = 0; k < n; ++k) {
      const JointModel& jm = finger.joints[static_cast<std::size_t>(k)];
      const double qk = q[static_cast<std::size_t>(k)];
      const bool at_lower = qk <= jm.lower_rad && g(k) > 0;
      const bool at_upper = qk >= jm.upper_rad && g(k) < 0;
      if (!at_lower && !at_upper) free.push_back(k);
    }
    if (free.empty()) break;
    const auto m = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd Jf(3, m);
    for (Eigen::Index c = 0; c < m; ++c) Jf.col(c) = J.col(free[static_cast<std::size_t>(c)]);
    const Eigen::MatrixXd JtJ = Jf.transpose() * Jf;
    const Eigen::VectorXd gf = Jf.transpose() * r;
    const double scale = std::max(JtJ.diagonal().maxCoeff(), 1e-12);
    bool improved = false;
    for (int tries = 0; tries < 30; ++tries) {
      A = JtJ;
      A.diagonal().array() += lambda * scale;
      const Eigen::VectorXd d = A.ldlt().solve(-gf);
      for (std::size_t k = 0; k < q.size(); ++k) trial[k] = q[k];
      for (Eigen::Index c = 0; c < m; ++c) {
        const auto k = static_cast<std::size_t>(free[static_cast<std::size_t>(c)]);
        trial[k] = std::clamp(q[k] + d(c), finger.joints[k].lower_rad, finger.joints[k].upper_rad);
      }
      const Eigen::Vector3d r_trial = fingertip_position(finger, trial) - p_HF_target;
      const double c_trial = r_trial.squaredNorm();
      if (c_trial < cost) {
        double moved = 0;
        for (std::size_t k = 0; k < q.size(); ++k)
          moved = std::max(moved, std::abs(trial[k] - q[k]));
        std::copy(trial.begin(), trial.end(), q.begin());
        cost = c_trial;
        lambda = std::max(lambda / 4, 1e-12);
        improved = moved > 1e-14;
        break;
      }
      lambda *= 8;
    }
    if (!improved) break;
    fingertip_and_jacobian(finger, q, p, J);
    r = p - p_HF_target;
    cost = r.squaredNorm();
  }
  return std::sqrt(cost);
}

std::string check_ik_request(const IkRequest& request) {
  if (!request.hand) return "IkRequest::hand is empty";
  const HandModel& hand = *request.hand;
  const std::size_t nf = hand.fingers.size();
  if (request.p_HF_targets.size() != nf) {
    return "got " + std::to_string(request.p_HF_targets.size()) +
           " fingertip targets for a hand with " + std::to_string(nf) + " fingers";
  }
  const std::size_t dof = joint_count(hand);
  if (!request.q_seed_rad.empty() && request.q_seed_rad.size() != dof) {
    return "q_seed_rad has " + std::to_string(request.q_seed_rad.size()) +
           " values, the hand has " + std::to_string(dof) + " joints";
  }
  return "";
}

IkResult& stop_at_unreachable_finger(const HandModel& hand, std::size_t finger, IkResult& result) {
  for (std::size_t k = finger + 1; k < hand.fingers.size() && k < result.residual_m.size(); ++k) {
    result.residual_m[k] = std::numeric_limits<double>::quiet_NaN();
  }
  result.status = StageStatus::kInfeasible;
  result.reason =
      "finger " + hand.fingers[finger].name + " cannot reach its target (search stopped there)";
  return result;
}

}  // namespace graspkit::kinematics
