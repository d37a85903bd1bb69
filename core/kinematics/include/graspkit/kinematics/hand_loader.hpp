#pragma once
// Loading a hand: a hand YAML (docs/hand.md) naming a URDF and, per finger, the chain from a
// base link to a tip link. The URDF is parsed with urdfdom; each chain is walked into a
// graspkit::FingerModel (fixed joints composed into the next revolute joint's X_PJ, or into
// p_LF after the last one).
//
// Errors: every problem throws HandLoadError whose message begins with the file (and
// `line:column` for YAML problems) and names the key, link or joint:
//   - the YAML: missing file, syntax, missing/unknown/duplicate keys (with a suggestion), wrong
//     types, servo data that does not match the chain;
//   - the URDF: missing file, bad XML or bad URDF (urdfdom's own reason, captured from
//     console_bridge), a chain naming a missing link, a base that is not an ancestor of the tip,
//     a prismatic/continuous/floating/planar joint in a chain (or between palm and base), a
//     revolute axis of zero length, lower > upper.
// Not thread-safe with other users of console_bridge's global output handler during the parse
// (it is swapped for the duration of one parseURDF call, under a process-wide mutex).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "graspkit/hand.hpp"

namespace graspkit::kinematics {

class HandLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Data for the servo driver, one per joint, in chain order. The command sent to the servo is
// count = center_count + direction * (q - offset_rad) * counts_per_rad (see docs/hand.md).
struct ServoConfig {
  std::string joint;       // the URDF joint it drives
  int id = 0;              // HerkuleX id, 0..253
  double offset_rad = 0.0;
  int direction = 1;       // +1 or -1
  double lower_rad = 0.0;  // servo-side limits, within the URDF joint limits
  double upper_rad = 0.0;
};

struct ServoModelInfo {
  std::string model;            // e.g. "DRS-0201"
  double counts_per_rad = 0.0;  // 180 / (pi * 0.325) for the DRS-0101/0201
  int center_count = 512;
  int min_count = 0;
  int max_count = 1023;
};

// Collision geometry for the planner's collision checks. Each shape is expressed twice: in its
// URDF link frame (a_L, b_L, X_LG) and in the frame that moves it, i.e. the frame of joint
// `joint` of finger `finger` (FingerPose::X_HJ[joint]) or H when joint == -1 (a_J, b_J, X_JG).
struct CollisionShape {
  enum class Kind { kSphere, kCylinder, kBox };
  std::string link;
  int finger = -1;  // -1: fixed to the palm
  int joint = -1;   // -1: fixed to H
  Kind kind = Kind::kSphere;
  // Sphere: a == b, the centre. Cylinder: the two end-cap centres (read it as a capsule of the
  // same radius for a conservative, cheaper check). Box: a == b, the centre.
  Eigen::Vector3d a_L = Eigen::Vector3d::Zero(), b_L = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_J = Eigen::Vector3d::Zero(), b_J = Eigen::Vector3d::Zero();
  double radius_m = 0.0;                                          // sphere, cylinder
  Eigen::Vector3d box_half_extents_m = Eigen::Vector3d::Zero();  // box
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();         // box pose in the link
  Eigen::Isometry3d X_JG = Eigen::Isometry3d::Identity();         // box pose in the joint frame
};

struct HandLoadResult {
  HandModel hand;                              // fingers in YAML order
  std::vector<std::vector<ServoConfig>> servos;  // [finger][joint], empty if the YAML has none
  ServoModelInfo servo_model;                  // defaults when the YAML has no servo_model
  std::vector<CollisionShape> collision;
  // Per finger, the URDF link that each joint moves ([finger][joint]).
  std::vector<std::vector<std::string>> joint_child_links;
  std::filesystem::path urdf_path;  // absolute
  std::string palm_link;            // the link whose frame is H
  std::vector<std::string> warnings;  // e.g. mesh collision geometry skipped
};

[[nodiscard]] HandLoadResult load_hand(const std::filesystem::path& hand_yaml);

}  // namespace graspkit::kinematics
