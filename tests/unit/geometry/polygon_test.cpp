// 2-D tools: convex hull, simplification, planar outline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"

namespace graspkit::geometry {
namespace {

using V2 = Eigen::Vector2d;

double distance_to_polygon(const V2& p, const std::vector<V2>& poly) {
  double best = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const V2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

TEST(ConvexHull, SquareWithInteriorCollinearAndDuplicatePoints) {
  const std::vector<V2> pts = {V2(1, 1),   V2(0, 0), V2(0.5, 0.5), V2(1, 0),
                               V2(0.5, 0),  // collinear
                               V2(0, 1),   V2(0, 0), V2(0.2, 0.7), V2(1, 0.5)};
  const auto h = convex_hull(pts);
  ASSERT_EQ(h.size(), 4u);
  // Counter-clockwise from the lowest-x, lowest-y point.
  EXPECT_EQ(h[0], V2(0, 0));
  EXPECT_EQ(h[1], V2(1, 0));
  EXPECT_EQ(h[2], V2(1, 1));
  EXPECT_EQ(h[3], V2(0, 1));
  EXPECT_DOUBLE_EQ(polygon_area(h), 1.0);
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(convex_hull(std::vector<V2>{}).empty());
  EXPECT_EQ(convex_hull(std::vector<V2>{V2(1, 2), V2(1, 2)}).size(), 1u);
  const auto line = convex_hull(std::vector<V2>{V2(2, 2), V2(0, 0), V2(1, 1), V2(3, 3)});
  ASSERT_EQ(line.size(), 2u);  // collinear: the two extremes
  EXPECT_EQ(line[0], V2(0, 0));
  EXPECT_EQ(line[1], V2(3, 3));
}

TEST(ConvexHull, RandomPointsAreAllInsideAndHullIsConvex) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<V2> pts(2000);
  for (auto& p : pts) p = V2(u(rng), u(rng));
  const auto h = convex_hull(pts);
  ASSERT_GE(h.size(), 3u);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const V2 a = h[i], b = h[(i + 1) % h.size()], c = h[(i + 2) % h.size()];
    EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0);  // strict left turns
  }
  for (const auto& p : pts)
    for (std::size_t i = 0; i < h.size(); ++i) {
      const V2 a = h[i], b = h[(i + 1) % h.size()];
      EXPECT_GE((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(), 0.0);
    }
}

TEST(Simplify, MergesCollinearAndCloseVertices) {
  // A 1 x 1 square with a collinear midpoint on each edge and a near-duplicate corner.
  const std::vector<V2> p = {V2(0, 0), V2(0.5, 0), V2(1, 0), V2(1, 1e-7), V2(1, 0.5),
                             V2(1, 1), V2(0.5, 1), V2(0, 1), V2(0, 0.5)};
  const auto s = simplify_polygon(p, 1e-6);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], V2(0, 0));
  EXPECT_GT(polygon_area(s), 0.0);  // orientation kept
  // A tolerance below the 1e-7 offset keeps (1, 1e-7)... which is collinear with (1,0)-(1,0.5)
  // anyway; but a real bump 1e-3 off the edge survives a 1e-4 tolerance:
  std::vector<V2> bump = p;
  bump[4] = V2(1.001, 0.5);
  EXPECT_EQ(simplify_polygon(bump, 1e-4).size(), 5u);
  EXPECT_EQ(simplify_polygon(bump, 2e-3).size(), 4u);
}

TEST(Simplify, FineCircleStaysWithinTolerance) {
  // 4000 points on a circle of radius 0.04 m plus +-20 um noise, like a scan contour.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-2e-5, 2e-5);
  std::vector<V2> p;
  for (int i = 0; i < 4000; ++i) {
    const double a = 2 * M_PI * i / 4000, r = 0.04 + noise(rng);
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const double tol = 5e-4;
  const auto s = simplify_polygon(p, tol);
  // A chord of sagitta <= tol spans 2 acos(1 - tol / R) ~ 0.316 rad: about 20 edges; noise adds a
  // few. Fewer than 40 and more than 10 is the claim.
  EXPECT_LT(s.size(), 40u);
  EXPECT_GT(s.size(), 10u);
  // The Douglas-Peucker guarantee: every input vertex within tol of the output.
  double worst = 0.0;
  for (const auto& q : p) worst = std::max(worst, distance_to_polygon(q, s));
  EXPECT_LE(worst, tol);
}

TEST(PlanarOutline, LShapedPrismGivesItsConvexHull) {
  const std::vector<V2> L = {V2(0, 0),       V2(0.02, 0),    V2(0.02, 0.01),
                             V2(0.01, 0.01), V2(0.01, 0.02), V2(0, 0.02)};
  const SliceResult s = slice_mesh(prism_mesh(L, 0.05), 0.025);
  ASSERT_EQ(s.contour_count, 1);
  EXPECT_NEAR(s.contours[0].area_m2, 3e-4, 1e-18);  // the L itself: 3 squares of 1 cm^2
  const auto o = planar_outline(s, 1e-6);
  // Hull of the L: the reflex corner (0.01, 0.01) goes: (0,0) (0.02,0) (0.02,0.01) (0.01,0.02)
  // (0,0.02).
  ASSERT_EQ(o.size(), 5u);
  EXPECT_EQ(o[0], V2(0, 0));
  EXPECT_NEAR(polygon_area(o), 3.5e-4, 1e-18);  // + the triangle of half a square
}

TEST(PointInPolygon, Basic) {
  const std::vector<V2> sq = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  EXPECT_TRUE(point_in_polygon(V2(0.5, 0.5), sq));
  EXPECT_FALSE(point_in_polygon(V2(1.5, 0.5), sq));
  const std::vector<V2> cw(sq.rbegin(), sq.rend());
  EXPECT_TRUE(point_in_polygon(V2(0.5, 0.5), cw));  // orientation does not matter
}

}  // namespace
}  // namespace graspkit::geometry
