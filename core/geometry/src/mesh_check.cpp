// Mesh topology and volume report; the prism generator.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "edge_key.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {
namespace {

struct EdgeUse {
  std::uint64_t key;  // (min << 32) | max
  int forward;        // +1 when traversed min -> max, -1 otherwise
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

MeshReport check_mesh(const TriangleMesh& mesh) {
  MeshReport r;
  const std::size_t nv = mesh.vertices_m.size();
  r.vertex_count = static_cast<int>(nv);
  r.triangle_count = static_cast<int>(mesh.triangles.size());
  if (nv > 0) {
    r.bbox_min_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    r.bbox_max_m = -r.bbox_min_m;
    for (const auto& p : mesh.vertices_m) {
      r.bbox_min_m = r.bbox_min_m.cwiseMin(p);
      r.bbox_max_m = r.bbox_max_m.cwiseMax(p);
    }
  }
  const Eigen::Vector3d centre = 0.5 * (r.bbox_min_m + r.bbox_max_m);
  std::vector<char> used(nv, 0);
  std::vector<EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 3);
  double six_volume = 0.0;
  int valid = 0;
  for (const auto& t : mesh.triangles) {
    bool in_range = true;
    for (int i : t) in_range = in_range && i >= 0 && static_cast<std::size_t>(i) < nv;
    if (!in_range) {
      ++r.invalid_triangles;
      continue;
    }
    ++valid;
    for (int i : t) used[static_cast<std::size_t>(i)] = 1;
    const Eigen::Vector3d a = mesh.vertices_m[static_cast<std::size_t>(t[0])] - centre;
    const Eigen::Vector3d b = mesh.vertices_m[static_cast<std::size_t>(t[1])] - centre;
    const Eigen::Vector3d c = mesh.vertices_m[static_cast<std::size_t>(t[2])] - centre;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double l2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
    if (repeated || n.norm() <= MeshReport::kDegenerateRelTol * l2) ++r.degenerate_triangles;
    r.surface_area_m2 += 0.5 * n.norm();
    six_volume += a.dot(b.cross(c));
    if (repeated) continue;  // a line, not a face: no edges
    for (int k = 0; k < 3; ++k) {
      const int u = t[static_cast<std::size_t>(k)];
      const int v = t[static_cast<std::size_t>((k + 1) % 3)];
      edges.push_back({edge_key(u, v), u < v ? 1 : -1});
    }
  }
  for (char u : used) r.unused_vertices += u ? 0 : 1;
  r.volume_m3 = six_volume / 6.0;
  r.outward = r.volume_m3 > 0.0;

  std::sort(edges.begin(), edges.end(),
            [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int net = 0;
    while (j < edges.size() && edges[j].key == edges[i].key) net += edges[j++].forward;
    const std::size_t uses = j - i;
    ++r.edge_count;
    if (uses == 1)
      ++r.boundary_edges;
    else if (uses >= 3)
      ++r.non_manifold_edges;
    else if (net != 0)
      ++r.inconsistent_edges;
    i = j;
  }
  r.watertight = valid > 0 && r.boundary_edges == 0;
  r.consistently_oriented = r.watertight && r.non_manifold_edges == 0 && r.inconsistent_edges == 0;
  return r;
}

TriangleMesh clean_mesh(const TriangleMesh& mesh, CleanStats* stats,
                        std::vector<int>* kept_triangles) {
  CleanStats st;
  const std::size_t nv = mesh.vertices_m.size();
  const std::size_t nt = mesh.triangles.size();
  std::vector<char> keep(nt, 1);
  // Key: the sorted vertex triple; parity: whether the triangle's order is an even permutation
  // of the sorted one (same orientation) or odd (opposite).
  struct Face {
    int a, b, c;
    bool even;
    int index;
  };
  std::vector<Face> faces;
  faces.reserve(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    const auto& t = mesh.triangles[i];
    bool in_range = true;
    for (int v : t) in_range = in_range && v >= 0 && static_cast<std::size_t>(v) < nv;
    if (!in_range) {
      keep[i] = 0;
      ++st.invalid_index;
      continue;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      keep[i] = 0;
      ++st.repeated_index;
      continue;
    }
    // Rotate so the smallest index is first; then (m, x, y) is even iff x < y.
    int r = 0;
    if (t[1] < t[r]) r = 1;
    if (t[2] < t[r]) r = 2;
    const int m0 = t[static_cast<std::size_t>(r)], x = t[static_cast<std::size_t>((r + 1) % 3)],
              y = t[static_cast<std::size_t>((r + 2) % 3)];
    faces.push_back({m0, std::min(x, y), std::max(x, y), x < y, static_cast<int>(i)});
  }
  std::sort(faces.begin(), faces.end(), [](const Face& p, const Face& q) {
    if (p.a != q.a) return p.a < q.a;
    if (p.b != q.b) return p.b < q.b;
    if (p.c != q.c) return p.c < q.c;
    return p.index < q.index;
  });
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j].a == faces[i].a && faces[j].b == faces[i].b &&
           faces[j].c == faces[i].c)
      ++j;
    // Cancel opposite pairs within the group, in index order.
    std::vector<int> even, odd;
    for (std::size_t k = i; k < j; ++k) (faces[k].even ? even : odd).push_back(faces[k].index);
    const std::size_t pairs = std::min(even.size(), odd.size());
    for (std::size_t k = 0; k < pairs; ++k) {
      keep[static_cast<std::size_t>(even[k])] = 0;
      keep[static_cast<std::size_t>(odd[k])] = 0;
    }
    st.fin_pairs += static_cast<int>(pairs);
    i = j;
  }
  TriangleMesh out;
  out.vertices_m = mesh.vertices_m;
  if (kept_triangles) kept_triangles->clear();
  for (std::size_t i = 0; i < nt; ++i) {
    if (!keep[i]) continue;
    out.triangles.push_back(mesh.triangles[i]);
    if (kept_triangles) kept_triangles->push_back(static_cast<int>(i));
  }
  if (stats) *stats = st;
  return out;
}

std::string describe(const MeshReport& r) {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%d triangles, %d vertices, %s%s, %d degenerate, %d boundary edges, %d non-manifold "
      "edges, %d inconsistent edges, volume %.6g m^3 (%s), bbox (%.4f, %.4f, %.4f)..(%.4f, "
      "%.4f, %.4f) m",
      r.triangle_count, r.vertex_count, r.watertight ? "watertight" : "open",
      r.consistently_oriented ? ", consistently oriented" : "", r.degenerate_triangles,
      r.boundary_edges, r.non_manifold_edges, r.inconsistent_edges, r.volume_m3,
      r.outward ? "outward" : "inward", r.bbox_min_m.x(), r.bbox_min_m.y(), r.bbox_min_m.z(),
      r.bbox_max_m.x(), r.bbox_max_m.y(), r.bbox_max_m.z());
  return buf;
}

TriangleMesh prism_mesh(std::span<const Eigen::Vector2d> polygon_ccw, double height_m) {
  TriangleMesh m;
  const int n = static_cast<int>(polygon_ccw.size());
  if (n < 3 || !std::isfinite(height_m) || height_m <= 0.0) return m;
  std::vector<Eigen::Vector2d> poly(polygon_ccw.begin(), polygon_ccw.end());
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!poly[static_cast<std::size_t>(i)].allFinite()) return m;
    area2 += cross2(poly[static_cast<std::size_t>(i)], poly[static_cast<std::size_t>((i + 1) % n)]);
  }
  if (area2 == 0.0) return m;
  if (area2 < 0.0) std::reverse(poly.begin(), poly.end());

  // Ear clipping on the counter-clockwise polygon: O(n^3) worst case, fine for the few dozen
  // vertices of a prism's polygon.
  std::vector<std::array<int, 3>> cap;
  std::vector<int> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
  auto P = [&](int i) -> const Eigen::Vector2d& { return poly[static_cast<std::size_t>(i)]; };
  int guard = 0;
  while (idx.size() > 3 && guard++ < 4 * n * n) {
    const int k = static_cast<int>(idx.size());
    bool clipped = false;
    for (int i = 0; i < k && !clipped; ++i) {
      const int a = idx[static_cast<std::size_t>((i + k - 1) % k)];
      const int b = idx[static_cast<std::size_t>(i)];
      const int c = idx[static_cast<std::size_t>((i + 1) % k)];
      if (cross2(P(b) - P(a), P(c) - P(b)) <= 0.0) continue;  // reflex or collinear corner
      bool empty = true;
      for (int j : idx) {
        if (j == a || j == b || j == c) continue;
        const Eigen::Vector2d& q = P(j);
        if (cross2(P(b) - P(a), q - P(a)) >= 0.0 && cross2(P(c) - P(b), q - P(b)) >= 0.0 &&
            cross2(P(a) - P(c), q - P(c)) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      cap.push_back({a, b, c});
      idx.erase(idx.begin() + i);
      clipped = true;
    }
    if (!clipped) {
      // Only collinear corners are left (or the polygon is not simple): clip any corner.
      cap.push_back({idx[static_cast<std::size_t>(k - 1)], idx[0], idx[1]});
      idx.erase(idx.begin());
    }
  }
  if (idx.size() == 3) cap.push_back({idx[0], idx[1], idx[2]});

  m.vertices_m.reserve(static_cast<std::size_t>(2 * n));
  for (int i = 0; i < n; ++i) m.vertices_m.emplace_back(P(i).x(), P(i).y(), 0.0);
  for (int i = 0; i < n; ++i) m.vertices_m.emplace_back(P(i).x(), P(i).y(), height_m);
  for (const auto& t : cap) {
    m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // top: counter-clockwise seen from +z
    m.triangles.push_back({t[0], t[2], t[1]});              // bottom: reversed, normal -z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // Outward normal of the side i->j of a counter-clockwise polygon: (edge) x z.
    m.triangles.push_back({i, j, j + n});
    m.triangles.push_back({i, j + n, i + n});
  }
  return m;
}

}  // namespace graspkit::geometry
