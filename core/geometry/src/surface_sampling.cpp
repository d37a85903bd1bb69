#include "graspkit/geometry/surface_sampling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace graspkit::geometry {
namespace {

constexpr int kLeafSize = 4;
// Median splits keep the tree balanced: depth <= log2(n / kLeafSize) + 1, far below this for
// any mesh that fits in memory.
constexpr int kStackSize = 128;

// [0, 1) from 53 random bits: the same on every standard library (libstdc++'s
// uniform_real_distribution is too, but the standard does not promise it).
double unit_uniform(std::mt19937_64& rng) noexcept {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double box_squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) noexcept {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace

double squared_distance_point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) noexcept {
  // Closest point by Voronoi regions (Ericson 5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.squaredNorm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (a + (d1 / (d1 - d3)) * ab)).squaredNorm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (a + (d2 / (d2 - d6)) * ac)).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).squaredNorm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + (vb * denom) * ab + (vc * denom) * ac)).squaredNorm();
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

  std::vector<Eigen::Vector3d> centroids(tris_.size());
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    centroids[t] = (tris_[t].a + tris_[t].b + tris_[t].c) / 3.0;
  }
  leaf_order_.resize(tris_.size());
  std::iota(leaf_order_.begin(), leaf_order_.end(), 0);
  nodes_.reserve(2 * tris_.size() / kLeafSize + 2);
  nodes_.push_back({});
  build(0, static_cast<std::int32_t>(tris_.size()), 0, centroids);
}

void SurfaceSampler::build(std::int32_t begin, std::int32_t end, std::size_t node,
                           const std::vector<Eigen::Vector3d>& centroids) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::int32_t i = begin; i < end; ++i) {
    const Triangle& t = tris_[leaf_order_[i]];
    lo = lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    hi = hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(
      leaf_order_.begin() + begin, leaf_order_.begin() + mid, leaf_order_.begin() + end,
      [&](std::int32_t x, std::int32_t y) { return centroids[x][axis] < centroids[y][axis]; });
  const auto left = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_.push_back({});
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(begin, mid, static_cast<std::size_t>(left), centroids);
  build(mid, end, static_cast<std::size_t>(left) + 1, centroids);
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
  std::int32_t stack[kStackSize];
  int top = 0;
  if (box_squared_distance(p, nodes_[0].lo, nodes_[0].hi) > r2) return out;
  stack[top++] = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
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
      if (box_squared_distance(p, nodes_[child].lo, nodes_[child].hi) <= r2 && top < kStackSize) {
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
