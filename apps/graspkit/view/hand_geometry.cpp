#include "hand_geometry.hpp"

#include <stdexcept>
#include <string>

#include "graspkit/kinematics/forward.hpp"
#include "rounding.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

json point_json(const Eigen::Vector3d& p) {
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

// Index of the frame that moves a shape fixed to joint `joint` of finger `finger` (-1: H).
int frame_index(const HandModel& hand, int finger, int joint) {
  if (finger < 0 || joint < 0) return 0;
  return 1 + static_cast<int>(kinematics::joint_offset(hand, static_cast<std::size_t>(finger))) +
         joint;
}

// The URDF sphere at a finger's fingertip centre is the fingertip itself.
bool is_fingertip_sphere(const kinematics::CollisionShape& s, const HandModel& hand) {
  if (s.kind != kinematics::CollisionShape::Kind::kSphere || s.finger < 0) return false;
  const FingerModel& finger = hand.fingers[static_cast<std::size_t>(s.finger)];
  return s.joint == static_cast<int>(finger.joints.size()) - 1 &&
         (s.a_J - finger.p_LF).norm() < 1e-9;
}

}  // namespace

std::vector<Eigen::Isometry3d> hand_frames_O(const kinematics::HandLoadResult& hand,
                                             const Eigen::Isometry3d& X_OH,
                                             std::span<const double> q_rad) {
  if (q_rad.size() != kinematics::joint_count(hand.hand)) {
    throw std::invalid_argument("hand " + hand.hand.name + " has " +
                                std::to_string(kinematics::joint_count(hand.hand)) +
                                " joints, got " + std::to_string(q_rad.size()) + " joint values");
  }
  std::vector<Eigen::Isometry3d> frames{X_OH};
  for (std::size_t f = 0; f < hand.hand.fingers.size(); ++f) {
    const FingerModel& finger = hand.hand.fingers[f];
    const auto q = q_rad.subspan(kinematics::joint_offset(hand.hand, f), finger.joints.size());
    for (const Eigen::Isometry3d& X_HJ : kinematics::forward_kinematics(finger, q).X_HJ) {
      frames.push_back(X_OH * X_HJ);
    }
  }
  return frames;
}

json frame_json(const Eigen::Isometry3d& X) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(rounded(X.linear()(r, c)));
    out.push_back(rounded(X.translation()(r)));
  }
  return out;
}

json hand_shapes_json(const kinematics::HandLoadResult& hand) {
  json shapes = json::array();
  for (const kinematics::CollisionShape& s : hand.collision) {
    if (is_fingertip_sphere(s, hand.hand)) continue;
    json shape = {{"frame", frame_index(hand.hand, s.finger, s.joint)}, {"link", s.link}};
    switch (s.kind) {
      case kinematics::CollisionShape::Kind::kSphere:
        shape["kind"] = "sphere";
        shape["c"] = point_json(s.a_J);
        shape["radius"] = rounded(s.radius_m);
        break;
      case kinematics::CollisionShape::Kind::kCylinder:
        shape["kind"] = "cylinder";
        shape["a"] = point_json(s.a_J);
        shape["b"] = point_json(s.b_J);
        shape["radius"] = rounded(s.radius_m);
        break;
      case kinematics::CollisionShape::Kind::kBox:
        shape["kind"] = "box";
        shape["pose"] = frame_json(s.X_JG);
        shape["half"] = point_json(s.box_half_extents_m);
        break;
    }
    shapes.push_back(shape);
  }
  json tips = json::array();
  for (std::size_t f = 0; f < hand.hand.fingers.size(); ++f) {
    const FingerModel& finger = hand.hand.fingers[f];
    if (finger.joints.empty()) continue;
    tips.push_back({{"frame", frame_index(hand.hand, static_cast<int>(f),
                                          static_cast<int>(finger.joints.size()) - 1)},
                    {"finger", f + 1},
                    {"c", point_json(finger.p_LF)},
                    {"radius", rounded(finger.tip_radius_m)}});
  }
  return {{"shapes", shapes}, {"tips", tips}};
}

}  // namespace graspkit::view
