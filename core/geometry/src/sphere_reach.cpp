#include "graspkit/geometry/sphere_reach.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::geometry {
namespace {

constexpr std::int32_t kLeafSize = 4;
constexpr int kStackSize = 96;  // > 2 x depth: median splits give depth ~log2(n / 4) + 1

double box_squared_distance(const Eigen::Vector3d& c, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) noexcept {
  const Eigen::Vector3d d = (lo - c).cwiseMax(c - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Ray (origin o, direction with componentwise inverse inv_d) against a box: some t >= 0 inside?
bool ray_hits_box(const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) noexcept {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - o[k]) * inv_d[k], b = (hi[k] - o[k]) * inv_d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// A fixed direction with no simple relation to axis-aligned or symmetric meshes (a prism, a
// box), so that the parity ray meets an edge or a vertex with probability zero.
const Eigen::Vector3d kRayDirection = Eigen::Vector3d(0.5377, 0.6963, 0.4754).normalized();

}  // namespace

SphereReach::SphereReach(const TriangleMesh& mesh) {
  std::vector<Triangle> all;
  std::vector<Eigen::Vector3d> centroids;
  const int nv = static_cast<int>(mesh.vertices_m.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d ab = mesh.vertices_m[t[1]] - a, ac = mesh.vertices_m[t[2]] - a;
    if (!(ab.cross(ac).squaredNorm() > 0.0)) continue;  // no area: its edges belong to others
    all.push_back({a, ab, ac});
    centroids.push_back(a + (ab + ac) / 3.0);
  }
  if (all.empty()) return;
  std::vector<std::int32_t> order(all.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  tris_ = all;  // indexed by the original order while building
  nodes_.reserve(4 * all.size() / kLeafSize + 4);
  nodes_.push_back({});
  build(order, centroids, 0, static_cast<std::int32_t>(order.size()), 0);
  for (std::size_t i = 0; i < order.size(); ++i) tris_[i] = all[order[i]];
}

void SphereReach::build(std::vector<std::int32_t>& order,
                        const std::vector<Eigen::Vector3d>& centroids, std::int32_t begin,
                        std::int32_t end, std::size_t node) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo, clo = lo, chi = hi;
  for (std::int32_t i = begin; i < end; ++i) {
    const Triangle& t = tris_[order[i]];
    const Eigen::Vector3d b = t.a + t.ab, c = t.a + t.ac;
    lo = lo.cwiseMin(t.a).cwiseMin(b).cwiseMin(c);
    hi = hi.cwiseMax(t.a).cwiseMax(b).cwiseMax(c);
    clo = clo.cwiseMin(centroids[order[i]]);
    chi = chi.cwiseMax(centroids[order[i]]);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(
      order.begin() + begin, order.begin() + mid, order.begin() + end,
      [&](std::int32_t a, std::int32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  // Children as a pair (right = left + 1), allocated before recursing.
  const std::size_t left = nodes_.size();
  nodes_.push_back({});
  nodes_.push_back({});
  nodes_[node].first = static_cast<std::int32_t>(left);
  nodes_[node].count = 0;
  build(order, centroids, begin, mid, left);
  build(order, centroids, mid, end, left + 1);
}

Eigen::Vector3d SphereReach::nearest_point_of_triangle(const Eigen::Vector3d& p,
                                                       std::size_t index) const noexcept {
  // Ericson, Real-Time Collision Detection, 5.1.5 (closest point by Voronoi regions).
  const Triangle& t = tris_[index];
  const Eigen::Vector3d ap = p - t.a;
  const double d1 = t.ab.dot(ap), d2 = t.ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return t.a;
  const Eigen::Vector3d bp = ap - t.ab;
  const double d3 = t.ab.dot(bp), d4 = t.ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return t.a + t.ab;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return t.a + (d1 / (d1 - d3)) * t.ab;
  const Eigen::Vector3d cp = ap - t.ac;
  const double d5 = t.ab.dot(cp), d6 = t.ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return t.a + t.ac;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return t.a + (d2 / (d2 - d6)) * t.ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return t.a + t.ab + w * (t.ac - t.ab);
  }
  const double denom = 1.0 / (va + vb + vc);
  return t.a + (vb * denom) * t.ab + (vc * denom) * t.ac;
}

double SphereReach::squared_distance_to_triangle(const Eigen::Vector3d& p,
                                                 std::size_t index) const noexcept {
  return (p - nearest_point_of_triangle(p, index)).squaredNorm();
}

bool SphereReach::surface_within(const Eigen::Vector3d& c, double radius_m, std::int32_t* hint,
                                 Eigen::Vector3d* witness) const noexcept {
  if (nodes_.empty()) return false;
  const double r2 = radius_m * radius_m;
  if (hint && *hint >= 0 && static_cast<std::size_t>(*hint) < tris_.size()) {
    const Eigen::Vector3d q = nearest_point_of_triangle(c, static_cast<std::size_t>(*hint));
    if ((c - q).squaredNorm() < r2) {
      if (witness) *witness = q;
      return true;
    }
  }
  // Depth first, nearer child first; a box farther than r cannot hold a triangle within r.
  std::int32_t stack[kStackSize];
  int top = 0;
  if (box_squared_distance(c, nodes_[0].lo, nodes_[0].hi) >= r2) return false;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Eigen::Vector3d q = nearest_point_of_triangle(c, static_cast<std::size_t>(i));
        if ((c - q).squaredNorm() < r2) {
          if (hint) *hint = i;
          if (witness) *witness = q;
          return true;
        }
      }
      continue;
    }
    const std::int32_t l = node.first, r = node.first + 1;
    const double dl = box_squared_distance(c, nodes_[l].lo, nodes_[l].hi);
    const double dr = box_squared_distance(c, nodes_[r].lo, nodes_[r].hi);
    // Push the farther one first so the nearer one is visited next.
    const bool left_first = dl <= dr;
    const std::int32_t near = left_first ? l : r, far = left_first ? r : l;
    const double dnear = left_first ? dl : dr, dfar = left_first ? dr : dl;
    if (dfar < r2) stack[top++] = far;
    if (dnear < r2) stack[top++] = near;
  }
  return false;
}

bool SphereReach::inside(const Eigen::Vector3d& c) const noexcept {
  if (nodes_.empty()) return false;
  const Eigen::Vector3d& d = kRayDirection;
  const Eigen::Vector3d inv_d = d.cwiseInverse();
  std::int32_t stack[kStackSize];
  int top = 0;
  int crossings = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!ray_hits_box(c, inv_d, node.lo, node.hi)) continue;
    if (node.count == 0) {
      stack[top++] = node.first;
      stack[top++] = node.first + 1;
      continue;
    }
    for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
      // Moeller-Trumbore; a hit needs t > 0 and the point inside the closed triangle.
      const Triangle& t = tris_[static_cast<std::size_t>(i)];
      const Eigen::Vector3d pvec = d.cross(t.ac);
      const double det = t.ab.dot(pvec);
      if (det == 0.0) continue;  // ray parallel to the plane: no crossing
      const double inv = 1.0 / det;
      const Eigen::Vector3d tvec = c - t.a;
      const double u = tvec.dot(pvec) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const Eigen::Vector3d qvec = tvec.cross(t.ab);
      const double v = d.dot(qvec) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      if (t.ac.dot(qvec) * inv > 0.0) ++crossings;
    }
  }
  return (crossings & 1) != 0;
}

bool SphereReach::reaches(const Eigen::Vector3d& c, double radius_m,
                          std::int32_t* hint) const noexcept {
  return surface_within(c, radius_m, hint) || inside(c);
}

}  // namespace graspkit::geometry
