// geometry/surface_sampling.hpp: area-weighted samples (a chi-square test against the triangle
// areas), inward normals for either orientation, determinism, and the patch query against a
// brute-force loop over all triangles.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/surface_sampling.hpp"

namespace graspkit::geometry {
namespace {

using V3 = Eigen::Vector3d;

// A 10 x 20 x 30 mm box: 12 triangles of three different areas (the caps' halves 100 mm^2, the
// x sides' 300 mm^2, the y sides' 150 mm^2).
TriangleMesh box() {
  const std::vector<Eigen::Vector2d> rect = {{0, 0}, {0.010, 0}, {0.010, 0.020}, {0, 0.020}};
  return prism_mesh(rect, 0.030);
}

TEST(SurfaceSampling, DrawsTrianglesInProportionToTheirArea) {
  const TriangleMesh mesh = box();
  const SurfaceSampler sampler(mesh);
  ASSERT_EQ(sampler.triangle_count(), 12u);
  // 2 (100 + 300 + 150) mm^2 = 1100 mm^2 = 2 (10 x 20 + 10 x 30 + 20 x 30) mm^2.
  EXPECT_NEAR(sampler.area_m2(), 2.2e-3, 1e-15);
  constexpr int kDraws = 60000;
  std::vector<int> count(mesh.triangles.size(), 0);
  std::mt19937_64 rng(7);
  for (int d = 0; d < kDraws; ++d) ++count[static_cast<std::size_t>(sampler.sample(rng).triangle)];
  double chi2 = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double expected = kDraws * sampler.triangle_area_m2(t) / sampler.area_m2();
    chi2 += (count[t] - expected) * (count[t] - expected) / expected;
  }
  // 11 degrees of freedom: P(chi2 > 31.26) = 0.001 for area-proportional draws. A draw
  // proportional to triangle count instead (5455 each) would give chi2 ~ 8000.
  EXPECT_LT(chi2, 31.26);
}

TEST(SurfaceSampling, PointsLieOnTheirTriangleUniformly) {
  const TriangleMesh mesh = box();
  const SurfaceSampler sampler(mesh);
  std::mt19937_64 rng(3);
  // Uniform in a triangle: the mean of the points is its centroid. A coordinate of a uniform
  // point in a triangle whose longest side is L has a standard deviation below L / sqrt(12);
  // the tolerance is 4.5 of those for the mean of n draws (L = 36 mm, the sides' diagonal).
  std::vector<V3> sum(mesh.triangles.size(), V3::Zero());
  std::vector<int> n(mesh.triangles.size(), 0);
  for (int d = 0; d < 240000; ++d) {
    const SurfacePoint s = sampler.sample(rng);
    const auto& tri = mesh.triangles[static_cast<std::size_t>(s.triangle)];
    const V3 &a = mesh.vertices_m[tri[0]], &b = mesh.vertices_m[tri[1]],
             &c = mesh.vertices_m[tri[2]];
    ASSERT_LT(squared_distance_point_triangle(s.p_O, a, b, c), 1e-24);
    sum[static_cast<std::size_t>(s.triangle)] += s.p_O;
    ++n[static_cast<std::size_t>(s.triangle)];
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const V3 centroid =
        (mesh.vertices_m[tri[0]] + mesh.vertices_m[tri[1]] + mesh.vertices_m[tri[2]]) / 3.0;
    ASSERT_GT(n[t], 10000);
    EXPECT_LT((sum[t] / n[t] - centroid).norm(), 4.5 * 0.036 / std::sqrt(12.0 * n[t])) << t;
  }
}

TEST(SurfaceSampling, NormalsPointIntoTheSolidForEitherOrientation) {
  TriangleMesh mesh = box();
  const V3 centre(0.005, 0.010, 0.015);
  for (int flip = 0; flip < 2; ++flip) {
    if (flip) {
      for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    }
    const SurfaceSampler sampler(mesh);
    EXPECT_EQ(sampler.outward_oriented(), flip == 0);
    std::mt19937_64 rng(11);
    for (int d = 0; d < 2000; ++d) {
      const SurfacePoint s = sampler.sample(rng);
      EXPECT_NEAR(s.n_in_O.norm(), 1.0, 1e-12);
      // On a box a face's inward normal is the unit axis towards the centre.
      EXPECT_GT(s.n_in_O.dot(centre - s.p_O), 0.0);
      EXPECT_NEAR(s.n_in_O.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    }
  }
}

TEST(SurfaceSampling, ASeedGivesTheSamePoints) {
  const SurfaceSampler sampler(box());
  std::mt19937_64 a(5), b(5), c(6);
  bool differs = false;
  for (int d = 0; d < 100; ++d) {
    const SurfacePoint x = sampler.sample(a), y = sampler.sample(b), z = sampler.sample(c);
    EXPECT_EQ(x.p_O, y.p_O);
    EXPECT_EQ(x.triangle, y.triangle);
    differs = differs || x.p_O != z.p_O;
  }
  EXPECT_TRUE(differs);
}

TEST(SurfaceSampling, PatchFindsTheTrianglesABruteForceLoopFinds) {
  const MeshLoadResult loaded =
      load_mesh(std::string(GRASPKIT_SOURCE_DIR) + "/configs/objects/rounded_box.stl");
  ASSERT_TRUE(loaded.ok) << loaded.message;
  const TriangleMesh& mesh = loaded.mesh;
  const SurfaceSampler sampler(mesh);
  std::mt19937_64 rng(2);
  std::vector<std::int32_t> scratch;
  for (int q = 0; q < 300; ++q) {
    const SurfacePoint s = sampler.sample(rng);
    const double radius = 0.002 + 0.010 * (q % 7) / 6.0;
    int brute = 0;
    V3 sum = V3::Zero();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const V3 &a = mesh.vertices_m[tri[0]], &b = mesh.vertices_m[tri[1]],
               &c = mesh.vertices_m[tri[2]];
      if (sampler.triangle_area_m2(t) == 0.0) continue;
      if (squared_distance_point_triangle(s.p_O, a, b, c) > radius * radius) continue;
      ++brute;
      sum -= (b - a).cross(c - a) / 2.0;  // outward mesh: inward = -(b-a)x(c-a)
    }
    const SurfacePatch p = sampler.patch_about_mean(s.p_O, radius, scratch);
    ASSERT_EQ(p.triangles, brute) << q;
    EXPECT_LT((p.n_in_mean_O - sum.normalized()).norm(), 1e-12);
    EXPECT_NEAR(p.mean_resultant, sum.norm() / p.area_m2, 1e-12);
  }
}

TEST(SurfaceSampling, PatchSeesAnEdgeNearbyAndAFlatFaceAway) {
  const SurfaceSampler sampler(box());
  std::vector<std::int32_t> scratch;
  // Centre of the x = 0 side (20 x 30 mm): an 8 mm disc stays on it.
  const SurfacePatch flat = sampler.patch_about_mean(V3(0, 0.010, 0.015), 0.008, scratch);
  EXPECT_NEAR(flat.mean_resultant, 1.0, 1e-12);
  EXPECT_LT((flat.n_in_mean_O - V3::UnitX()).norm(), 1e-12);
  // 1 mm from the edge with the y = 0 side: the disc reaches over it.
  const SurfacePatch edge = sampler.patch_about_mean(V3(0, 0.001, 0.015), 0.008, scratch);
  EXPECT_LT(edge.mean_resultant, std::cos(0.35));
  EXPECT_NEAR(edge.max_deviation_rad, std::acos(edge.n_in_mean_O.dot(V3::UnitY())), 1e-9);
}

}  // namespace
}  // namespace graspkit::geometry
