// The spatial Monte Carlo contact test (geometry/spatial_pose_error.hpp): determinism for a
// seed, the zero-error limit, the sampled ranges, and single samples against the geometry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/spatial_pose_error.hpp"

namespace graspkit::geometry {
namespace {

using V3 = Eigen::Vector3d;

// A 40 mm cube [-0.02, 0.02]^2 x [0, 0.04] and three fingertips (r = 12 mm) pressed dr deep on
// the faces x = +-0.02 and y = 0.02, at mid-height: centre = contact - (r - dr) n_hat.
constexpr double kR = 0.012;
TriangleMesh cube() {
  const std::vector<Eigen::Vector2d> square = {
      {-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}};
  return prism_mesh(square, 0.04);
}
std::vector<V3> centres(double dr) {
  return {V3(0.02 + (kR - dr), 0.0, 0.02), V3(-0.02 - (kR - dr), 0.0, 0.02),
          V3(0.0, 0.02 + (kR - dr), 0.02)};
}

TEST(SpatialPoseError, SameSeedSameResultOtherSeedOther) {
  const SphereReach solid(cube());
  SpatialMonteCarloParams p;
  p.samples = 3000;
  p.max_translation_m = 0.003;
  p.phi_rad = 0.2;
  const auto a = spatial_monte_carlo_contact(solid, centres(0.002), kR, p);
  const auto b = spatial_monte_carlo_contact(solid, centres(0.002), kR, p);
  EXPECT_EQ(a.kept, b.kept);
  EXPECT_EQ(a.kept_finger, b.kept_finger);
  EXPECT_GT(a.kept, 0u);
  EXPECT_LT(a.kept, p.samples);
  p.seed = 2;
  const auto c = spatial_monte_carlo_contact(solid, centres(0.002), kR, p);
  EXPECT_NE(a.kept_finger, c.kept_finger);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_GE(a.kept_finger[i], a.kept);
  p.distribution = SpatialPoseDistribution::kGaussian;
  const auto g1 = spatial_monte_carlo_contact(solid, centres(0.002), kR, p);
  const auto g2 = spatial_monte_carlo_contact(solid, centres(0.002), kR, p);
  EXPECT_EQ(g1.kept_finger, g2.kept_finger);
}

// The sampler's caches (surface points found within r, centres whose side a ray decided) change
// no answer: the counts equal the plain per-sample test on the same samples, on a prism and on a
// non-convex scan (the mug, when the YCB folder is there; its handle makes inside/outside matter).
TEST(SpatialPoseError, CachesChangeNoAnswer) {
  SpatialMonteCarloParams p;
  p.samples = 3000;
  p.max_translation_m = 0.006;
  p.phi_rad = 0.35;
  auto check = [&](const SphereReach& solid, const std::vector<V3>& centres, double r) {
    const auto fast = spatial_monte_carlo_contact(solid, centres, r, p);
    std::uint64_t kept = 0;
    std::vector<std::uint64_t> finger(centres.size(), 0);
    for (const SpatialPoseError& e : spatial_pose_error_samples(p)) {
      const std::uint32_t mask = spatial_fingers_in_contact(solid, centres, r, e);
      kept += mask == (1u << centres.size()) - 1;
      for (std::size_t i = 0; i < centres.size(); ++i) finger[i] += (mask >> i) & 1u;
    }
    EXPECT_EQ(fast.kept, kept);
    EXPECT_EQ(fast.kept_finger, finger);
    return fast;
  };
  const auto cube_result = check(SphereReach(cube()), centres(0.002), kR);
  EXPECT_GT(cube_result.kept, 0u);
  EXPECT_LT(cube_result.kept, p.samples);
  const std::filesystem::path mug = std::filesystem::path(GRASPKIT_OBJECTS_DIR) / "mug.obj";
  if (!std::filesystem::exists(mug)) GTEST_SKIP() << "no " << mug << ": the prism case ran";
  const MeshLoadResult loaded = load_mesh(mug);
  ASSERT_TRUE(loaded.ok) << loaded.message;
  const TriangleMesh mesh = clean_mesh(loaded.mesh);
  // Fingertip centres at mesh vertices (half of each sphere inside) and 5 mm off them: samples
  // put centres inside the wall, the handle and the cup's hollow.
  std::vector<V3> c;
  for (std::size_t k :
       {std::size_t{10}, mesh.vertices_m.size() / 3, 2 * mesh.vertices_m.size() / 3}) {
    c.push_back(mesh.vertices_m[k] + V3(0.005, 0.0, 0.0));
  }
  const auto mug_result = check(SphereReach(mesh), c, 0.008);
  EXPECT_GT(mug_result.kept_finger[0], 0u);
  EXPECT_LT(mug_result.kept, p.samples);
}

// No pose error: pressed fingertips keep contact in every sample, fingertips that stop short
// (dr < 0: the centre more than r from the face) in none.
TEST(SpatialPoseError, ZeroErrorRangeKeepsEverySampleOrNone) {
  const SphereReach solid(cube());
  SpatialMonteCarloParams p;
  p.samples = 500;
  p.max_translation_m = 0.0;
  p.phi_rad = 0.0;
  const auto pressed = spatial_monte_carlo_contact(solid, centres(0.001), kR, p);
  EXPECT_EQ(pressed.kept, p.samples);
  EXPECT_EQ(pressed.fraction(), 1.0);
  EXPECT_EQ(pressed.standard_error(), 0.0);
  const auto apart = spatial_monte_carlo_contact(solid, centres(-0.001), kR, p);
  EXPECT_EQ(apart.kept, 0u);
  for (auto k : apart.kept_finger) EXPECT_EQ(k, 0u);
}

// A translation along +x by more than dr frees finger 1 (on the x = +0.02 face); a rotation by
// a about y (through O_obj, on the cube's base) moves finger 1's centre, in the object frame, to
// R_y(-a) c = (x0 cos a - z0 sin a, 0, x0 sin a + z0 cos a): while that stays beside the face
// (0 < z < 0.04) its distance to the solid is x - 0.02.
TEST(SpatialPoseError, SingleErrorsMatchTheGeometry) {
  const SphereReach solid(cube());
  const double dr = 0.002;
  const auto c = centres(dr);
  SpatialPoseError shift;
  shift.p_obj = V3(-0.0025, 0, 0);  // the object moves away from finger 1 by 2.5 mm > dr
  EXPECT_EQ(spatial_fingers_in_contact(solid, c, kR, shift), 0b110u);
  shift.p_obj = V3(-0.0015, 0, 0);
  EXPECT_EQ(spatial_fingers_in_contact(solid, c, kR, shift), 0b111u);
  const double x0 = c[0].x(), z0 = c[0].z();
  int kept = 0, lost = 0;
  for (double a = -0.5; a <= 0.5; a += 0.05) {
    const double x = x0 * std::cos(a) - z0 * std::sin(a), z = x0 * std::sin(a) + z0 * std::cos(a);
    ASSERT_GT(z, 0.0);
    ASSERT_LT(z, 0.04);
    SpatialPoseError turn;
    turn.rotation_vector = V3(0, a, 0);
    const bool expected = x - 0.02 < kR;
    EXPECT_EQ((spatial_fingers_in_contact(solid, c, kR, turn) & 1u) != 0, expected) << a;
    (expected ? kept : lost) += 1;
  }
  EXPECT_GT(kept, 3);
  EXPECT_GT(lost, 3);
}

// The samples stay in their balls: with a translation bound below dr and no rotation every
// fingertip keeps contact; with 3 dr some samples lose one.
TEST(SpatialPoseError, TranslationBallBound) {
  const SphereReach solid(cube());
  const double dr = 0.002;
  SpatialMonteCarloParams p;
  p.samples = 2000;
  p.phi_rad = 0.0;
  p.max_translation_m = 0.999 * dr;
  EXPECT_EQ(spatial_monte_carlo_contact(solid, centres(dr), kR, p).kept, p.samples);
  p.max_translation_m = 3 * dr;
  const auto r = spatial_monte_carlo_contact(solid, centres(dr), kR, p);
  EXPECT_LT(r.kept, p.samples);
  EXPECT_GT(r.kept, 0u);
}

}  // namespace
}  // namespace graspkit::geometry
