#include "graspkit/pipeline/hand_collision.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  std::size_t frames = 0;
  for (const FingerModel& f : hand_.fingers) {
    frame_offset_.push_back(frames);
    frames += f.joints.size();
  }
  // Most often hit first: on the YCB scans nearly every colliding pose has a distal link in the
  // object (a fingertip reaching its contact from inside), then the fingertips, and the links
  // nearer the palm. Ties keep the hand file's order (deterministic).
  auto rank = [&](const Shape& s) {
    if (s.fingertip) return 1;
    if (s.finger < 0 || s.joint < 0) return 4;
    const auto& f = hand_.fingers[static_cast<std::size_t>(s.finger)];
    const int from_tip = static_cast<int>(f.joints.size()) - 1 - s.joint;
    return from_tip == 0 ? 0 : from_tip == 1 ? 2 : 3;
  };
  for (std::size_t i = 0; i < shapes_.size(); ++i) hit_order_.push_back(i);
  std::stable_sort(hit_order_.begin(), hit_order_.end(), [&](std::size_t x, std::size_t y) {
    return rank(shapes_[x]) < rank(shapes_[y]);
  });
}

std::vector<Eigen::Isometry3d> HandCollisionChecker::joint_frames(const Eigen::Isometry3d& X_OH,
                                                                  std::span<const double> q) const {
  if (q.size() != kinematics::joint_count(hand_)) {
    throw std::invalid_argument(
        fmt::format("HandCollisionChecker::check: {} joint values for a "
                    "hand with {}",
                    q.size(), kinematics::joint_count(hand_)));
  }
  std::vector<Eigen::Isometry3d> X_OJ;
  X_OJ.reserve(q.size());
  for (std::size_t f = 0; f < hand_.fingers.size(); ++f) {
    const std::size_t offset = kinematics::joint_offset(hand_, f);
    const kinematics::FingerPose pose = kinematics::forward_kinematics(
        hand_.fingers[f], q.subspan(offset, hand_.fingers[f].joints.size()));
    for (const Eigen::Isometry3d& X_HJ : pose.X_HJ) X_OJ.push_back(X_OH * X_HJ);
  }
  return X_OJ;
}

HandCollisionChecker::Placed HandCollisionChecker::place(
    const Shape& s, const std::vector<Eigen::Isometry3d>& X_OJ,
    std::span<const double> tip_deformation_m) const {
  // X_OJ: every finger's joint frames in O (joint_frames), then X_OH, the palm's.
  Placed p;
  const Eigen::Isometry3d& X = s.finger >= 0 && s.joint >= 0
                                   ? X_OJ[frame_offset_[static_cast<std::size_t>(s.finger)] +
                                          static_cast<std::size_t>(s.joint)]
                                   : X_OJ.back();
  p.a = X * s.a_J;
  p.b = X * s.b_J;
  p.radius_m = s.radius_m;
  if (s.fingertip) {
    const auto f = static_cast<std::size_t>(s.finger);
    const double dr = f < tip_deformation_m.size() ? tip_deformation_m[f] : 0.0;
    p.radius_m = std::max(0.0, p.radius_m - dr - options_.tip_tolerance_m);
  }
  p.point = (p.a - p.b).norm() < 1e-12;
  // Lowest point: a capsule's is a cap centre minus r; a cylinder's is a rim point, r |sin|
  // below its cap centre, where sin is that of the axis' angle to the vertical.
  const Eigen::Vector3d u =
      p.point ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d((p.b - p.a).normalized());
  const double drop = s.cylinder && !p.point
                          ? p.radius_m * std::sqrt(std::max(0.0, 1 - u.z() * u.z()))
                          : p.radius_m;
  p.table_m = std::min(p.a.z(), p.b.z()) - drop;
  return p;
}

double HandCollisionChecker::palm_table_m(const Eigen::Isometry3d& X_OH) const {
  const std::vector<Eigen::Isometry3d> X_OJ = {X_OH};  // place() takes the palm's frame last
  double lowest = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes_) {
    if (s.finger >= 0 && s.joint >= 0) continue;
    lowest = std::min(lowest, place(s, X_OJ, {}).table_m);
  }
  return lowest;
}

HandHit HandCollisionChecker::first_hit(const Eigen::Isometry3d& X_OH, std::span<const double> q,
                                        std::span<const double> tip_deformation_m,
                                        std::string* reason) const {
  std::vector<Eigen::Isometry3d> X_OJ = joint_frames(X_OH, q);
  X_OJ.push_back(X_OH);  // the palm's frame, last (place)
  std::vector<Placed> placed;
  placed.reserve(shapes_.size());
  for (const Shape& s : shapes_) placed.push_back(place(s, X_OJ, tip_deformation_m));
  if (options_.support_plane) {
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      if (placed[i].table_m >= 0) continue;
      if (reason) {
        *reason = fmt::format("link '{}' goes {:.2f} mm below the support plane z = 0",
                              shapes_[i].link, -placed[i].table_m * 1e3);
      }
      return HandHit::kSupport;
    }
  }
  for (const std::size_t i : hit_order_) {
    const Shape& s = shapes_[i];
    const Placed& p = placed[i];
    const double required = s.fingertip ? 0.0 : options_.clearance_m;
    Eigen::Vector3d reach = Eigen::Vector3d::Constant(p.radius_m);
    if (s.cylinder && !p.point) {
      const Eigen::Vector3d u = (p.b - p.a).normalized();
      for (int k = 0; k < 3; ++k) reach[k] = p.radius_m * std::sqrt(std::max(0.0, 1 - u[k] * u[k]));
    }
    const Eigen::AlignedBox3d box(p.a.cwiseMin(p.b) - reach, p.a.cwiseMax(p.b) + reach);
    if (std::sqrt(object_box_.squaredExteriorDistance(box)) > options_.exact_within_m) continue;
    double clearance = 0.0;
    if (p.point) {
      clearance = object_.distance_sphere(p.a, p.radius_m).signed_distance_m;
    } else {
      // The capsule of the same axis and radius encloses the cylinder: clear by `required`
      // proves the cylinder clear; an axis crossing the surface (or inside the solid) is inside
      // the cylinder too. Only a capsule overlap with the axis outside needs the cylinder query.
      const geometry::ShapeDistance capsule = object_.distance_capsule(p.a, p.b, p.radius_m);
      clearance = capsule.signed_distance_m;
      const bool axis_in = capsule.penetrating && capsule.depth_m >= p.radius_m;
      if (s.cylinder && clearance < required && !axis_in)
        clearance = object_.distance_cylinder(p.a, p.b, p.radius_m).signed_distance_m;
    }
    if (clearance >= required) continue;
    if (reason) {
      *reason = fmt::format("link '{}' {} the object ({:.2f} mm{})", s.link,
                            clearance < 0 ? "penetrates" : "is too close to", clearance * 1e3,
                            s.fingertip ? ", beyond the planned deformation" : "");
    }
    return HandHit::kObject;
  }
  return HandHit::kNone;
}

HandCollisionReport HandCollisionChecker::check(const Eigen::Isometry3d& X_OH,
                                                std::span<const double> q,
                                                std::span<const double> tip_deformation_m) const {
  std::vector<Eigen::Isometry3d> X_OJ = joint_frames(X_OH, q);
  X_OJ.push_back(X_OH);  // the palm's frame, last (place)
  HandCollisionReport report;
  for (const Shape& s : shapes_) {
    const Placed p = place(s, X_OJ, tip_deformation_m);
    const Eigen::Vector3d& a = p.a;
    const Eigen::Vector3d& b = p.b;
    const double radius = p.radius_m;
    const bool point = p.point;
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
    c.table_m = p.table_m;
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
