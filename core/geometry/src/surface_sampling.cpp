#include "graspkit/geometry/surface_sampling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace graspkit::geometry {
namespace {

// [0, 1) from 53 random bits: the same on every standard library (libstdc++'s
// uniform_real_distribution is too, but the standard does not promise it).
double unit_uniform(std::mt19937_64& rng) noexcept {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

double squared_distance_point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) noexcept {
  return (p - nearest_point_on_triangle(p, a, b - a, c - a)).squaredNorm();
}

SurfaceSampler::SurfaceSampler(const TriangleMesh& mesh) {
  const auto n_vertices = static_cast<int>(mesh.vertices_m.size());
  area_by_mesh_index_.assign(mesh.triangles.size(), 0.0);
  double signed_volume6 = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    max_vertex_distance_m_ = std::max(max_vertex_distance_m_, v.norm());
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (std::any_of(tri.begin(), tri.end(), [&](int i) { return i < 0 || i >= n_vertices; })) {
      continue;
    }
    const Eigen::Vector3d& a = mesh.vertices_m[tri[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[tri[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[tri[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double twice_area = cross.norm();
    if (!(twice_area > 0.0) || !std::isfinite(twice_area)) continue;
    signed_volume6 += a.dot(b.cross(c));
    tris_.push_back({a, b, c, -cross / twice_area, 0.5 * twice_area, static_cast<std::int32_t>(t)});
    area_by_mesh_index_[t] = 0.5 * twice_area;
  }
  outward_ = signed_volume6 >= 0.0;
  if (!outward_) {
    for (Triangle& t : tris_) t.n_in = -t.n_in;
  }
  cumulative_.resize(tris_.size());
  double sum = 0.0;
  for (std::size_t t = 0; t < tris_.size(); ++t) cumulative_[t] = (sum += tris_[t].area);
  if (tris_.empty()) return;

  std::vector<Eigen::Vector3d> lo(tris_.size()), hi(tris_.size()), centroids(tris_.size());
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const Triangle& tri = tris_[t];
    lo[t] = tri.a.cwiseMin(tri.b).cwiseMin(tri.c);
    hi[t] = tri.a.cwiseMax(tri.b).cwiseMax(tri.c);
    centroids[t] = (tri.a + tri.b + tri.c) / 3.0;
  }
  BoxTree tree = build_box_tree(lo, hi, centroids);
  nodes_ = std::move(tree.nodes);
  leaf_order_ = std::move(tree.order);
}

double SurfaceSampler::triangle_area_m2(std::size_t mesh_triangle) const noexcept {
  return mesh_triangle < area_by_mesh_index_.size() ? area_by_mesh_index_[mesh_triangle] : 0.0;
}

SurfacePoint SurfaceSampler::sample(std::mt19937_64& rng) const noexcept {
  const double target = unit_uniform(rng) * cumulative_.back();
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  if (it == cumulative_.end()) --it;
  const Triangle& t = tris_[static_cast<std::size_t>(it - cumulative_.begin())];
  // Uniform in the triangle: p = (1 - sqrt(u)) a + sqrt(u) (1 - v) b + sqrt(u) v c.
  const double su = std::sqrt(unit_uniform(rng));
  const double v = unit_uniform(rng);
  SurfacePoint out;
  out.p_O = (1.0 - su) * t.a + su * (1.0 - v) * t.b + su * v * t.c;
  out.n_in_O = t.n_in;
  out.triangle = t.mesh_index;
  return out;
}

SurfacePatch SurfaceSampler::patch_about_mean(const Eigen::Vector3d& p, double radius_m,
                                              std::vector<std::int32_t>& scratch) const {
  SurfacePatch out;
  scratch.clear();
  if (nodes_.empty()) return out;
  const double r2 = radius_m * radius_m;
  std::int32_t stack[kBoxTreeStackSize];
  int top = 0;
  if (box_squared_distance(p, nodes_[0].lo, nodes_[0].hi) > r2) return out;
  stack[top++] = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  while (top > 0) {
    const BoxTreeNode& node = nodes_[stack[--top]];
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = tris_[leaf_order_[i]];
        if (squared_distance_point_triangle(p, t.a, t.b, t.c) > r2) continue;
        scratch.push_back(leaf_order_[i]);
        sum += t.area * t.n_in;
        out.area_m2 += t.area;
      }
      continue;
    }
    for (const std::int32_t child : {node.first, node.first + 1}) {
      if (box_squared_distance(p, nodes_[child].lo, nodes_[child].hi) <= r2 &&
          top < kBoxTreeStackSize) {
        stack[top++] = child;
      }
    }
  }
  out.triangles = static_cast<int>(scratch.size());
  const double norm = sum.norm();
  if (!(norm > 0.0)) return out;
  out.n_in_mean_O = sum / norm;
  out.mean_resultant = norm / out.area_m2;
  double min_cos = 1.0;
  for (const std::int32_t t : scratch) {
    min_cos = std::min(min_cos, std::clamp(tris_[t].n_in.dot(out.n_in_mean_O), -1.0, 1.0));
  }
  out.max_deviation_rad = std::acos(min_cos);
  return out;
}

}  // namespace graspkit::geometry
