// SphereReach (geometry/sphere_reach.hpp) against independent answers: brute force over every
// triangle with a different point-triangle distance (projection onto the plane, else the nearest
// edge), the convex prism's closed-form distance, and FCL's nearest triangle with pseudo-normal
// signs (CollisionObject) on the YCB scans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include "../../support/sanitizer.hpp"
#include "graspkit/geometry/collision.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/sphere_reach.hpp"

namespace graspkit::geometry {
namespace {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;

double segment_distance(const V3& p, const V3& a, const V3& b) {
  const V3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// Nearest point of a triangle: the plane's foot when it lies inside (all three edge tests by
// barycentric signs), else the nearest of the three edges.
double triangle_distance(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 n = (b - a).cross(c - a).normalized();
  const V3 q = p - n.dot(p - a) * n;
  const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
                      n.dot((a - c).cross(q - c)) >= 0;
  if (inside) return std::abs(n.dot(p - a));
  return std::min(
      {segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

double brute_force_distance(const TriangleMesh& m, const V3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    best = std::min(
        best, triangle_distance(p, m.vertices_m[t[0]], m.vertices_m[t[1]], m.vertices_m[t[2]]));
  }
  return best;
}

// The paper's pentagon (mm in the paper; m here), extruded 40 mm.
std::vector<V2> pentagon() {
  return {{0.0120, -0.0180},
          {0.0283, 0.0193},
          {0.00172, 0.0193},
          {-0.0137, 0.0100},
          {-0.0137, -0.0180}};
}

// Distance from p to the convex prism (polygon x [0, h]) as a solid: 0 inside.
double prism_solid_distance(const std::vector<V2>& poly, double h, const V3& p) {
  const V2 y(p.x(), p.y());
  double d2 = 0.0;
  bool outside = false;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const V2 a = poly[i], b = poly[(i + 1) % poly.size()], d = b - a;
    if (d.x() * (y - a).y() - d.y() * (y - a).x() < 0) outside = true;
    const double t = std::clamp((y - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (y - (a + t * d)).norm());
  }
  if (outside) d2 += best * best;
  const double dz = std::max({0.0, -p.z(), p.z() - h});
  return std::sqrt(d2 + dz * dz);
}

TEST(SphereReach, PrismMatchesBruteForceAndTheClosedForm) {
  const std::vector<V2> poly = pentagon();
  const double h = 0.04;
  const TriangleMesh mesh = prism_mesh(poly, h);
  const SphereReach reach(mesh);
  ASSERT_EQ(reach.triangle_count(), mesh.triangles.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-0.04, 0.045), z(-0.02, 0.06), r(0.001, 0.02);
  int inside = 0, kept = 0;
  for (int k = 0; k < 4000; ++k) {
    const V3 p(x(rng), x(rng), z(rng));
    const double radius = r(rng);
    const double surface = brute_force_distance(mesh, p);
    const double solid = prism_solid_distance(poly, h, p);
    // Inside the solid: the surface distance is positive but the solid distance 0.
    EXPECT_EQ(reach.inside(p), solid == 0.0) << p.transpose();
    EXPECT_EQ(reach.surface_within(p, radius), surface < radius) << p.transpose();
    EXPECT_EQ(reach.reaches(p, radius), solid < radius) << p.transpose();
    if (solid > 0.0) {
      EXPECT_NEAR(surface, solid, 1e-12);
    }
    inside += solid == 0.0;
    kept += solid < radius;
  }
  // Both answers occur often enough to be tested.
  EXPECT_GT(inside, 200);
  EXPECT_GT(kept, 800);
  EXPECT_LT(kept, 3500);
}

// A hint never changes the answer, right or wrong.
TEST(SphereReach, HintDoesNotChangeTheAnswer) {
  const TriangleMesh mesh = prism_mesh(pentagon(), 0.04);
  const SphereReach reach(mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.04, 0.045), z(-0.02, 0.06), r(0.001, 0.02);
  std::uniform_int_distribution<int> tri(0, static_cast<int>(mesh.triangles.size()) - 1);
  for (int k = 0; k < 2000; ++k) {
    const V3 p(x(rng), x(rng), z(rng));
    const double radius = r(rng);
    std::int32_t hint = tri(rng);
    EXPECT_EQ(reach.reaches(p, radius, &hint), reach.reaches(p, radius));
  }
}

// A real scan: against brute force for the surface and FCL's signed distance (pseudo-normals, an
// independent inside test) for the solid, at points near the surface where fingertips are.
TEST(SphereReach, YcbScansMatchBruteForceAndFcl) {
  const std::filesystem::path dir = GRASPKIT_OBJECTS_DIR;
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "object meshes not found: " << dir;
  // Under ASan the banana only: loading and FCL's build dominate there, not the checks.
  const std::vector<const char*> files = test::kSanitized
                                             ? std::vector<const char*>{"banana.ply"}
                                             : std::vector<const char*>{"banana.ply", "mug.obj"};
  for (const char* file : files) {
    const MeshLoadResult loaded = load_mesh(dir / file);
    ASSERT_TRUE(loaded.ok) << loaded.message;
    const TriangleMesh mesh = clean_mesh(loaded.mesh);
    const SphereReach reach(mesh);
    const CollisionObject fcl(loaded.mesh);
    ASSERT_TRUE(fcl.closed()) << file;
    const MeshReport report = check_mesh(mesh);
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::size_t> vertex(0, mesh.vertices_m.size() - 1);
    std::uniform_real_distribution<double> offset(-0.015, 0.015), r(0.002, 0.015);
    int inside = 0, kept = 0;
    const int n = test::kSanitized ? 80 : 250;  // brute force: n x 16384 triangles
    for (int k = 0; k < n; ++k) {
      const V3 p = mesh.vertices_m[vertex(rng)] + V3(offset(rng), offset(rng), offset(rng));
      const double radius = r(rng);
      const double surface = brute_force_distance(mesh, p);
      const ShapeDistance sd = fcl.distance_sphere(p, 0.0);
      ASSERT_TRUE(sd.ok);
      EXPECT_EQ(reach.surface_within(p, radius), surface < radius) << file << " " << k;
      EXPECT_EQ(reach.inside(p), sd.signed_distance_m < 0.0) << file << " " << k;
      EXPECT_EQ(reach.reaches(p, radius), sd.signed_distance_m < radius) << file << " " << k;
      inside += sd.signed_distance_m < 0.0;
      kept += sd.signed_distance_m < radius;
    }
    EXPECT_GT(inside, n / 10) << file;
    EXPECT_GT(kept, n / 4) << file;
    EXPECT_LT(kept, n) << file;
    EXPECT_TRUE(report.watertight) << file;
  }
}

TEST(SphereReach, EmptyMeshReachesNothing) {
  const SphereReach reach(TriangleMesh{});
  EXPECT_TRUE(reach.empty());
  EXPECT_FALSE(reach.reaches(V3::Zero(), 1.0));
}

}  // namespace
}  // namespace graspkit::geometry
