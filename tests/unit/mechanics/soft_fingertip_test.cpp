#include "graspkit/mechanics/soft_fingertip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace graspkit::mechanics {
namespace {

constexpr double kKe = 4.20e5;  // N/m^2, the paper's measured stiffness
constexpr double kR = 0.012;    // m

TEST(SoftFingertip, ForceIsQuadraticInDepth) {
  // 4.2e5 * (1e-3)^2 = 0.42 N; exact up to one rounding, so 1e-15 relative.
  EXPECT_NEAR(force_from_depth(kKe, 1e-3), 0.42, 0.42 * 1e-15);
  EXPECT_EQ(force_from_depth(kKe, 0.0), 0.0);
  EXPECT_EQ(force_from_depth(kKe, -1e-3), 0.0);  // no contact, no pull
}

TEST(SoftFingertip, DepthAtMaxForceMatchesPaperDrMax) {
  // dr_max = sqrt(5 / 4.2e5) = 3.450327796711771e-3 m (5 / 4.2e5 = 1.19047619e-5, then sqrt).
  const auto dr = depth_from_force(kKe, 5.0);
  ASSERT_TRUE(dr.has_value());
  EXPECT_NEAR(*dr, 3.450327796711771e-3, 1e-18);
}

TEST(SoftFingertip, InverseRoundTrip) {
  // sqrt then square: two roundings each way, so 4 ulp relative is ample.
  for (double f = 0.0; f <= 10.0; f += 0.37) {
    const auto dr = depth_from_force(kKe, f);
    ASSERT_TRUE(dr.has_value());
    EXPECT_NEAR(force_from_depth(kKe, *dr), f, 1e-15 * std::max(f, 1.0)) << "f = " << f;
  }
  for (double dr = 1e-5; dr < kR; dr *= 1.7) {
    const auto back = depth_from_force(kKe, force_from_depth(kKe, dr));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(*back, dr, 1e-15 * dr);
  }
}

TEST(SoftFingertip, RejectsInvalidInverseInputs) {
  EXPECT_FALSE(depth_from_force(kKe, -1e-9).has_value());
  EXPECT_FALSE(depth_from_force(0.0, 1.0).has_value());
  EXPECT_FALSE(depth_from_force(-kKe, 1.0).has_value());
  EXPECT_FALSE(depth_from_force(kKe, std::nan("")).has_value());
}

TEST(SoftFingertip, DampingIsContactDiscArea) {
  // Disc of a sphere cap of depth dr: radius^2 = dr (2r - dr); at dr = 2e-3: pi * 2e-3 * 22e-3.
  const double dr = 2e-3;
  EXPECT_NEAR(contact_damping(kR, dr), std::numbers::pi * 4.4e-5, 1e-18);
  EXPECT_EQ(contact_damping(kR, -dr), 0.0);
  // Eq. 1 in full: 4.2e5 * 4e-6 + pi*4.4e-5 * 0.1 = 1.68 + 1.3823e-5 N.
  EXPECT_NEAR(damped_force(kKe, kR, dr, 0.1), 1.68 + std::numbers::pi * 4.4e-6, 1e-14);
  // Springing back fast enough that the formula goes negative: clamped to 0 (no pulling).
  EXPECT_EQ(damped_force(kKe, kR, dr, -1e5), 0.0);
  EXPECT_EQ(damped_force(kKe, kR, -dr, 1.0), 0.0);
}

}  // namespace
}  // namespace graspkit::mechanics
