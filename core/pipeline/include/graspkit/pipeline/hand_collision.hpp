#pragma once
// Collision checks of a hand's links against the object it grasps, with FCL (through
// geometry::CollisionObject) on the collision shapes the hand loader read from the URDF.
//
// Which shapes may touch the object: only the fingertips, and only as far as the plan presses
// them in. A fingertip placed by Eq. 9 has its centre at r - dr from the contact face, so its
// sphere of radius r overlaps the object by dr by design; it is checked with radius
// r - dr - tip_tolerance instead, which touches nothing when the fingertip sits where the plan
// puts it, and still catches a fingertip that runs into another face (near a corner). Every
// other shape (palm, links) must keep `clearance_m` from the object. Cylinders are checked as
// cylinders (FCL GJK); a box as the capsule along its longest axis that encloses it
// (conservative; the reference hand has none).
//
// Broad phase: a shape whose axis-aligned box (capsule bounds) is more than `exact_within_m`
// from the object's box cannot touch it; its clearance is reported as that box-to-box distance,
// a lower bound, marked `exact = false`, and no FCL query is made. The nearest shapes always get
// exact distances, so collision_free and min_object_clearance_m (when below exact_within_m)
// are exact.
//
// With `support_plane`, the object stands on a table at z = 0 of the object frame (its base, as
// grasp.contact_height is measured from it) and no shape may go below it.
#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "graspkit/geometry/collision.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit {

struct HandCollisionOptions {
  double clearance_m = 0.0;       // required gap between non-fingertip shapes and the object
  double tip_tolerance_m = 2e-4;  // fingertip spheres shrunk by this beyond dr
  bool support_plane = true;      // a table at z = 0 in the object frame
  double exact_within_m = 0.01;   // broad phase: exact distances only for shapes this near
};

struct ShapeClearance {
  std::string link;
  int finger = -1;  // -1: the palm
  bool fingertip = false;
  double object_m = 0.0;  // signed distance to the object (negative: penetration)
  bool exact = true;      // false: object_m is the broad phase's lower bound
  double table_m =
      std::numeric_limits<double>::infinity();  // height of the lowest point above z = 0
};

struct HandCollisionReport {
  bool collision_free = true;
  std::string reason;  // which shape hits what, when not collision-free
  double min_object_clearance_m = std::numeric_limits<double>::infinity();  // non-fingertip shapes
  std::string closest_link;
  double min_table_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<ShapeClearance> shapes;
};

// What first_hit found: nothing, a shape in (or too near) the object, or one below the support.
enum class HandHit { kNone, kObject, kSupport };

class HandCollisionChecker {
 public:
  // `object_O` is the object's surface in its frame O (for a prism: geometry::prism_mesh).
  HandCollisionChecker(const kinematics::HandLoadResult& hand,
                       const geometry::TriangleMesh& object_O, HandCollisionOptions options = {});

  // q: all joints in order (IkResult::q_rad); tip_deformation_m: dr per finger (empty: 0).
  // Checks every shape (no early exit) so the report says how close each one is.
  [[nodiscard]] HandCollisionReport check(const Eigen::Isometry3d& X_OH, std::span<const double> q,
                                          std::span<const double> tip_deformation_m) const;

  // The search's test (docs/spatial.md, "Reaching"): is the pose collision-free, with the same
  // answer as check(...).collision_free, stopping at the first hit. Cheapest first: every
  // shape's lowest point against the support plane (no FCL), then the shapes most often hit
  // first (distal links, fingertips, proximal links, knuckles, palm), each by the broad phase,
  // then its enclosing capsule (one FCL segment query, exact: an axis that crosses the surface
  // is a hit, a capsule clear by the clearance proves the shape clear), and the exact cylinder
  // query only when the capsule cannot decide. A support hit is reported before an object hit.
  // `reason`, when given, gets check()'s sentence for the shape that fails.
  [[nodiscard]] HandHit first_hit(const Eigen::Isometry3d& X_OH, std::span<const double> q,
                                  std::span<const double> tip_deformation_m,
                                  std::string* reason = nullptr) const;

  // The lowest point of the palm's own shapes (those fixed in H, known before any IK) above the
  // support plane z = 0 at palm pose X_OH: below 0, every joint value collides with the support.
  [[nodiscard]] double palm_table_m(const Eigen::Isometry3d& X_OH) const;

  [[nodiscard]] const HandCollisionOptions& options() const noexcept { return options_; }
  [[nodiscard]] std::size_t shape_count() const noexcept { return shapes_.size(); }

 private:
  struct Shape {
    std::string link;
    int finger = -1;
    int joint = -1;
    bool fingertip = false;
    bool cylinder = false;
    Eigen::Vector3d a_J, b_J;  // capsule (or sphere when equal) in the moving frame
    double radius_m = 0.0;
  };
  // A shape placed at a pose: its end points in O, radius (a fingertip's shrunk by dr) and the
  // height of its lowest point.
  struct Placed {
    Eigen::Vector3d a, b;
    double radius_m = 0.0;
    double table_m = 0.0;
    bool point = false;
  };
  [[nodiscard]] std::vector<Eigen::Isometry3d> joint_frames(const Eigen::Isometry3d& X_OH,
                                                            std::span<const double> q) const;
  [[nodiscard]] Placed place(const Shape& s, const std::vector<Eigen::Isometry3d>& X_OJ,
                             std::span<const double> tip_deformation_m) const;
  HandModel hand_;
  std::vector<Shape> shapes_;
  std::vector<std::size_t> hit_order_;     // shapes_ indices, most often hit first
  std::vector<std::size_t> frame_offset_;  // per finger: its first joint frame in joint_frames
  geometry::CollisionObject object_;
  Eigen::AlignedBox3d object_box_;
  HandCollisionOptions options_;
};

}  // namespace graspkit
