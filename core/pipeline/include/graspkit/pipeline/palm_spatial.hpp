#pragma once
// Where to put the palm for a spatial grasp (`grasp.model: spatial`, `hand.palm_pose: auto`):
// a coarse-to-fine search over the approach direction (the palm normal, H's z axis, on the whole
// sphere, not only palm-down), the palm's roll about it, the stand-off (palm origin to the
// targets' centroid along the approach), and the assignment of contacts to fingers (every
// permutation: the hand file declares no restriction, and the reference hand's three fingers
// are identical, so all 3! = 6 are tried).
//
// Per pose, cheapest test first, each pose counted under the first test it fails:
//   support       the palm's own shapes (the disc) below the support plane (no IK, no FCL);
//   out of reach  a target farther from its finger's base than the finger reaches (no IK);
//   IK failed     the IK stage finds no joint values for some finger;
//   joint margin  some joint closer than `joint_margin_min_rad` to a limit;
//   collision     (HandCollisionChecker::first_hit, stopping at the first hit) a link below the
//                 support plane, or in the object; the full report only for the chosen pose.
// Poses passing IK and the margin are checked for collision in order of decreasing margin; the
// first collision-free one is the coarse answer, the rest are counted as not chosen. The fine
// passes search around it (half the angular and stand-off steps, twice) and keep a pose only
// when its margin is larger and it is collision-free.
#include <Eigen/Geometry>
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/hand_collision.hpp"
#include "graspkit/pipeline/palm_placement.hpp"

namespace graspkit {

struct SpatialPalmOptions {
  int directions = 48;          // Fibonacci points on the sphere (coarse pass)
  int rolls = 12;               // roll steps over [0, 2 pi) (coarse pass)
  double standoff_min_m = 0.0;  // palm origin to the targets' centroid, along the approach
  double standoff_max_m = 0.15;
  double standoff_step_m = 0.01;       // coarse pass
  int refinements = 2;                 // fine passes, each halving the steps
  double joint_margin_min_rad = 0.02;  // poses with a joint closer to a limit are dropped
  double reach_slack_m = 1e-3;         // as PalmSearchOptions::reach_slack_m
  // Reachability only (the selector's check of a candidate): stop after the first approach
  // direction with a collision-free pose, no fine passes. The final search leaves it false.
  bool stop_at_first = false;
  // false: contact i goes to finger i only (the selector's order), the search without the
  // assignment, as a baseline.
  bool all_assignments = true;
  // FCL checks per batch (the coarse pass, or one direction with stop_at_first; each fine pass):
  // the poses with the most joint margin are checked, the rest count as not chosen. A test
  // costs ~50 us a pose on a 16k-triangle scan (first_hit), and a tuple whose best-margin poses
  // all collide is rarely saved by its worst ones.
  std::size_t max_collision_checks = 64;
  // With the contacts' normals given (search_spatial_palm_pose's contact_normals_O): a pose is
  // collision-checked only when every finger's distal link leaves its fingertip on the outer
  // side of its contact's tangent plane, u . m >= outward_min_cos (u from the fingertip centre
  // to the distal joint, m the outward normal, -n_hat); the others count as `distal_inward`
  // without FCL. The axis of a link with u . m < -0.5 crosses the tangent plane within ~15 mm of
  // the contact, inside the solid wherever the surface is flat that far: on the scans nearly
  // every such pose collides (the mustard bottle's checked poses, docs/spatial.md). Not exact
  // (a surface curving away can leave such a link free), so the selector's reachability checks
  // use it and the final search does not (-2: off).
  double outward_min_cos = -2.0;
  // A (finger, target) pair outside the finger's workspace shell (kinematics::FingerReachShell,
  // within reach_slack_m, which like the reach spheres' must be at least the IK's tolerance: the
  // pipeline sees to it) is counted as IK failed without asking the IK stage. Conservative (it
  // drops only what no joint values within the limits reach), so the search's answer and counts
  // are the same either way; false for the tests that show it.
  bool reach_shell = true;
};

// The palm-search budget shared by every search of one plan (the candidates the selector checks
// and the final search): a deadline, and a progress line on stderr at most once a second, the
// first after one second (short searches print nothing).
class PalmSearchBudget {
 public:
  explicit PalmSearchBudget(double time_limit_s, bool progress = true);
  [[nodiscard]] bool expired() const;
  [[nodiscard]] double time_limit_s() const noexcept { return time_limit_s_; }
  // Counts one searched candidate tuple and `poses` poses, and prints the line when due.
  void note(std::size_t poses);
  [[nodiscard]] std::size_t candidates() const noexcept { return candidates_; }

 private:
  using Clock = std::chrono::steady_clock;
  double time_limit_s_;
  bool progress_;
  Clock::time_point start_;
  Clock::time_point deadline_;
  Clock::time_point last_print_;
  std::size_t candidates_ = 0;
  std::size_t poses_ = 0;
};

// The palm pose for approach direction `approach_O` (unit, from the palm towards the object:
// H's z axis), roll about it, and the palm origin `origin_O`. The roll is measured from a
// reference x axis that depends only on the approach (continuous away from approach = +-x).
[[nodiscard]] Eigen::Isometry3d approach_pose(const Eigen::Vector3d& approach_O, double roll_rad,
                                              const Eigen::Vector3d& origin_O);

// Fibonacci points on the unit sphere; n = 1 is palm-down (-z).
[[nodiscard]] std::vector<Eigen::Vector3d> fibonacci_directions(int n);

// All permutations of 0..k-1 in lexicographic order (the identity first).
[[nodiscard]] std::vector<std::vector<int>> finger_permutations(std::size_t k);

// targets_O, tip_deformation_m, contact_normals_O (into the object; optional, for
// outward_min_cos): per contact. PalmSearchResult gains the spatial fields
// (finger_contact, dropped counts, approach, roll, stand-off). The budget may be null.
[[nodiscard]] PalmSearchResult search_spatial_palm_pose(
    const std::shared_ptr<const HandModel>& hand, IkSolver& ik,
    const HandCollisionChecker& collision, const std::vector<Eigen::Vector3d>& targets_O,
    const std::vector<double>& tip_deformation_m, const SpatialPalmOptions& options = {},
    PalmSearchBudget* budget = nullptr, const std::vector<Eigen::Vector3d>& contact_normals_O = {});

}  // namespace graspkit
