// check_mesh: topology counts, volume and orientation on meshes whose answers are known by hand.
#include <gtest/gtest.h>

#include <algorithm>

#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

TriangleMesh cube(double a) {
  const std::vector<V2> sq = {V2(0, 0), V2(a, 0), V2(a, a), V2(0, a)};
  return prism_mesh(sq, a);
}

TEST(MeshCheck, Cube) {
  const MeshReport r = check_mesh(cube(0.05));
  EXPECT_EQ(r.vertex_count, 8);
  EXPECT_EQ(r.triangle_count, 12);
  EXPECT_EQ(r.edge_count, 18);  // 8 - 18 + 12 = 2
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.inconsistent_edges, 0);
  EXPECT_EQ(r.degenerate_triangles, 0);
  EXPECT_TRUE(r.watertight);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_TRUE(r.outward);
  // 0.05^3 = 1.25e-4 m^3; 6 faces of 2.5e-3 m^2. Sums of a dozen products: 1e-18 is ~1e-14 rel.
  EXPECT_NEAR(r.volume_m3, 1.25e-4, 1e-18);
  EXPECT_NEAR(r.surface_area_m2, 1.5e-2, 1e-16);
  EXPECT_EQ(r.bbox_min_m, V3::Zero());
  EXPECT_EQ(r.bbox_max_m, V3::Constant(0.05));
  EXPECT_NE(describe(r).find("watertight"), std::string::npos) << describe(r);
}

TEST(MeshCheck, ClockwisePolygonIsReversedSoThePrismIsOutward) {
  const std::vector<V2> cw = {V2(0, 0), V2(0, 1), V2(1, 1), V2(1, 0)};
  const MeshReport r = check_mesh(prism_mesh(cw, 2.0));
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_NEAR(r.volume_m3, 2.0, 1e-14);
}

TEST(MeshCheck, NonConvexPrism) {
  // An L shape (area 3 unit squares): ear clipping must not put a cap triangle outside it.
  const std::vector<V2> L = {V2(0, 0), V2(2, 0), V2(2, 1), V2(1, 1), V2(1, 2), V2(0, 2)};
  const TriangleMesh m = prism_mesh(L, 1.0);
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_NEAR(r.volume_m3, 3.0, 1e-14);
  // Total cap area equals the polygon area only when no cap triangle overlaps another or lies
  // outside: surface = 2 * 3 (caps) + perimeter 8 * height 1.
  EXPECT_NEAR(r.surface_area_m2, 14.0, 1e-13);
}

TEST(MeshCheck, InvertedCubeHasNegativeVolume) {
  TriangleMesh m = cube(1.0);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.watertight);
  EXPECT_TRUE(r.consistently_oriented);  // consistently, but inward
  EXPECT_FALSE(r.outward);
  EXPECT_NEAR(r.volume_m3, -1.0, 1e-14);
}

TEST(MeshCheck, OneFlippedTriangleIsInconsistent) {
  TriangleMesh m = cube(1.0);
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.watertight);
  EXPECT_EQ(r.inconsistent_edges, 3);  // its three edges now run the same way as a neighbour's
  EXPECT_FALSE(r.consistently_oriented);
}

TEST(MeshCheck, OpenBoxReportsBoundaryEdges) {
  TriangleMesh m = cube(1.0);
  // Drop the top cap (the two triangles with all vertices at z = 1).
  std::erase_if(m.triangles, [&](const std::array<int, 3>& t) {
    return m.vertices_m[t[0]].z() == 1.0 && m.vertices_m[t[1]].z() == 1.0 &&
           m.vertices_m[t[2]].z() == 1.0;
  });
  ASSERT_EQ(m.triangles.size(), 10u);
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.boundary_edges, 4);  // the rim of the missing face
  EXPECT_FALSE(r.watertight);
  EXPECT_FALSE(r.consistently_oriented);
  EXPECT_NE(describe(r).find("open"), std::string::npos);
}

TEST(MeshCheck, DegenerateAndNonManifold) {
  TriangleMesh m;
  m.vertices_m = {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, -1, 0),
                  V3(0, 0, 1), V3(2, 0, 0), V3(7, 7, 7)};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4},  // edge 0-1 used 3 times
                 {0, 1, 5},                        // collinear: zero area -> 4 uses of 0-1
                 {2, 2, 4},                        // repeated index
                 {0, 1, 9}};                       // index out of range
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.invalid_triangles, 1);
  EXPECT_EQ(r.degenerate_triangles, 2);
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.unused_vertices, 1);  // vertex 6
  EXPECT_FALSE(r.watertight);
}

TEST(MeshCheck, DegenerateToleranceIsRelative) {
  // Height h over the longest edge (length 1): degenerate iff h <= 1e-10 (kDegenerateRelTol).
  TriangleMesh m;
  m.vertices_m = {V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 0.5e-10, 0), V3(0.5, 2e-10, 0)};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};
  EXPECT_EQ(check_mesh(m).degenerate_triangles, 1);
  // The same shape scaled to 1 um is judged the same way.
  for (auto& p : m.vertices_m) p *= 1e-6;
  EXPECT_EQ(check_mesh(m).degenerate_triangles, 1);
}

TEST(MeshCheck, WeldExact) {
  TriangleMesh m;
  m.vertices_m = {V3(0, 0, 0),    V3(1, 0, 0),      V3(0, 1, 0), V3(1, 0, 0),
                  V3(-0.0, 0, 0), V3(1, 1e-300, 0), V3(5, 5, 5)};
  m.triangles = {{0, 1, 2}, {4, 3, 5}};
  const TriangleMesh w = weld_exact(m);
  // 0 and 4 (-0 == +0) weld, 1 and 3 weld, 5 differs by 1e-300 (exact: kept), 6 is unused.
  ASSERT_EQ(w.vertices_m.size(), 4u);
  EXPECT_EQ(w.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(w.triangles[1], (std::array<int, 3>{0, 1, 3}));
}

TEST(MeshCheck, CleanMeshDropsLinesAndFins) {
  TriangleMesh m = cube(1.0);
  const std::size_t n = m.triangles.size();
  // A fin on (0, 1, 6) both ways, a line (2, 2, 5), an out-of-range index: all go; the report of
  // the dirty mesh shows them as non-manifold edges / degenerate / invalid.
  m.triangles.push_back({0, 1, 6});
  m.triangles.push_back({1, 0, 6});
  m.triangles.push_back({2, 2, 5});
  m.triangles.push_back({0, 1, 42});
  const MeshReport dirty = check_mesh(m);
  // 0-1 (a cube edge) and 1-6 (the diagonal of the face x = 1) each get 2 more uses; 0-6 (a
  // space diagonal) only the fin's 2.
  EXPECT_EQ(dirty.non_manifold_edges, 2);
  EXPECT_EQ(dirty.degenerate_triangles, 1);
  EXPECT_EQ(dirty.invalid_triangles, 1);
  EXPECT_FALSE(dirty.consistently_oriented);
  CleanStats st;
  std::vector<int> kept;
  const TriangleMesh c = clean_mesh(m, &st, &kept);
  EXPECT_EQ(st.fin_pairs, 1);
  EXPECT_EQ(st.repeated_index, 1);
  EXPECT_EQ(st.invalid_index, 1);
  ASSERT_EQ(c.triangles.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(kept[i], static_cast<int>(i));
  EXPECT_TRUE(check_mesh(c).consistently_oriented);
  // Two copies of the same orientation are not a fin: kept (a real non-manifold defect).
  TriangleMesh d = cube(1.0);
  d.triangles.push_back(d.triangles[0]);
  EXPECT_EQ(clean_mesh(d).triangles.size(), n + 1);
}

TEST(MeshCheck, PrismRejectsBadInput) {
  const std::vector<V2> tri = {V2(0, 0), V2(1, 0), V2(0, 1)};
  EXPECT_TRUE(prism_mesh(tri, 0.0).triangles.empty());
  EXPECT_TRUE(prism_mesh(std::span<const V2>(tri.data(), 2), 1.0).triangles.empty());
  const std::vector<V2> flat = {V2(0, 0), V2(1, 0), V2(2, 0)};
  EXPECT_TRUE(prism_mesh(flat, 1.0).triangles.empty());
  EXPECT_EQ(prism_mesh(tri, 1.0).triangles.size(), 8u);
}

}  // namespace
}  // namespace graspkit::geometry
