// Plane z = z_m against a triangle mesh: segments chained through the mesh's edges.
#include <algorithm>
#include <cstdint>

#include "edge_key.hpp"
#include "graspkit/geometry/slice.hpp"

namespace graspkit::geometry {
namespace {

struct Segment {
  std::uint64_t from;  // the edge where the triangle's boundary walk goes from above to below
  std::uint64_t to;    // the edge where it goes from below to above
};

struct BBox2 {
  Eigen::Vector2d lo, hi;
};

BBox2 bbox_of(const std::vector<Eigen::Vector2d>& pts) {
  BBox2 b{pts.front(), pts.front()};
  for (const auto& p : pts) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

}  // namespace

SliceResult slice_mesh(const TriangleMesh& mesh, double z_m) {
  SliceResult r;
  r.z_m = z_m;
  const std::size_t nv = mesh.vertices_m.size();
  if (nv == 0 || mesh.triangles.empty()) return r;

  // Symbolic perturbation: on the plane counts as above (the slice at z_m - eps).
  std::vector<std::uint8_t> above(nv);
  for (std::size_t i = 0; i < nv; ++i) above[i] = mesh.vertices_m[i].z() >= z_m ? 1 : 0;

  std::vector<Segment> segs;
  for (const auto& t : mesh.triangles) {
    const int i0 = t[0], i1 = t[1], i2 = t[2];
    if (i0 < 0 || i1 < 0 || i2 < 0 || static_cast<std::size_t>(i0) >= nv ||
        static_cast<std::size_t>(i1) >= nv || static_cast<std::size_t>(i2) >= nv)
      continue;
    if (i0 == i1 || i1 == i2 || i2 == i0) continue;
    const std::uint8_t s0 = above[static_cast<std::size_t>(i0)];
    const std::uint8_t s1 = above[static_cast<std::size_t>(i1)];
    const std::uint8_t s2 = above[static_cast<std::size_t>(i2)];
    if (s0 == s1 && s1 == s2) continue;
    // Walk the boundary v0 -> v1 -> v2 -> v0; exactly one edge goes down and one goes up.
    // For an outward (counter-clockwise from outside) triangle, down -> up runs counter-clockwise
    // around the solid seen from +z.
    const int v[3] = {i0, i1, i2};
    const std::uint8_t s[3] = {s0, s1, s2};
    Segment seg{};
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      if (s[k] && !s[(k + 1) % 3]) seg.from = edge_key(a, b);
      if (!s[k] && s[(k + 1) % 3]) seg.to = edge_key(a, b);
    }
    segs.push_back(seg);
  }
  r.crossed_triangles = static_cast<int>(segs.size());
  if (segs.empty()) return r;

  // Nodes: the crossed edges, sorted (no hashing), each with its crossing point.
  std::vector<std::uint64_t> keys;
  keys.reserve(2 * segs.size());
  for (const auto& s : segs) {
    keys.push_back(s.from);
    keys.push_back(s.to);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  const std::size_t nn = keys.size();
  auto node_of = [&](std::uint64_t k) {
    return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), k) - keys.begin());
  };
  std::vector<Eigen::Vector2d> point(nn);
  for (std::size_t n = 0; n < nn; ++n) {
    int lo = static_cast<int>(keys[n] >> 32), hi = static_cast<int>(keys[n] & 0xFFFFFFFFu);
    // Interpolate from the vertex below (canonical, so both triangles of the edge agree).
    const Eigen::Vector3d* pb = &mesh.vertices_m[static_cast<std::size_t>(lo)];
    const Eigen::Vector3d* pa = &mesh.vertices_m[static_cast<std::size_t>(hi)];
    if (above[static_cast<std::size_t>(lo)]) std::swap(pb, pa);
    if (pa->z() == z_m) {
      point[n] = pa->head<2>();  // exactly on the plane: the vertex itself
    } else {
      const double t = (z_m - pb->z()) / (pa->z() - pb->z());  // in (0, 1): pa.z > z_m > pb.z
      point[n] = pb->head<2>() + t * (pa->head<2>() - pb->head<2>());
    }
  }
  // Undirected incidence (CSR): degree 2 for an edge of a closed 2-manifold.
  const std::size_t ns = segs.size();
  std::vector<int> from(ns), to(ns);
  std::vector<int> start(nn + 1, 0);
  for (std::size_t s = 0; s < ns; ++s) {
    from[s] = node_of(segs[s].from);
    to[s] = node_of(segs[s].to);
    ++start[static_cast<std::size_t>(from[s]) + 1];
    ++start[static_cast<std::size_t>(to[s]) + 1];
  }
  for (std::size_t n = 0; n < nn; ++n) start[n + 1] += start[n];
  std::vector<int> inc(static_cast<std::size_t>(start[nn]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < ns; ++s) {
      inc[static_cast<std::size_t>(fill[static_cast<std::size_t>(from[s])]++)] =
          static_cast<int>(s);
      inc[static_cast<std::size_t>(fill[static_cast<std::size_t>(to[s])]++)] = static_cast<int>(s);
    }
  }
  std::vector<std::uint8_t> used(ns, 0);
  // Next unused segment at node n, preferring one that leaves n in the mesh's direction.
  auto next_at = [&](int n) {
    int any = -1;
    for (int k = start[static_cast<std::size_t>(n)]; k < start[static_cast<std::size_t>(n) + 1];
         ++k) {
      const int s = inc[static_cast<std::size_t>(k)];
      if (used[static_cast<std::size_t>(s)]) continue;
      if (from[static_cast<std::size_t>(s)] == n) return s;
      if (any < 0) any = s;
    }
    return any;
  };
  // Walks from node n0 along segment s0; returns true when it came back to n0.
  auto walk = [&](int n0, int s0, std::vector<int>& nodes) {
    nodes.clear();
    int n = n0, s = s0;
    while (s >= 0) {
      nodes.push_back(n);
      used[static_cast<std::size_t>(s)] = 1;
      n = from[static_cast<std::size_t>(s)] == n ? to[static_cast<std::size_t>(s)]
                                                 : from[static_cast<std::size_t>(s)];
      if (n == n0) return true;
      s = next_at(n);
    }
    nodes.push_back(n);
    return false;
  };

  std::vector<int> nodes;
  auto emit_open = [&]() {
    std::vector<Eigen::Vector2d> chain;
    chain.reserve(nodes.size());
    for (int n : nodes) chain.push_back(point[static_cast<std::size_t>(n)]);
    r.open_chains.push_back(std::move(chain));
  };
  std::vector<Contour> closed;
  auto emit_closed = [&]() {
    Contour c;
    c.points_m.reserve(nodes.size());
    for (int n : nodes) {
      const Eigen::Vector2d& p = point[static_cast<std::size_t>(n)];
      if (c.points_m.empty() || c.points_m.back() != p) c.points_m.push_back(p);
    }
    while (c.points_m.size() > 1 && c.points_m.back() == c.points_m.front()) c.points_m.pop_back();
    c.area_m2 = c.points_m.size() >= 3 ? polygon_area(c.points_m) : 0.0;
    if (c.points_m.size() < 3 || c.area_m2 == 0.0) {
      ++r.degenerate_contours;
      return;
    }
    closed.push_back(std::move(c));
  };
  // Chains that cannot close start at odd-degree nodes (boundary edges): take them first.
  for (std::size_t n = 0; n < nn; ++n) {
    if ((start[n + 1] - start[n]) % 2 == 0) continue;
    const int s = next_at(static_cast<int>(n));
    if (s < 0) continue;
    if (walk(static_cast<int>(n), s, nodes))
      emit_closed();
    else
      emit_open();
  }
  for (std::size_t s = 0; s < ns; ++s) {
    if (used[s]) continue;
    if (walk(from[s], static_cast<int>(s), nodes))
      emit_closed();
    else
      emit_open();
  }
  r.open_chain_count = static_cast<int>(r.open_chains.size());

  // Nesting: a contour inside an odd number of others is a hole.
  std::vector<BBox2> boxes;
  boxes.reserve(closed.size());
  for (const auto& c : closed) boxes.push_back(bbox_of(c.points_m));
  for (std::size_t i = 0; i < closed.size(); ++i) {
    const Eigen::Vector2d& q = closed[i].points_m.front();
    for (std::size_t j = 0; j < closed.size(); ++j) {
      if (i == j) continue;
      const BBox2& b = boxes[j];
      if (q.x() < b.lo.x() || q.x() > b.hi.x() || q.y() < b.lo.y() || q.y() > b.hi.y()) continue;
      if (std::abs(closed[j].area_m2) < std::abs(closed[i].area_m2)) continue;  // cannot contain
      if (point_in_polygon(q, closed[j].points_m)) ++closed[i].depth;
    }
    Contour& c = closed[i];
    c.is_hole = c.depth % 2 == 1;
    if ((c.is_hole && c.area_m2 > 0.0) || (!c.is_hole && c.area_m2 < 0.0)) {
      std::reverse(c.points_m.begin(), c.points_m.end());
      c.area_m2 = -c.area_m2;
    }
  }
  r.contours = std::move(closed);
  r.contour_count = static_cast<int>(r.contours.size());
  double best = 0.0;
  for (std::size_t i = 0; i < r.contours.size(); ++i) {
    const Contour& c = r.contours[i];
    if (c.is_hole) {
      ++r.hole_count;
    } else if (c.area_m2 > best) {
      best = c.area_m2;
      r.largest_outer = static_cast<int>(i);
    }
  }
  return r;
}

}  // namespace graspkit::geometry
