#pragma once
// The surface point of a triangle mesh nearest a query point, through the project's
// bounding-box hierarchy (geometry/box_tree.hpp, the tree under SphereReach and SurfaceSampler),
// for the fingertip contacts of a simulated mesh object: a 16 384-triangle scan is queried three
// times per 2e-4 s step, so a loop over all triangles (16k point-triangle tests per query) would
// run the lift far slower than real time.
//
// The answer is the brute-force loop's, bit for bit: the same point-triangle routine, the minimum
// squared distance, ties to the lowest triangle index (the loop keeps the first minimum), so
// sphere_mesh gives the same contact through either (tested to 1e-12 on random points).
// Queries are const and allocation-free; the hint (the last answer's triangle for the same
// fingertip) only tightens the first bound, it never changes the answer.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "graspkit/types.hpp"

namespace graspkit::simulation {

struct MeshNearestPoint {
  std::int32_t triangle = -1;  // index into MeshShape::triangles; -1 for an empty mesh
  double squared_distance = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d face_normal = Eigen::Vector3d::UnitZ();  // (b - a) x (c - a), normalised
};

class MeshNearest {
 public:
  explicit MeshNearest(const MeshShape& mesh);

  [[nodiscard]] bool empty() const noexcept { return nodes_.empty(); }
  [[nodiscard]] MeshNearestPoint nearest(const Eigen::Vector3d& p,
                                         std::int32_t* hint = nullptr) const noexcept;

 private:
  struct Triangle {
    Eigen::Vector3d a, ab, ac, n;
    std::int32_t index;  // in the mesh
  };
  struct Node {  // BoxTreeNode's fields, kept here so this header needs no geometry header
    Eigen::Vector3d lo, hi;
    std::int32_t first, count;
  };
  std::vector<Triangle> tris_;         // in leaf order
  std::vector<std::int32_t> slot_of_;  // mesh triangle index -> position in tris_
  std::vector<Node> nodes_;
};

// The loop over every triangle with the same arithmetic: the reference for tests and benchmarks.
[[nodiscard]] MeshNearestPoint mesh_nearest_brute_force(const MeshShape& mesh,
                                                        const Eigen::Vector3d& p) noexcept;

}  // namespace graspkit::simulation
