// slice_mesh on generated meshes with analytic cross-sections.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"

namespace graspkit::geometry {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

std::vector<V2> regular_polygon(int n, double radius, double phase = 0.0) {
  std::vector<V2> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

// Area of the regular n-gon inscribed in a circle of radius r: (n/2) r^2 sin(2 pi / n).
double inscribed_area(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * M_PI / n); }

// A tube (annulus prism): outer radius R, inner r, n segments, z in [0, h]; outward oriented
// (the inner wall faces the axis).
TriangleMesh tube(int n, double R, double r, double h, double z0 = 0.0) {
  TriangleMesh m;
  const auto outer = regular_polygon(n, R), inner = regular_polygon(n, r);
  // 0: outer bottom, n: outer top, 2n: inner bottom, 3n: inner top
  for (const auto& p : outer) m.vertices_m.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : outer) m.vertices_m.emplace_back(p.x(), p.y(), z0 + h);
  for (const auto& p : inner) m.vertices_m.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : inner) m.vertices_m.emplace_back(p.x(), p.y(), z0 + h);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const int ob = 0, ot = n, ib = 2 * n, it = 3 * n;
    m.triangles.push_back({ob + i, ob + j, ot + j});  // outer wall, normal away from the axis
    m.triangles.push_back({ob + i, ot + j, ot + i});
    m.triangles.push_back({ib + j, ib + i, it + i});  // inner wall, normal towards the axis
    m.triangles.push_back({ib + j, it + i, it + j});
    m.triangles.push_back({ot + i, ot + j, it + j});  // top ring, normal +z
    m.triangles.push_back({ot + i, it + j, it + i});
    m.triangles.push_back({ob + j, ob + i, ib + i});  // bottom ring, normal -z
    m.triangles.push_back({ob + j, ib + i, ib + j});
  }
  return m;
}

TriangleMesh append(TriangleMesh a, const TriangleMesh& b) {
  const int off = static_cast<int>(a.vertices_m.size());
  a.vertices_m.insert(a.vertices_m.end(), b.vertices_m.begin(), b.vertices_m.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return a;
}

TEST(Slice, CubeGivesTheSquare) {
  const double a = 0.05;
  const std::vector<V2> sq = {V2(0, 0), V2(a, 0), V2(a, a), V2(0, a)};
  const SliceResult s = slice_mesh(prism_mesh(sq, a), 0.3 * a);
  ASSERT_EQ(s.contour_count, 1);
  EXPECT_EQ(s.hole_count, 0);
  EXPECT_EQ(s.open_chain_count, 0);
  // Interpolated points on vertical edges are exact; the square's area a^2 = 2.5e-3 m^2 up to
  // rounding of the 8 points' coordinates (~1e-18 m) times the perimeter.
  EXPECT_NEAR(s.contours[0].area_m2, a * a, 1e-17);
  EXPECT_FALSE(s.contours[0].is_hole);
  const auto simple = simplify_polygon(s.contours[0].points_m, 1e-12);
  EXPECT_EQ(simple.size(), 4u);
}

TEST(Slice, CylinderApproachesTheCircleWithinTheChordBound) {
  const double R = 0.03;
  for (int n : {16, 64, 256}) {
    const SliceResult s = slice_mesh(prism_mesh(regular_polygon(n, R), 0.1), 0.0371);
    ASSERT_EQ(s.contour_count, 1) << n;
    const Contour& c = s.contours[0];
    // The slice of a prism is its polygon: the inscribed n-gon, exactly up to rounding.
    EXPECT_NEAR(c.area_m2, inscribed_area(n, R), 1e-15) << n;
    // Against the circle: the n chords cut off pi R^2 - (n/2) R^2 sin(2 pi/n)
    // <= pi R^2 (2 pi / n)^2 / 6 (from sin x >= x - x^3/6); and the deficit is positive.
    const double deficit = M_PI * R * R - c.area_m2;
    const double bound = M_PI * R * R * std::pow(2.0 * M_PI / n, 2) / 6.0;
    EXPECT_GT(deficit, 0.0) << n;
    EXPECT_LE(deficit, bound) << n;
    // Every vertex lies on the circle (the side diagonals add chord points inside it).
    for (const auto& p : c.points_m) EXPECT_LE(p.norm(), R * (1 + 1e-15)) << n;
  }
}

TEST(Slice, PrismCutAtItsTopAndBaseLayers) {
  const std::vector<V2> poly = {V2(-0.0137, 0.0193), V2(-0.0137, -0.0257),
                                V2(0.00227415046091570, -0.0266091298323270),
                                V2(0.0293108655353287, -0.00267676388528312), V2(0.0283, 0.0193)};
  const TriangleMesh m = prism_mesh(poly, 0.1);
  // z = height: the vertices on the plane count as above, the cut is the limit from below: the
  // top polygon itself, with the on-plane vertices taken exactly.
  const SliceResult top = slice_mesh(m, 0.1);
  ASSERT_EQ(top.contour_count, 1);
  EXPECT_EQ(top.open_chain_count, 0);
  const auto simple = simplify_polygon(top.contours[0].points_m, 1e-12);
  ASSERT_EQ(simple.size(), 5u);
  for (const auto& p : simple) {
    bool found = false;
    for (const auto& q : poly) found = found || p == q;  // bit-exact: the vertices themselves
    EXPECT_TRUE(found) << p.transpose();
  }
  // z = 0 (the base): nothing lies below the plane: documented empty result.
  const SliceResult base = slice_mesh(m, 0.0);
  EXPECT_EQ(base.contour_count, 0);
  EXPECT_EQ(base.crossed_triangles, 0);
  EXPECT_EQ(base.largest_outer, -1);
  EXPECT_EQ(base.largest_outer_contour(), nullptr);
  // Outside the mesh: empty.
  EXPECT_EQ(slice_mesh(m, 0.2).contour_count, 0);
  EXPECT_EQ(slice_mesh(m, -0.1).contour_count, 0);
  // Just above the base: the polygon.
  EXPECT_EQ(slice_mesh(m, 1e-12).contour_count, 1);
}

// The unit cube (side a) standing on its corner: the diagonal (1,1,1) turned onto +z.
TriangleMesh cube_on_corner(double a) {
  const std::vector<V2> sq = {V2(0, 0), V2(a, 0), V2(a, a), V2(0, a)};
  TriangleMesh m = prism_mesh(sq, a);
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(V3(1, 1, 1), V3::UnitZ());
  for (auto& p : m.vertices_m) p = q * p;
  return m;
}

TEST(Slice, TiltedCubeThroughAVertexLayer) {
  const double a = 0.04;
  const TriangleMesh m = cube_on_corner(a);
  // Vertex heights: 0 (origin), a/sqrt3 (x3), 2a/sqrt3 (x3), a sqrt3. Vertex 1 = (a, 0, 0) is one
  // of the three at a/sqrt3; cut exactly at its computed z.
  const double z1 = m.vertices_m[1].z();
  EXPECT_NEAR(z1, a / std::sqrt(3.0), 1e-17);
  const SliceResult s = slice_mesh(m, z1);
  ASSERT_EQ(s.contour_count, 1);
  EXPECT_EQ(s.open_chain_count, 0);
  // Through the three neighbours of the lowest corner: an equilateral triangle of side a sqrt2,
  // area (sqrt3/4)(2 a^2) = (sqrt3/2) a^2. The other two vertices of the layer may sit an ulp
  // off the plane (rotation rounding), which moves the corners by ~1e-17 m: 1e-15 relative.
  EXPECT_NEAR(s.contours[0].area_m2, std::sqrt(3.0) / 2.0 * a * a, 1e-15 * a * a);
  const auto tri = simplify_polygon(s.contours[0].points_m, 1e-12);
  EXPECT_EQ(tri.size(), 3u);
  // Mid-height: the regular hexagon of side a/sqrt2, area (3 sqrt3/2)(a^2/2).
  const SliceResult mid = slice_mesh(m, 0.5 * std::sqrt(3.0) * a);
  ASSERT_EQ(mid.contour_count, 1);
  EXPECT_NEAR(mid.contours[0].area_m2, 0.75 * std::sqrt(3.0) * a * a, 1e-14 * a * a);
  // At the highest vertex: the cut shrinks to a point (limit from below): no contour, counted.
  double zmax = -1.0, zmin = 1.0;
  for (const auto& p : m.vertices_m) {
    zmax = std::max(zmax, p.z());
    zmin = std::min(zmin, p.z());
  }
  const SliceResult top = slice_mesh(m, zmax);
  EXPECT_EQ(top.contour_count, 0);
  EXPECT_EQ(top.degenerate_contours, 1);
  EXPECT_EQ(top.open_chain_count, 0);
  // At the lowest vertex: nothing below the plane.
  const SliceResult bottom = slice_mesh(m, zmin);
  EXPECT_EQ(bottom.contour_count, 0);
  EXPECT_EQ(bottom.degenerate_contours, 0);
}

TEST(Slice, TubeGivesAnOuterContourAndAHole) {
  const int n = 48;
  const double R = 0.04, r = 0.03;
  const TriangleMesh m = tube(n, R, r, 0.1);
  const MeshReport rep = check_mesh(m);
  ASSERT_TRUE(rep.consistently_oriented);
  ASSERT_NEAR(rep.volume_m3, (inscribed_area(n, R) - inscribed_area(n, r)) * 0.1, 1e-15);
  const SliceResult s = slice_mesh(m, 0.05);
  ASSERT_EQ(s.contour_count, 2);
  EXPECT_EQ(s.hole_count, 1);
  ASSERT_GE(s.largest_outer, 0);
  const Contour& outer = *s.largest_outer_contour();
  EXPECT_FALSE(outer.is_hole);
  EXPECT_NEAR(outer.area_m2, inscribed_area(n, R), 1e-15);  // counter-clockwise: positive
  const Contour& hole = s.contours[1 - s.largest_outer];
  EXPECT_TRUE(hole.is_hole);
  EXPECT_EQ(hole.depth, 1);
  EXPECT_NEAR(hole.area_m2, -inscribed_area(n, r), 1e-15);  // clockwise: negative
  EXPECT_LT(polygon_area(hole.points_m), 0.0);
}

TEST(Slice, ClassificationIsByNestingNotByWinding) {
  // Two concentric tubes, the whole mesh turned inside out: the 4 contours alternate
  // outer/hole/outer/hole from the outside in, still counter-clockwise for outer.
  TriangleMesh m = append(tube(32, 0.05, 0.04, 0.1), tube(32, 0.03, 0.02, 0.1));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const SliceResult s = slice_mesh(m, 0.05);
  ASSERT_EQ(s.contour_count, 4);
  EXPECT_EQ(s.hole_count, 2);
  for (const auto& c : s.contours) {
    EXPECT_EQ(c.is_hole, c.depth % 2 == 1);
    EXPECT_EQ(c.area_m2 > 0.0, !c.is_hole);
    const double rmax = c.points_m[0].norm();
    // depth 0 -> R 0.05, 1 -> 0.04, 2 -> 0.03, 3 -> 0.02 (vertex radii, the first point is a
    // vertex or a chord point: compare with 1 mm slack, the rings are 10 mm apart).
    EXPECT_NEAR(rmax, 0.05 - 0.01 * c.depth, 1e-3);
  }
  EXPECT_NEAR(s.largest_outer_contour()->area_m2, inscribed_area(32, 0.05), 1e-15);
}

TEST(Slice, OpenMeshGivesAnOpenChain) {
  const std::vector<V2> sq = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  TriangleMesh m = prism_mesh(sq, 1.0);
  // Remove the side face y = 0 (both triangles have all vertices at y = 0).
  std::erase_if(m.triangles, [&](const std::array<int, 3>& t) {
    return m.vertices_m[t[0]].y() == 0.0 && m.vertices_m[t[1]].y() == 0.0 &&
           m.vertices_m[t[2]].y() == 0.0;
  });
  ASSERT_EQ(m.triangles.size(), 10u);
  const SliceResult s = slice_mesh(m, 0.5);
  EXPECT_EQ(s.contour_count, 0);
  ASSERT_EQ(s.open_chain_count, 1);
  // Three walls from (1,0) round to (0,0) (or back): 4 vertical edges + 3 diagonals = 7 points.
  EXPECT_EQ(s.open_chains[0].size(), 7u);
  EXPECT_TRUE(planar_outline(s, 1e-6).empty());
}

TEST(Slice, SkipsTrianglesWithRepeatedIndices) {
  const std::vector<V2> sq = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  TriangleMesh m = prism_mesh(sq, 1.0);
  // Two zero-area triangles along a vertical edge (like the mug scan's welded duplicates).
  m.triangles.push_back({0, 0, 4});
  m.triangles.push_back({4, 0, 0});
  const SliceResult s = slice_mesh(m, 0.5);
  EXPECT_EQ(s.contour_count, 1);
  EXPECT_EQ(s.open_chain_count, 0);
  EXPECT_NEAR(s.contours[0].area_m2, 1.0, 1e-15);
}

TEST(Slice, TenThousandTriangleCylinderTiming) {
  // 2500 sides: 2 x 2500 side triangles + 2 x 2498 cap triangles = 9996 triangles.
  const TriangleMesh m = prism_mesh(regular_polygon(2500, 0.04), 0.1);
  ASSERT_EQ(m.triangles.size(), 9996u);
  const int reps = 200;
  const auto t0 = std::chrono::steady_clock::now();
  int contours = 0;
  for (int i = 0; i < reps; ++i) contours += slice_mesh(m, 0.01 + 0.0004 * i).contour_count;
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      reps;
  EXPECT_EQ(contours, reps);
  std::printf("[ timing   ] slice_mesh, 9996 triangles, 5000 crossed: %.1f us per slice\n", us);
}

}  // namespace
}  // namespace graspkit::geometry
