#pragma once
// A multi-fingered hand as the IK stage sees it: serial revolute chains from the palm frame H to
// each fingertip centre. Built by the core from a URDF and a hand YAML (docs/hand.md); plain
// value types so that IK plugins need no URDF parser.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace graspkit {

struct JointModel {
  std::string name;
  // Pose of this joint's frame in the previous joint's frame (the palm H for the first joint)
  // at q = 0: the URDF joint origin composed along the chain.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  // unit rotation axis in the joint frame
  double lower_rad = 0.0;
  double upper_rad = 0.0;
};

struct FingerModel {
  std::string name;
  std::vector<JointModel> joints;  // from the palm outwards
  // The fingertip centre (the hemisphere's centre) in the last joint's frame.
  Eigen::Vector3d p_LF = Eigen::Vector3d::Zero();
  double tip_radius_m = 0.012;
  double tip_stiffness_n_per_m2 = 4.2e5;
};

struct HandModel {
  std::string name;
  std::vector<FingerModel> fingers;
  // Preferred posture per finger (rad), used to choose among IK branches and as a cost.
  std::vector<std::vector<double>> q_preferred_rad;
};

}  // namespace graspkit
