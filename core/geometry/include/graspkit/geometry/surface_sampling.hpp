#pragma once
// Points on a closed triangle mesh for contact selection (docs/spatial.md, "Contact selection on
// surfaces"): area-weighted random samples with inward normals, and the patch a fingertip's
// contact disc covers around a point.
//
// Sampling: a triangle is drawn with probability area / total area (binary search in the
// cumulative areas, O(log n)), then a point uniformly inside it (the square-root
// parametrisation of barycentric coordinates). Random numbers come from std::mt19937_64 through
// an explicit 53-bit conversion, so a seed gives the same points on every platform.
//
// Patch: the triangles whose nearest point is within a radius of p, found through an
// axis-aligned bounding-box hierarchy (box_tree.hpp, shared with SphereReach), never a loop
// over all triangles. Whole triangles count (their full area), which is what the edge test
// needs: a triangle of another face within the radius is part of what the disc may touch.
//
// Orientation: the inward normal is -(b - a) x (c - a) / |...| for an outward-oriented mesh
// (positive signed volume), the opposite for an inward-oriented one, so either orientation of a
// closed mesh gives normals into the solid.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "graspkit/geometry/box_tree.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {

struct SurfacePoint {
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_in_O = Eigen::Vector3d::UnitX();  // unit, into the solid (its triangle's)
  std::int32_t triangle = -1;                         // index into the mesh's triangles
};

struct SurfacePatch {
  Eigen::Vector3d n_in_mean_O = Eigen::Vector3d::Zero();  // area-weighted mean, unit (0 if empty)
  double max_deviation_rad = 0.0;  // largest angle of a triangle normal from the mean
  double area_m2 = 0.0;            // total area of the triangles touched (whole triangles)
  // |sum of area-weighted unit normals| / total area: 1 for a flat patch, less the more its
  // normals spread about their mean.
  double mean_resultant = 0.0;
  int triangles = 0;
};

class SurfaceSampler {
 public:
  // Triangles with an index out of range or zero area are skipped (they can never be drawn).
  explicit SurfaceSampler(const TriangleMesh& mesh);

  [[nodiscard]] bool empty() const noexcept { return tris_.empty(); }
  [[nodiscard]] std::size_t triangle_count() const noexcept { return tris_.size(); }
  [[nodiscard]] double area_m2() const noexcept {
    return cumulative_.empty() ? 0.0 : cumulative_.back();
  }
  // Area of triangle t of the input mesh (0 for a skipped one).
  [[nodiscard]] double triangle_area_m2(std::size_t mesh_triangle) const noexcept;
  [[nodiscard]] bool outward_oriented() const noexcept { return outward_; }

  // One area-weighted point (the sampler must not be empty).
  [[nodiscard]] SurfacePoint sample(std::mt19937_64& rng) const noexcept;

  // The triangles within radius_m of p (nearest-point distance): their area-weighted mean
  // inward normal, its length over the area (mean_resultant), and the largest angle of a
  // triangle's normal from that mean. `scratch` holds the touched triangles between calls (no
  // allocation once it has grown).
  [[nodiscard]] SurfacePatch patch_about_mean(const Eigen::Vector3d& p, double radius_m,
                                              std::vector<std::int32_t>& scratch) const;

  // Largest distance from the origin of O to a vertex (the torque scale of the 6-D epsilon).
  [[nodiscard]] double max_vertex_distance_m() const noexcept { return max_vertex_distance_m_; }

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
    Eigen::Vector3d n_in;
    double area;
    std::int32_t mesh_index;
  };

  std::vector<Triangle> tris_;              // kept triangles, in input order
  std::vector<double> cumulative_;          // cumulative areas over tris_
  std::vector<double> area_by_mesh_index_;  // per input triangle
  std::vector<std::int32_t> leaf_order_;    // indices into tris_, grouped by leaf
  std::vector<BoxTreeNode> nodes_;
  bool outward_ = true;
  double max_vertex_distance_m_ = 0.0;
};

// Squared distance from p to the triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
[[nodiscard]] double squared_distance_point_triangle(const Eigen::Vector3d& p,
                                                     const Eigen::Vector3d& a,
                                                     const Eigen::Vector3d& b,
                                                     const Eigen::Vector3d& c) noexcept;

}  // namespace graspkit::geometry
