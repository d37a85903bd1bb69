// 2-D polygon tools: area, containment, convex hull, simplification, the planar outline.
#include <algorithm>
#include <cmath>
#include <utility>

#include "graspkit/geometry/slice.hpp"

namespace graspkit::geometry {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool lex_less(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

double polygon_area(std::span<const Eigen::Vector2d> poly) {
  const std::size_t n = poly.size();
  if (n < 3) return 0.0;
  // About the first vertex, to limit cancellation far from the origin.
  const Eigen::Vector2d o = poly[0];
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) s += cross(o, poly[i], poly[i + 1]);
  return 0.5 * s;
}

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> poly) {
  int winding = 0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && cross(a, b, p) > 0.0) ++winding;
    } else if (b.y() <= p.y() && cross(a, b, p) < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

std::vector<Eigen::Vector2d> convex_hull(std::span<const Eigen::Vector2d> points) {
  std::vector<Eigen::Vector2d> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), lex_less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  const std::size_t n = p.size();
  if (n < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);     // the last point is the first
  if (h.size() < 3) {  // all collinear: the two extremes
    return {p.front(), p.back()};
  }
  return h;
}

std::vector<Eigen::Vector2d> simplify_polygon(std::span<const Eigen::Vector2d> poly,
                                              double tolerance_m) {
  const std::size_t n = poly.size();
  if (n < 3) return {poly.begin(), poly.end()};
  std::size_t a = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (lex_less(poly[i], poly[a])) a = i;
  std::size_t b = a;
  double far = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (poly[i] - poly[a]).squaredNorm();
    if (d > far) {
      far = d;
      b = i;
    }
  }
  if (far <= 0.0) return {poly[a]};
  // Indices in unrolled space [a, a + n]; actual index = i mod n.
  const std::size_t bu = b > a ? b : b + n;
  std::vector<char> keep(n, 0);
  keep[a] = keep[b] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{a, bu}, {bu, a + n}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j <= i + 1) continue;
    const Eigen::Vector2d& pi = poly[i % n];
    const Eigen::Vector2d& pj = poly[j % n];
    double worst = -1.0;
    std::size_t m = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = segment_distance(poly[k % n], pi, pj);
      if (d > worst) {
        worst = d;
        m = k;
      }
    }
    if (worst > tolerance_m) {
      keep[m % n] = 1;
      stack.emplace_back(i, m);
      stack.emplace_back(m, j);
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(poly[i]);
  return out;
}

std::vector<Eigen::Vector2d> planar_outline(const SliceResult& slice, double tolerance_m) {
  const Contour* outer = slice.largest_outer_contour();
  if (outer == nullptr) return {};
  const std::vector<Eigen::Vector2d> hull = convex_hull(outer->points_m);
  if (hull.size() < 3) return hull;
  return simplify_polygon(hull, tolerance_m);
}

}  // namespace graspkit::geometry
