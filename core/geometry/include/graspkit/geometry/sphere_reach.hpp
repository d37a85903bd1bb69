#pragma once
// Does a sphere reach a closed solid? The exact test behind the spatial `monte_carlo_contact`
// (docs/indices.md): a fingertip sphere (centre c, radius r) keeps contact when it overlaps the
// solid enclosed by a closed triangle mesh, i.e. dist(c, solid) < r, where dist is 0 for c inside.
// Touching exactly (distance == r) is lost: no penetration, no force (as in the planar test).
//
// Own bounding-volume hierarchy (box_tree.hpp: axis-aligned boxes, median splits, <= 4
// triangles per leaf) rather than FCL's: the question is a yes/no one, answered by the first
// triangle found closer than r (exact point-triangle distance), and the depth-first walk stops
// there; FCL's distance query always finds the nearest triangle. When no triangle is within r the
// centre is either outside (lost) or deep inside (kept); one ray-parity count decides (the mesh
// must be closed: a ray from an inside point crosses the surface an odd number of times;
// zero-volume fins cross twice and do not change the parity). Queries are const, allocation-free
// and thread-safe.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "graspkit/geometry/box_tree.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {

class SphereReach {
 public:
  // The mesh in the object frame; triangles with an index out of range or zero area are ignored.
  explicit SphereReach(const TriangleMesh& mesh);

  [[nodiscard]] bool empty() const noexcept { return nodes_.empty(); }
  [[nodiscard]] std::size_t triangle_count() const noexcept { return tris_.size(); }

  // dist(c, solid) < r (r > 0). `hint` (optional) holds the index of a triangle that answered
  // yes before for a nearby centre: it is tried first and updated; the answer does not depend on
  // it, only the time does.
  [[nodiscard]] bool reaches(const Eigen::Vector3d& c, double radius_m,
                             std::int32_t* hint = nullptr) const noexcept;

  // Is there a triangle closer than r (the surface part of the test)? When there is and `witness`
  // is given, it receives the point of that triangle nearest c: a surface point closer than r.
  [[nodiscard]] bool surface_within(const Eigen::Vector3d& c, double radius_m,
                                    std::int32_t* hint = nullptr,
                                    Eigen::Vector3d* witness = nullptr) const noexcept;
  // Ray parity: is c inside the closed surface?
  [[nodiscard]] bool inside(const Eigen::Vector3d& c) const noexcept;

  // Exact squared distance from c to triangle t (tests compare it with brute force), and the
  // nearest point of t.
  [[nodiscard]] double squared_distance_to_triangle(const Eigen::Vector3d& c,
                                                    std::size_t t) const noexcept;
  [[nodiscard]] Eigen::Vector3d nearest_point_of_triangle(const Eigen::Vector3d& c,
                                                          std::size_t t) const noexcept;

 private:
  struct Triangle {
    Eigen::Vector3d a, ab, ac;
  };
  std::vector<Triangle> tris_;      // in leaf order: a leaf's `first` indexes this directly
  std::vector<BoxTreeNode> nodes_;  // nodes_[0] is the root
};

}  // namespace graspkit::geometry
