#pragma once
// The axis-aligned bounding-box hierarchy under SphereReach and SurfaceSampler (one tree, two
// queries): items (triangles) are split at the median of their centroids along the longest axis
// of the centroids' box, down to at most kBoxTreeLeafSize items per leaf. Median splits keep it
// balanced, so its depth is about log2(n / kBoxTreeLeafSize) + 1 and a fixed traversal stack of
// kBoxTreeStackSize entries (> 2 x depth for any mesh that fits in memory) never overflows.
// Own tree rather than FCL's: both queries stop early or collect whole triangles, which FCL's
// nearest-distance query does not do.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace graspkit::geometry {

inline constexpr std::int32_t kBoxTreeLeafSize = 4;
inline constexpr int kBoxTreeStackSize = 128;

struct BoxTreeNode {
  Eigen::Vector3d lo, hi;
  std::int32_t first = 0;  // leaf: first item (position in BoxTree::order); inner: left child,
                           // the right one is first + 1
  std::int32_t count = 0;  // leaf: items (> 0); inner: 0
};

struct BoxTree {
  std::vector<BoxTreeNode> nodes;   // nodes[0] is the root; empty for no items
  std::vector<std::int32_t> order;  // item indices, grouped by leaf
};

// Item i spans the box [lo[i], hi[i]] and has the centroid centroids[i] (all three the same size).
[[nodiscard]] BoxTree build_box_tree(const std::vector<Eigen::Vector3d>& lo,
                                     const std::vector<Eigen::Vector3d>& hi,
                                     const std::vector<Eigen::Vector3d>& centroids);

// Squared distance from p to the box [lo, hi] (0 inside).
[[nodiscard]] inline double box_squared_distance(const Eigen::Vector3d& p,
                                                 const Eigen::Vector3d& lo,
                                                 const Eigen::Vector3d& hi) noexcept {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

// The point of triangle (a, a + ab, a + ac) nearest p (Ericson, Real-Time Collision Detection,
// 5.1.5: closest point by Voronoi regions).
[[nodiscard]] Eigen::Vector3d nearest_point_on_triangle(const Eigen::Vector3d& p,
                                                        const Eigen::Vector3d& a,
                                                        const Eigen::Vector3d& ab,
                                                        const Eigen::Vector3d& ac) noexcept;

}  // namespace graspkit::geometry
