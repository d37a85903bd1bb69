// Sphere against prism and mesh, table-driven, against hand-computed distances.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "../../support/sanitizer.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/simulation/contact_geometry.hpp"

namespace graspkit::simulation {
namespace {

// The unit-ish box [0, 0.04] x [0, 0.02] x [0, 0.1] as a prism and as a mesh.
PrismShape box() {
  PrismShape p;
  p.polygon_O_m = {{0, 0}, {0.04, 0}, {0.04, 0.02}, {0, 0.02}};
  p.height_m = 0.1;
  return p;
}
MeshShape box_mesh() {
  MeshShape mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices_O_m.emplace_back(k & 1 ? 0.04 : 0, k & 2 ? 0.02 : 0, k & 4 ? 0.1 : 0);
  }
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

struct Case {
  const char* name;
  Eigen::Vector3d centre;
  double depth;            // expected dr for r = 0.012
  Eigen::Vector3d point;   // expected contact point
  Eigen::Vector3d normal;  // expected outward normal
};

TEST(ContactGeometry, SphereAgainstBoxPrismAndMesh) {
  const double r = 0.012, s = std::sqrt(0.5);
  const Case cases[] = {
      // Centre 0.009 outside the face x = 0.04: dr = 0.012 - 0.009.
      {"face", {0.049, 0.01, 0.03}, 0.003, {0.04, 0.01, 0.03}, {1, 0, 0}},
      // Off the vertical edge (0.04, 0.02) by 0.005 diagonally: dr = 0.007.
      {"edge", {0.04 + 0.005 * s, 0.02 + 0.005 * s, 0.05}, 0.007, {0.04, 0.02, 0.05}, {s, s, 0}},
      // Centre 0.002 inside the face y = 0 (nearest face): dr = r + 0.002.
      {"inside", {0.02, 0.002, 0.05}, 0.014, {0.02, 0.0, 0.05}, {0, -1, 0}},
      // Beyond reach: 0.02 above the top face.
      {"apart", {0.02, 0.01, 0.12}, -0.008, {0.02, 0.01, 0.1}, {0, 0, 1}},
  };
  const MeshShape mesh = box_mesh();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    for (const SurfaceContact& g :
         {sphere_prism(box(), c.centre, r), sphere_mesh(mesh, c.centre, r)}) {
      // 1e-15 m: a few roundings of numbers ~0.05.
      EXPECT_NEAR(g.depth_m, c.depth, 1e-15);
      EXPECT_EQ(g.touching, c.depth > 0);
      EXPECT_LT((g.p_OC - c.point).norm(), 1e-15);
      EXPECT_LT((g.n_out_O - c.normal).norm(), 1e-12);
    }
  }
}

TEST(ContactGeometry, ContactPointIsRMinusDrFromTheCentre) {
  // The paper's contact point (Sec. 2): the disc centre, r - dr from the fingertip centre.
  const double r = 0.012;
  const Eigen::Vector3d centre(0.043, 0.025, 0.07);  // off the top corner edge region
  const SurfaceContact g = sphere_prism(box(), centre, r);
  ASSERT_TRUE(g.touching);
  EXPECT_NEAR((centre - g.p_OC).norm(), r - g.depth_m, 1e-15);
  EXPECT_LT((centre - g.p_OC - (r - g.depth_m) * g.n_out_O).norm(), 1e-15);
}

}  // namespace
}  // namespace graspkit::simulation

namespace graspkit::simulation {
namespace {

// Regression (compare_spatial rejected 45 of 100 random spatial grasps): a point on the surface,
// rounded to either side of it, got its normal from the rounding noise (any direction) or, on a
// cap, from the nearest side. The face it lies on gives the normal.
TEST(ContactGeometry, APointOnAFaceGetsThatFacesNormal) {
  PrismShape p;
  p.polygon_O_m = {{-0.02, -0.01}, {0.02, -0.01}, {0.02, 0.01}, {-0.02, 0.01}};
  p.height_m = 0.05;
  const struct {
    Eigen::Vector3d at, n_out;
  } cases[] = {
      {{0.003, 0.01 + 1e-18, 0.02}, Eigen::Vector3d::UnitY()},  // just outside the +y side
      {{0.003, 0.01 - 1e-18, 0.02}, Eigen::Vector3d::UnitY()},  // just inside it
      {{0.02 + 2e-18, 0.004, 0.03}, Eigen::Vector3d::UnitX()},  // the +x side
      {{0.001, -0.002, 0.05}, Eigen::Vector3d::UnitZ()},        // on the top cap
      {{0.001, -0.002, 0.0}, -Eigen::Vector3d::UnitZ()},        // on the bottom cap
      {{-0.019, 0.0099, 0.05}, Eigen::Vector3d::UnitZ()},       // top, 0.1 mm from a side
  };
  for (const auto& c : cases) {
    const SurfaceContact s = sphere_prism(p, c.at, 0.0);
    EXPECT_LT((s.n_out_O - c.n_out).norm(), 1e-12)
        << c.at.transpose() << ": " << s.n_out_O.transpose();
    EXPECT_LT((s.p_OC - c.at).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace graspkit::simulation

// The contact through the bounding-box hierarchy (MeshNearest) against the loop over every
// triangle, on random centres around the shipped rounded box and, when the folder is there, a
// 16 384-triangle YCB scan: the same triangle, point, normal and depth (1e-12 m; the two share
// the arithmetic, so they agree bitwise in practice).
namespace graspkit::simulation {
namespace {

void expect_tree_equals_loop(const MeshShape& mesh, int points) {
  ASSERT_FALSE(mesh.triangles.empty());
  const MeshNearest tree(mesh);
  Eigen::Vector3d lo = mesh.vertices_O_m[0], hi = lo;
  for (const auto& v : mesh.vertices_O_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Centres from inside the object to 20 mm outside its box, and a hint carried along as the
  // simulation does (it must not change the answer).
  lo.array() -= 0.02;
  hi.array() += 0.02;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::int32_t hint = -1;
  for (int k = 0; k < points; ++k) {
    const Eigen::Vector3d c = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const MeshNearestPoint a = tree.nearest(c, &hint), b = mesh_nearest_brute_force(mesh, c);
    ASSERT_EQ(a.triangle, b.triangle) << c.transpose();
    ASSERT_EQ(a.squared_distance, b.squared_distance);
    const SurfaceContact s = sphere_mesh(tree, c, 0.012), t = sphere_mesh(mesh, c, 0.012);
    ASSERT_EQ(s.touching, t.touching);
    ASSERT_NEAR(s.depth_m, t.depth_m, 1e-12);
    ASSERT_LT((s.p_OC - t.p_OC).norm(), 1e-12);
    ASSERT_LT((s.n_out_O - t.n_out_O).norm(), 1e-12);
  }
}

MeshShape mesh_shape_of(const std::filesystem::path& file) {
  const geometry::MeshLoadResult r = geometry::load_mesh(file);
  EXPECT_TRUE(r.ok) << r.message;
  MeshShape m;
  m.vertices_O_m = r.mesh.vertices_m;
  m.triangles = r.mesh.triangles;
  return m;
}

TEST(ContactGeometry, MeshTreeGivesTheLoopsAnswerOnTheRoundedBox) {
  expect_tree_equals_loop(
      mesh_shape_of(std::filesystem::path(GRASPKIT_SOURCE_DIR) / "configs/objects/rounded_box.stl"),
      test::kSanitized ? 300 : 2000);
}

TEST(ContactGeometry, MeshTreeGivesTheLoopsAnswerOnAYcbScan) {
  const std::filesystem::path file =
      std::filesystem::path(GRASPKIT_OBJECTS_DIR) / "mustard_bottle.stl";
  if (!std::filesystem::is_regular_file(file)) GTEST_SKIP() << "YCB scan not found: " << file;
  // Each loop query is 16k triangle tests; 100 points (30 under ASan) keep it near 0.1 s.
  expect_tree_equals_loop(mesh_shape_of(file), test::kSanitized ? 30 : 100);
}

TEST(ContactGeometry, MeshTreeOfNoTrianglesFindsNothing) {
  const MeshNearest tree{MeshShape{}};
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.nearest(Eigen::Vector3d::Zero()).triangle, -1);
  EXPECT_FALSE(sphere_mesh(tree, Eigen::Vector3d::Zero(), 0.012).touching);
}

}  // namespace
}  // namespace graspkit::simulation
