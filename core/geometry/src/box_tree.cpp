#include "graspkit/geometry/box_tree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace graspkit::geometry {
namespace {

struct TreeBuilder {
  const std::vector<Eigen::Vector3d>& lo;
  const std::vector<Eigen::Vector3d>& hi;
  const std::vector<Eigen::Vector3d>& centroids;
  BoxTree& tree;

  void build(std::int32_t begin, std::int32_t end, std::size_t node) {
    Eigen::Vector3d box_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d box_hi = -box_lo, c_lo = box_lo, c_hi = box_hi;
    for (std::int32_t i = begin; i < end; ++i) {
      const auto item = static_cast<std::size_t>(tree.order[static_cast<std::size_t>(i)]);
      box_lo = box_lo.cwiseMin(lo[item]);
      box_hi = box_hi.cwiseMax(hi[item]);
      c_lo = c_lo.cwiseMin(centroids[item]);
      c_hi = c_hi.cwiseMax(centroids[item]);
    }
    tree.nodes[node].lo = box_lo;
    tree.nodes[node].hi = box_hi;
    if (end - begin <= kBoxTreeLeafSize) {
      tree.nodes[node].first = begin;
      tree.nodes[node].count = end - begin;
      return;
    }
    int axis = 0;
    (c_hi - c_lo).maxCoeff(&axis);
    const std::int32_t mid = begin + (end - begin) / 2;
    std::nth_element(tree.order.begin() + begin, tree.order.begin() + mid, tree.order.begin() + end,
                     [&](std::int32_t a, std::int32_t b) {
                       return centroids[static_cast<std::size_t>(a)][axis] <
                              centroids[static_cast<std::size_t>(b)][axis];
                     });
    // Children as a pair (right = left + 1), allocated before recursing.
    const std::size_t left = tree.nodes.size();
    tree.nodes.emplace_back();
    tree.nodes.emplace_back();
    tree.nodes[node].first = static_cast<std::int32_t>(left);
    tree.nodes[node].count = 0;
    build(begin, mid, left);
    build(mid, end, left + 1);
  }
};

}  // namespace

BoxTree build_box_tree(const std::vector<Eigen::Vector3d>& lo,
                       const std::vector<Eigen::Vector3d>& hi,
                       const std::vector<Eigen::Vector3d>& centroids) {
  BoxTree tree;
  if (centroids.empty()) return tree;
  tree.order.resize(centroids.size());
  std::iota(tree.order.begin(), tree.order.end(), 0);
  tree.nodes.reserve(4 * centroids.size() / kBoxTreeLeafSize + 4);
  tree.nodes.emplace_back();
  TreeBuilder{lo, hi, centroids, tree}.build(0, static_cast<std::int32_t>(centroids.size()), 0);
  return tree;
}

Eigen::Vector3d nearest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& ab,
                                          const Eigen::Vector3d& ac) noexcept {
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = ap - ab;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return a + ab;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = ap - ac;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return a + ac;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return a + ab + w * (ac - ab);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

}  // namespace graspkit::geometry
