#include "graspkit/mechanics/fingertip_targets.hpp"

#include <gtest/gtest.h>

#include "../../support/random_grasps.hpp"

#include <cmath>
#include <random>

#include "graspkit/mechanics/soft_fingertip.hpp"

namespace graspkit::mechanics {
namespace {

constexpr double kKe = 4.20e5;
constexpr double kR = 0.012;

// Contacts anywhere in a 10 cm square with any normal direction (not necessarily a grasp).
PlanarContacts random_contacts(std::mt19937& rng) { return test::random_contact_triple(rng); }

TEST(FingertipTargets, Eq9GeometryByHand) {
  // p = (0.01, 0), n = (-1, 0) (pushing toward -x), n = 4.2 N -> dr = sqrt(1e-5) = 3.16227766e-3,
  // p_r = p - (r - dr) n = (0.01 + 0.012 - 0.00316227766, 0).
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0, 0.01), Eigen::Vector2d(0, -0.01)};
  c.n_hat = {Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1)};
  const FingertipTargets t = fingertip_targets(c, {4.2, 0.0, 4.2}, kR, kKe);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_NEAR(t.p_OR[0].x(), 0.022 - 3.1622776601683794e-3, 1e-17);
  EXPECT_NEAR(t.p_OR[0].y(), 0.0, 1e-18);
  // Zero force: the tip centre sits exactly r behind the contact point.
  EXPECT_NEAR(t.p_OR[1].y(), 0.022, 1e-17);
}

TEST(FingertipTargets, RoundTripTargetDepthForce) {
  // target -> depth -> force recovers the planned force. The target is O(0.05) m and the depth
  // O(3e-3) m, so the subtraction loses about log10(0.05/3e-3) ~ 1.2 digits: 1e-12 relative on the
  // force (which is quadratic in depth) has a wide margin over the ~1e-14 actually seen.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> force(0.0, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    const PlanarContacts c = random_contacts(rng);
    const std::array<double, 3> n = {force(rng), force(rng), force(rng)};
    const FingertipTargets t = fingertip_targets(c, n, kR, kKe);
    ASSERT_TRUE(t.ok) << t.reason;
    const auto back = forces_from_targets(c, t.p_OR, kR, kKe);
    for (int i = 0; i < kContactCount; ++i) {
      EXPECT_NEAR(back[i], n[i], 1e-12 * 5.0) << "trial " << trial << " finger " << i;
      EXPECT_NEAR(depth_from_target(c.p_OC[i], c.n_hat[i], kR, t.p_OR[i]), t.depth_m[i], 1e-15);
    }
  }
}

TEST(FingertipTargets, RejectsNegativeForceAndTooDeep) {
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0, 0.01), Eigen::Vector2d(0, -0.01)};
  c.n_hat = {Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1)};
  FingertipTargets t = fingertip_targets(c, {1.0, -0.1, 1.0}, kR, kKe);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.reason.find("finger 2"), std::string::npos) << t.reason;
  // depth > r needs n > k_e r^2 = 60.48 N.
  t = fingertip_targets(c, {1.0, 1.0, 61.0}, kR, kKe);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.reason.find("finger 3"), std::string::npos) << t.reason;
  EXPECT_FALSE(fingertip_targets(c, {1.0, 1.0, 1.0}, 0.0, kKe).ok);
}

}  // namespace
}  // namespace graspkit::mechanics
