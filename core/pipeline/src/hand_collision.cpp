#include "graspkit/pipeline/hand_collision.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "graspkit/kinematics/forward.hpp"

namespace graspkit {
namespace {

// A box as the capsule along its longest axis that encloses it: conservative, and one distance
// query instead of a box-mesh test.
void box_as_capsule(const kinematics::CollisionShape& s, Eigen::Vector3d& a, Eigen::Vector3d& b,
                    double& radius) {
  const Eigen::Vector3d h = s.box_half_extents_m;
  int longest = 0;
  h.maxCoeff(&longest);
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[longest] = h[longest];
  a = s.X_JG * (-axis);
  b = s.X_JG * axis;
  radius = std::sqrt(h.squaredNorm() - h[longest] * h[longest]);
}

}  // namespace

HandCollisionChecker::HandCollisionChecker(const kinematics::HandLoadResult& hand,
                                           const geometry::TriangleMesh& object_O,
                                           HandCollisionOptions options)
    : hand_(hand.hand), object_(object_O), options_(options) {
  for (const Eigen::Vector3d& v : object_O.vertices_m) object_box_.extend(v);
  for (const kinematics::CollisionShape& s : hand.collision) {
    Shape shape;
    shape.link = s.link;
    shape.finger = s.finger;
    shape.joint = s.joint;
    if (s.kind == kinematics::CollisionShape::Kind::kBox) {
      box_as_capsule(s, shape.a_J, shape.b_J, shape.radius_m);
    } else {
      shape.a_J = s.a_J;
      shape.b_J = s.b_J;
      shape.radius_m = s.radius_m;
      shape.cylinder = s.kind == kinematics::CollisionShape::Kind::kCylinder;
    }
    if (s.kind == kinematics::CollisionShape::Kind::kSphere && s.finger >= 0 &&
        static_cast<std::size_t>(s.finger) < hand_.fingers.size()) {
      const FingerModel& f = hand_.fingers[static_cast<std::size_t>(s.finger)];
      shape.fingertip =
          s.joint == static_cast<int>(f.joints.size()) - 1 && (s.a_J - f.p_LF).norm() < 1e-6;
    }
    shapes_.push_back(std::move(shape));
  }
}

HandCollisionReport HandCollisionChecker::check(const Eigen::Isometry3d& X_OH,
                                                std::span<const double> q,
                                                std::span<const double> tip_deformation_m) const {
  if (q.size() != kinematics::joint_count(hand_)) {
    throw std::invalid_argument(
        fmt::format("HandCollisionChecker::check: {} joint values for a "
                    "hand with {}",
                    q.size(), kinematics::joint_count(hand_)));
  }
  std::vector<kinematics::FingerPose> poses;
  for (std::size_t f = 0; f < hand_.fingers.size(); ++f) {
    const std::size_t offset = kinematics::joint_offset(hand_, f);
    poses.push_back(kinematics::forward_kinematics(
        hand_.fingers[f], q.subspan(offset, hand_.fingers[f].joints.size())));
  }
  HandCollisionReport report;
  for (const Shape& s : shapes_) {
    Eigen::Isometry3d X_OJ = X_OH;
    if (s.finger >= 0 && s.joint >= 0) {
      X_OJ =
          X_OH * poses[static_cast<std::size_t>(s.finger)].X_HJ[static_cast<std::size_t>(s.joint)];
    }
    const Eigen::Vector3d a = X_OJ * s.a_J;
    const Eigen::Vector3d b = X_OJ * s.b_J;
    double radius = s.radius_m;
    if (s.fingertip) {
      const auto f = static_cast<std::size_t>(s.finger);
      const double dr = f < tip_deformation_m.size() ? tip_deformation_m[f] : 0.0;
      radius = std::max(0.0, radius - dr - options_.tip_tolerance_m);
    }
    const bool point = (a - b).norm() < 1e-12;
    // The shape's bounding box: a cylinder's rim reaches r sqrt(1 - u_i^2) past its cap centres
    // along axis i (u its unit axis), a capsule's or sphere's r.
    Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius);
    if (s.cylinder && !point) {
      const Eigen::Vector3d u = (b - a).normalized();
      for (int i = 0; i < 3; ++i) reach[i] = radius * std::sqrt(std::max(0.0, 1 - u[i] * u[i]));
    }
    Eigen::AlignedBox3d box(a.cwiseMin(b) - reach, a.cwiseMax(b) + reach);
    const double bound = std::sqrt(object_box_.squaredExteriorDistance(box));
    ShapeClearance c;
    if (bound > options_.exact_within_m) {
      c.object_m = bound;
      c.exact = false;
    } else {
      const geometry::ShapeDistance d = point        ? object_.distance_sphere(a, radius)
                                        : s.cylinder ? object_.distance_cylinder(a, b, radius)
                                                     : object_.distance_capsule(a, b, radius);
      c.object_m = d.signed_distance_m;
    }
    c.link = s.link;
    c.finger = s.finger;
    c.fingertip = s.fingertip;
    // Lowest point: a capsule's is a cap centre minus r; a cylinder's is a rim point, r |sin|
    // below its cap centre, where sin is that of the axis' angle to the vertical.
    const Eigen::Vector3d u =
        point ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d((b - a).normalized());
    const double drop =
        s.cylinder && !point ? radius * std::sqrt(std::max(0.0, 1 - u.z() * u.z())) : radius;
    c.table_m = std::min(a.z(), b.z()) - drop;
    const double required = s.fingertip ? 0.0 : options_.clearance_m;
    if (report.collision_free && c.object_m < required) {
      report.collision_free = false;
      report.reason =
          fmt::format("link '{}' {} the object ({:.2f} mm{})", s.link,
                      c.object_m < 0 ? "penetrates" : "is too close to", c.object_m * 1e3,
                      s.fingertip ? ", beyond the planned deformation" : "");
    }
    if (options_.support_plane && report.collision_free && c.table_m < 0) {
      report.collision_free = false;
      report.reason = fmt::format("link '{}' goes {:.2f} mm below the support plane z = 0", s.link,
                                  -c.table_m * 1e3);
    }
    if (!s.fingertip && c.object_m < report.min_object_clearance_m) {
      report.min_object_clearance_m = c.object_m;
      report.closest_link = s.link;
    }
    report.min_table_clearance_m = std::min(report.min_table_clearance_m, c.table_m);
    report.shapes.push_back(std::move(c));
  }
  return report;
}

}  // namespace graspkit
