#include "graspkit/mechanics/contact_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace graspkit::mechanics {
namespace {

constexpr double kR = 0.012;

// Composite Simpson over [-phi, phi] with `intervals` (even) sub-intervals of Eq. 10's r - d_i.
double simpson_phi(const Eigen::Vector2d& p, const Eigen::Vector2d& n, double dr, double phi,
                   int intervals) {
  const double h = 2.0 * phi / intervals;
  double sum = 0.0;
  for (int k = 0; k <= intervals; ++k) {
    const double w = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * depth_margin_at(p, n, kR, dr, -phi + k * h);
  }
  return sum * h / 3.0;
}

TEST(ContactMargin, ClosedFormMatchesSimpsonIntegralOfEq10) {
  // Simpson's error is (b - a) h^4 max|f''''| / 180. Here f'''' = -(r - dr - p.n) cos - (p x n)
  // sin, bounded by |r - dr - p.n| + |p x n| < 0.012 + 0.1 + 0.1 = 0.22 m for |p| < 0.07 m. With
  // 200 intervals over at most 2 rad, h <= 0.01: error <= 2 * 1e-8 * 0.22 / 180 = 2.4e-11 m rad.
  // Rounding of the 201-term sum adds ~1e-17. So 3e-11 absolute is a proven bound.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-0.05, 0.05);
  std::uniform_real_distribution<double> ang(-3.14159, 3.14159);
  std::uniform_real_distribution<double> depth(0.0, 0.004);
  std::uniform_real_distribution<double> range(0.01, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d p(pos(rng), pos(rng));
    const double a = ang(rng);
    const Eigen::Vector2d n(std::cos(a), std::sin(a));
    const double dr = depth(rng);
    const double phi = range(rng);
    EXPECT_NEAR(contact_margin_phi(p, n, kR, dr, phi), simpson_phi(p, n, dr, phi, 200), 3e-11)
        << "trial " << trial;
  }
}

TEST(ContactMargin, PhiByHand) {
  // p.n = -0.0137 (finger 2 of the paper), dr = 0.003, phi = 0.25:
  // 2 sin(0.25) * 0.003 + 2 (0.25 - sin 0.25) (0.012 + 0.0137)
  // = 2 * 0.24740395925452294 * 0.003 + 2 * 0.0025960407454770617 * 0.0257
  // = 1.4844237555271377e-3 + 1.3343649431752104e-4 = 1.6178602498446587e-3.
  const double phi = contact_margin_phi({-0.0137, -0.0013}, {1.0, 0.0}, kR, 0.003, 0.25);
  EXPECT_NEAR(phi, 1.6178602498446587e-3, 1e-17);
}

TEST(ContactMargin, PsiIsTheMinimum) {
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0, 0.01), Eigen::Vector2d(0, -0.02)};
  c.n_hat = {Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1)};
  const ContactMargins m = contact_margins(c, {0.003, 0.001, 0.003}, kR, 0.25);
  // Finger 2 has the smallest depth and the same p.n = -0.01 as finger 1, so it is the minimum.
  EXPECT_EQ(m.argmin, 1);
  EXPECT_EQ(m.psi_m_rad, m.phi_m_rad[1]);
  EXPECT_LT(m.phi_m_rad[1], m.phi_m_rad[0]);
  EXPECT_LT(m.phi_m_rad[1], m.phi_m_rad[2]);
}

TEST(ContactMargin, CurveSamplesEq10) {
  const Eigen::Vector2d p(0.012, -0.018);
  const Eigen::Vector2d n = Eigen::Vector2d(-0.663, 0.749).normalized();
  std::array<double, 5> dr{};
  std::array<double, 5> theta{};
  ASSERT_TRUE(sample_depth_margin(p, n, kR, 0.003, 0.25, dr, theta));
  EXPECT_DOUBLE_EQ(theta[0], -0.25);
  EXPECT_DOUBLE_EQ(theta[4], 0.25);
  EXPECT_NEAR(theta[2], 0.0, 1e-17);
  // At theta = 0, d = r - dr exactly, so the sample is the planned depth (one rounding).
  EXPECT_NEAR(dr[2], 0.003, 1e-17);
  // At theta = phi, against Eq. 10 expanded independently of depth_margin_at:
  const double pn = p.dot(n);
  const double pxn = p.x() * n.y() - p.y() * n.x();
  const double expect = kR - (pn + (kR - 0.003 - pn) * std::cos(0.25) + pxn * std::sin(0.25));
  EXPECT_NEAR(dr[4], expect, 1e-17);
  std::array<double, 4> wrong{};
  EXPECT_FALSE(sample_depth_margin(p, n, kR, 0.003, 0.25, dr, wrong));
  std::vector<double> one(1);
  ASSERT_TRUE(sample_depth_margin(p, n, kR, 0.003, 0.25, one));
  EXPECT_NEAR(one[0], 0.003, 1e-17);
}

}  // namespace
}  // namespace graspkit::mechanics
