#include "graspkit/simulation/mesh_nearest.hpp"

#include <Eigen/Geometry>
#include <limits>

#include "graspkit/geometry/box_tree.hpp"

namespace graspkit::simulation {
namespace {

// The one per-triangle computation both paths share, so that they agree bitwise.
struct MeshNearestCandidate {
  Eigen::Vector3d q;
  double d2;
};
MeshNearestCandidate mesh_nearest_candidate(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& ab,
                                            const Eigen::Vector3d& ac) noexcept {
  const Eigen::Vector3d q = geometry::nearest_point_on_triangle(p, a, ab, ac);
  return {q, (p - q).squaredNorm()};
}

// The loop's rule: a smaller distance wins, an equal one only with a lower mesh index.
bool mesh_nearest_better(double d2, std::int32_t index, const MeshNearestPoint& best) noexcept {
  return d2 < best.squared_distance || (d2 == best.squared_distance && index < best.triangle);
}

}  // namespace

MeshNearest::MeshNearest(const MeshShape& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Triangle> all;
  std::vector<Eigen::Vector3d> lo, hi, centroids;
  all.reserve(n);
  lo.reserve(n);
  hi.reserve(n);
  centroids.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices_O_m.at(static_cast<std::size_t>(t[0]));
    const Eigen::Vector3d& b = mesh.vertices_O_m.at(static_cast<std::size_t>(t[1]));
    const Eigen::Vector3d& c = mesh.vertices_O_m.at(static_cast<std::size_t>(t[2]));
    const Eigen::Vector3d ab = b - a, ac = c - a;
    all.push_back({a, ab, ac, ab.cross(ac).normalized(), static_cast<std::int32_t>(i)});
    lo.push_back(a.cwiseMin(b).cwiseMin(c));
    hi.push_back(a.cwiseMax(b).cwiseMax(c));
    centroids.push_back((a + b + c) / 3.0);
  }
  geometry::BoxTree tree = geometry::build_box_tree(lo, hi, centroids);
  nodes_.reserve(tree.nodes.size());
  for (const geometry::BoxTreeNode& node : tree.nodes)
    nodes_.push_back({node.lo, node.hi, node.first, node.count});
  tris_.reserve(n);
  slot_of_.assign(n, -1);
  for (const std::int32_t i : tree.order) {
    slot_of_[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(tris_.size());
    tris_.push_back(all[static_cast<std::size_t>(i)]);
  }
}

MeshNearestPoint MeshNearest::nearest(const Eigen::Vector3d& p, std::int32_t* hint) const noexcept {
  MeshNearestPoint best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  std::int32_t best_slot = -1;
  auto consider = [&](std::int32_t slot) {
    const Triangle& t = tris_[static_cast<std::size_t>(slot)];
    const MeshNearestCandidate c = mesh_nearest_candidate(p, t.a, t.ab, t.ac);
    if (best_slot < 0 || mesh_nearest_better(c.d2, t.index, best)) {
      best.squared_distance = c.d2;
      best.triangle = t.index;
      best.point = c.q;
      best_slot = slot;
    }
  };
  // A nearby answer first (the fingertip moved little since the last step): most boxes then fall
  // outside the bound at once.
  if (hint && *hint >= 0 && static_cast<std::size_t>(*hint) < slot_of_.size()) {
    consider(slot_of_[static_cast<std::size_t>(*hint)]);
  }
  // Depth first, nearer child first. A box farther than the best distance holds no better
  // triangle; one at exactly that distance may hold an equal one of lower index, so it is kept.
  std::int32_t stack[geometry::kBoxTreeStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (geometry::box_squared_distance(p, node.lo, node.hi) > best.squared_distance) continue;
    if (node.count > 0) {
      for (std::int32_t s = node.first; s < node.first + node.count; ++s) consider(s);
      continue;
    }
    const std::int32_t l = node.first, r = node.first + 1;
    const Node &nl = nodes_[static_cast<std::size_t>(l)], &nr = nodes_[static_cast<std::size_t>(r)];
    const double dl = geometry::box_squared_distance(p, nl.lo, nl.hi);
    const double dr = geometry::box_squared_distance(p, nr.lo, nr.hi);
    const bool left_first = dl <= dr;
    const double dnear = left_first ? dl : dr, dfar = left_first ? dr : dl;
    if (dfar <= best.squared_distance) stack[top++] = left_first ? r : l;
    if (dnear <= best.squared_distance) stack[top++] = left_first ? l : r;
  }
  best.face_normal = tris_[static_cast<std::size_t>(best_slot)].n;
  if (hint) *hint = best.triangle;
  return best;
}

MeshNearestPoint mesh_nearest_brute_force(const MeshShape& mesh,
                                          const Eigen::Vector3d& p) noexcept {
  MeshNearestPoint best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices_O_m[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d ab = mesh.vertices_O_m[static_cast<std::size_t>(t[1])] - a;
    const Eigen::Vector3d ac = mesh.vertices_O_m[static_cast<std::size_t>(t[2])] - a;
    const MeshNearestCandidate c = mesh_nearest_candidate(p, a, ab, ac);
    if (c.d2 < best.squared_distance) {
      best.squared_distance = c.d2;
      best.triangle = static_cast<std::int32_t>(i);
      best.point = c.q;
      best.face_normal = ab.cross(ac).normalized();
    }
  }
  return best;
}

}  // namespace graspkit::simulation
