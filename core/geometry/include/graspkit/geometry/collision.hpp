#pragma once
// Distances between a fingertip-like shape (sphere, capsule) or a link (cylinder) and an object
// mesh, through FCL.
//
// FCL is hidden behind a pimpl: including this header pulls in no FCL header.
//
// Frames: the mesh is given in its object frame O; the object sits at X_WO in a frame W (the
// identity by default, so that W = O). Query shapes are given in W; results are given in both
// W and O. Internally every query is mapped into O and FCL sees the mesh at the identity, so
// FCL's frame conventions for nearest points (local vs world, o1/o2 order) never reach the
// caller: FCL's BVH (fcl::BVHModel<fcl::OBBRSSd>, the only mesh BV that gives distances) picks
// the nearest triangle and the nearest points on that triangle are computed here, exactly.
//
// Semantics: the "solid" is the region enclosed by the mesh when clean_mesh(mesh) is closed,
// manifold, consistently oriented and outward (check_mesh), otherwise there is only the surface.
// (clean_mesh drops the lines and zero-volume fins that welded scans contain, so the five YCB
// meshes count as closed.)
// - apart: distance_m > 0 is the exact gap between the shape and the surface (touching: 0, not
//   penetrating);
// - penetrating: the shape crosses the surface, or (closed mesh) lies inside the solid even
//   without touching the surface. distance_m is then 0, penetrating is true and depth_m > 0.
//   Sphere: signed_distance_m = sdf(centre) - r, exact, with sdf < 0 inside (sign from
//   angle-weighted pseudo-normals, Baerentzen & Aanaes 2005), depth_m = -signed_distance_m.
//   Capsule: the same with the sdf of the axis point nearest the surface when the axis does not
//   cross the surface; when it does, depth_m = r, a lower bound (the axis must leave first).
//   This is the penetration of the shape's core against the surface, not a minimum translation
//   distance for non-convex objects.
// FCL's own signed distance is not used: in 0.7 only the shape-shape traversal honours
// DistanceRequest::enable_signed_distance; mesh-shape traversal ignores it and reports an
// implementation-defined negative number on contact.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {

struct ShapeDistance {
  bool ok = false;          // false for an empty mesh or an invalid shape (negative radius...)
  double distance_m = 0.0;  // >= 0; 0 when penetrating
  bool penetrating = false;
  double depth_m = 0.0;  // > 0 when penetrating (see above), 0 otherwise
  // distance_m when apart, -depth_m when penetrating
  double signed_distance_m = 0.0;
  // Nearest points: A on the object's surface, B on the shape's surface (when penetrating, B is
  // the point of the shape's core (centre or axis) nearest to A).
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_OA = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_OB = Eigen::Vector3d::Zero();
  // Unit outward normal of the surface at A (pseudo-normal), in W.
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
  int triangle = -1;  // index of the mesh triangle holding A
};

class CollisionObject {
 public:
  // Builds the BVH (OBBRSS) of clean_mesh(mesh_O), in O, and the pseudo-normals. About 50 ms
  // for the 16k-triangle YCB scans: build once per object. Queries are const and allocate only
  // inside FCL. A moved-from object is empty().
  explicit CollisionObject(const TriangleMesh& mesh_O);
  ~CollisionObject();
  CollisionObject(CollisionObject&&) noexcept;
  CollisionObject& operator=(CollisionObject&&) noexcept;
  CollisionObject(const CollisionObject&) = delete;
  CollisionObject& operator=(const CollisionObject&) = delete;

  void set_pose(const Eigen::Isometry3d& X_WO);
  [[nodiscard]] const Eigen::Isometry3d& pose() const noexcept;  // not on a moved-from object
  [[nodiscard]] bool empty() const noexcept;
  // True when inside/outside is defined: clean_mesh(mesh) is watertight, manifold, consistently
  // oriented and outward.
  [[nodiscard]] bool closed() const noexcept;

  // Sphere with centre p_WS and radius_m >= 0 (0: a point query).
  [[nodiscard]] ShapeDistance distance_sphere(const Eigen::Vector3d& p_WS, double radius_m) const;
  // Capsule: the segment p_WS0 -> p_WS1 (may be equal: then a sphere) swept by radius_m >= 0.
  [[nodiscard]] ShapeDistance distance_capsule(const Eigen::Vector3d& p_WS0,
                                               const Eigen::Vector3d& p_WS1, double radius_m) const;
  // Cylinder between the cap centres p_WS0 and p_WS1 (distinct), radius_m >= 0, through FCL's
  // GJK: distance_m when apart (to GJK's tolerance, better than 1e-6 m in the tests, not exact
  // like the two above);
  // when it intersects the surface (FCL's collision test), or its centre is inside a closed solid,
  // penetrating is true
  // and depth_m is only a lower bound (that of the inscribed capsule, at least 1e-9 m). For
  // flat cylinders (a palm disk) where the enclosing capsule would be far too conservative.
  [[nodiscard]] ShapeDistance distance_cylinder(const Eigen::Vector3d& p_WS0,
                                                const Eigen::Vector3d& p_WS1,
                                                double radius_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspkit::geometry
