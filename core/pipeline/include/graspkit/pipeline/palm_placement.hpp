#pragma once
// Where to put the palm: a grid search over palm yaw and height above the object, for
// `hand.palm_pose: auto`. The palm faces down (H's z axis along -z of O, roll = pi) above the
// centroid of the fingertip targets, the usual top grasp of the paper's hand. For each
// (yaw, height) the IK stage solves all fingers; among the poses where every target is
// reachable, the one with the largest margin to the joint limits that is collision-free
// (HandCollisionChecker) wins. Candidates are checked for collision in order of decreasing
// margin and the search stops at the first collision-free one, so the expensive FCL queries
// run on few poses. Before IK, a reach prefilter skips the poses where some target is farther from
// its finger's base than the finger can reach (see PalmSearchOptions::reach_slack_m).
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/hand_collision.hpp"

namespace graspkit {

struct PalmSearchOptions {
  double yaw_step_rad = 0.0872664626;  // 5 degrees; yaw covers [-pi, pi)
  double height_min_m = 0.05;          // palm origin above z = 0 of O
  double height_max_m = 0.25;
  double height_step_m = 0.0025;
  // Reach prefilter: whatever the joint values, a fingertip centre lies within
  // sum_k>=1 |X_PJ(k).translation()| + |p_LF| of the finger's base (its first joint's origin, fixed
  // in H), since the joint rotations keep every link's length. A pose where some target lies
  // farther than that plus this slack from its base is skipped without IK: the IK stage could
  // only accept it with a reach tolerance above the slack. The pipeline raises the slack to the
  // IK stage's `reach_tolerance` when that is larger. +infinity: no prefilter.
  double reach_slack_m = 1e-3;
};

struct PalmSearchResult {
  bool found = false;
  std::string reason;  // why nothing was found
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  IkResult ik;                         // at the chosen pose
  HandCollisionReport collision;       // at the chosen pose
  double joint_margin_rad = 0.0;       // smallest distance of a joint to its limit
  std::size_t poses = 0;               // grid size
  std::size_t reachable_poses = 0;     // every target reachable
  std::size_t out_of_reach_poses = 0;  // skipped by the reach prefilter (not in reports)
  std::size_t collision_checked = 0;

  // The spatial search (palm_spatial.hpp) only; the planar grid leaves these as they are.
  bool spatial = false;
  std::vector<int> finger_contact;  // per finger, the index of the contact it reaches
  std::size_t directions = 0, rolls = 0, standoffs = 0, permutations = 0;  // coarse grid
  std::size_t refined_poses = 0;                                           // fine passes
  // Per pose, the first test it failed; with not_chosen and the chosen one they add up to
  // poses + refined_poses.
  std::size_t out_of_reach = 0, ik_failed = 0, joint_margin = 0, collision_object = 0,
              collision_support = 0;
  std::size_t not_chosen = 0;  // passed what was checked, but a pose with more margin won
  // With SpatialPalmOptions::outward_min_cos (the selector's checks; 0 in the final search): a
  // distal link leaving its fingertip into its contact's surface, counted before FCL.
  std::size_t distal_inward = 0;
  Eigen::Vector3d approach_O = Eigen::Vector3d::Zero();  // H's z axis in O
  double roll_rad = 0.0;
  double standoff_m = 0.0;
  bool time_limited = false;  // the budget ended the search: the result is the best so far
};

// The smallest distance of any joint to its limits (negative when outside).
[[nodiscard]] double joint_limit_margin(const HandModel& hand, const std::vector<double>& q_rad);

// X_OH for a palm facing down at (x, y, height) with the given yaw: R = Rz(yaw) Rx(pi).
// The reach prefilter of both palm searches: per finger, its base in the palm frame H and the
// farthest its fingertip centre gets from there (the links' lengths plus the fingertip offset),
// plus `slack_m`. A target outside that sphere needs no IK to be refused.
struct FingerReach {
  Eigen::Vector3d base_H = Eigen::Vector3d::Zero();
  double max_m = 0.0;
};
[[nodiscard]] std::vector<FingerReach> finger_reach_spheres(const HandModel& hand, double slack_m);

// What the hand can span, from the reach spheres (for the surface selector's span test): every
// fingertip centre lies in its finger's sphere, so two of them are at most
// span_m = max over finger pairs of |b_i - b_j| + R_i + R_j apart, and all of them lie in the
// ball of radius reach_m = max_i |b_i - c| + R_i about the bases' centroid c. Loose (the spheres
// ignore joint limits and the palm) and never below the truth: no reachable tuple fails them.
struct HandSpan {
  double span_m = 0.0;
  double reach_m = 0.0;
};
[[nodiscard]] HandSpan hand_span_bounds(const HandModel& hand, double slack_m);

[[nodiscard]] Eigen::Isometry3d palm_down_pose(const Eigen::Vector3d& xyz, double yaw_rad);

[[nodiscard]] PalmSearchResult search_palm_pose(const std::shared_ptr<const HandModel>& hand,
                                                IkSolver& ik, const HandCollisionChecker& collision,
                                                const std::vector<Eigen::Vector3d>& targets_O,
                                                const std::vector<double>& tip_deformation_m,
                                                const PalmSearchOptions& options = {});

}  // namespace graspkit
