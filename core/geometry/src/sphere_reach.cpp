#include "graspkit/geometry/sphere_reach.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::geometry {
namespace {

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
  std::vector<Eigen::Vector3d> lo, hi, centroids;
  const int nv = static_cast<int>(mesh.vertices_m.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d &b = mesh.vertices_m[t[1]], &c = mesh.vertices_m[t[2]];
    const Eigen::Vector3d ab = b - a, ac = c - a;
    if (!(ab.cross(ac).squaredNorm() > 0.0)) continue;  // no area: its edges belong to others
    all.push_back({a, ab, ac});
    lo.push_back(a.cwiseMin(b).cwiseMin(c));
    hi.push_back(a.cwiseMax(b).cwiseMax(c));
    centroids.push_back(a + (ab + ac) / 3.0);
  }
  BoxTree tree = build_box_tree(lo, hi, centroids);
  nodes_ = std::move(tree.nodes);
  tris_.reserve(all.size());
  for (const std::int32_t i : tree.order) tris_.push_back(all[static_cast<std::size_t>(i)]);
}

Eigen::Vector3d SphereReach::nearest_point_of_triangle(const Eigen::Vector3d& p,
                                                       std::size_t index) const noexcept {
  const Triangle& t = tris_[index];
  return nearest_point_on_triangle(p, t.a, t.ab, t.ac);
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
  std::int32_t stack[kBoxTreeStackSize];
  int top = 0;
  if (box_squared_distance(c, nodes_[0].lo, nodes_[0].hi) >= r2) return false;
  stack[top++] = 0;
  while (top > 0) {
    const BoxTreeNode& node = nodes_[stack[--top]];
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
  std::int32_t stack[kBoxTreeStackSize];
  int top = 0;
  int crossings = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BoxTreeNode& node = nodes_[stack[--top]];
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
