// monte_carlo_contact's geometry (mechanics/pose_error_contact.hpp): the per-sample verdict
// against an independent distance computation on constructed poses, convergence of the
// estimate, and the rotation-only limit against Eq. 10 (mechanics/contact_margin.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "../../support/paper_example.hpp"
#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/pose_error_contact.hpp"

namespace graspkit::mechanics {
namespace {

using V = Eigen::Vector2d;
constexpr double kR = 0.012;

// A 40 mm square centred on O, counter-clockwise.
const std::vector<V> kSquare = {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}};

// Independent of ConvexOutline: move the polygon forward (rotate, then translate), then the
// distance from the fixed centre to each moved segment; inside by the sign of every edge.
double moved_distance(const std::vector<V>& poly, const V& centre, const PoseError& e) {
  const Eigen::Rotation2Dd R(e.theta_rad);
  std::vector<V> m;
  for (const V& v : poly) m.push_back(R * v + e.p_obj);
  bool inside = true;
  double best = 1e9;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const V a = m[i], b = m[(i + 1) % m.size()];
    const V ab = b - a, ac = centre - a;
    inside = inside && (ab.x() * ac.y() - ab.y() * ac.x()) > 0;
    const double t = std::clamp(ac.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (centre - (a + t * ab)).norm());
  }
  return inside ? 0.0 : best;
}

bool kept(const V& centre, const PoseError& e) {
  const ConvexOutline outline(kSquare);
  const std::array<V, 1> c = {centre};
  return fingers_in_contact(outline, c, kR, e) == 1u;
}

// A fingertip pressing 2 mm into the face x = +0.02 at y = 0: centre at x = 0.02 + (r - dr).
TEST(PoseErrorContact, RetreatAlongTheNormalLosesContactAtTheDepth) {
  const double dr = 0.002;
  const V centre(0.02 + kR - dr, 0.0);
  // Moving the object by -x pulls the face away; contact ends exactly at the depth dr.
  EXPECT_TRUE(kept(centre, {V(-(dr - 1e-7), 0), 0.0}));
  EXPECT_FALSE(kept(centre, {V(-(dr + 1e-7), 0), 0.0}));
  EXPECT_FALSE(kept(centre, {V(-dr, 0), 0.0}));  // touching is not contact
}

// Sliding the face along y: Eq. 10's bound |p_obj| < r - d = dr calls contact lost at 2 mm, but
// the tip stays on the long face; it leaves only when the corner is a = sqrt(r^2 - (r - dr)^2)
// past the tip's foot, i.e. after sliding 20 mm + a. Exact geometry sees that; the bound cannot.
TEST(PoseErrorContact, SlidingPastTheCornerLosesContactWhereGeometrySaysSo) {
  const double dr = 0.002;
  const V centre(0.02 + kR - dr, 0.0);
  const double a = std::sqrt(kR * kR - (kR - dr) * (kR - dr));
  EXPECT_TRUE(kept(centre, {V(0, 0.005), 0.0}));  // beyond Eq. 10's 2 mm, still touching
  EXPECT_TRUE(kept(centre, {V(0, -(0.02 + a - 1e-7)), 0.0}));
  EXPECT_FALSE(kept(centre, {V(0, -(0.02 + a + 1e-7)), 0.0}));
}

// Every verdict on random poses, the constructed boundary poses included, matches the
// independent distance: kept exactly when the moved prism is closer than r.
TEST(PoseErrorContact, NeverKeptWhenTheIndependentGeometrySaysLost) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const ConvexOutline outline(kSquare);
  int lost = 0, held = 0;
  for (int k = 0; k < 20000; ++k) {
    const V centre(0.02 + kR - 0.003 * (0.5 + 0.5 * u(rng)), 0.015 * u(rng));
    const PoseError e{V(0.004 * u(rng), 0.004 * u(rng)), 0.4 * u(rng)};
    const double d = moved_distance(kSquare, centre, e);
    if (std::abs(d - kR) < 1e-12) continue;  // exactly on the boundary: either is rounding
    const std::array<V, 1> c = {centre};
    const bool verdict = fingers_in_contact(outline, c, kR, e) == 1u;
    ASSERT_EQ(verdict, d < kR) << "pose " << k << " distance " << d;
    (verdict ? held : lost)++;
  }
  EXPECT_GT(lost, 1000);
  EXPECT_GT(held, 1000);
}

std::array<V, 3> paper_targets(double n_N) {
  const PlanarContacts c = test::paper_contacts();
  std::array<V, 3> t;
  for (int i = 0; i < 3; ++i)
    t[i] = fingertip_target(c.p_OC[i], c.n_hat[i], kR, std::sqrt(n_N / 4.2e5));
  return t;
}

// The paper's pentagon (configs/paper_pentagon.yaml).
const std::vector<V> kPentagon = {{-0.0137, 0.0193},
                                  {-0.0137, -0.0257},
                                  {0.00227415046091570, -0.0266091298323270},
                                  {0.0293108655353287, -0.00267676388528312},
                                  {0.0283, 0.0193}};

// The estimate converges: its reported standard error is sqrt(p (1 - p) / N), shrinks as
// 1/sqrt(N), and independent seeds agree within it.
TEST(MonteCarloContact, ConvergesWithItsStandardError) {
  const ConvexOutline outline(kPentagon);
  MonteCarloParams p;
  p.max_translation_m = 0.002;
  p.phi_rad = 0.25;
  p.samples = 4000;
  const auto targets = paper_targets(1.0);
  const MonteCarloResult a = monte_carlo_contact(outline, targets, kR, p);
  p.samples = 16000;
  p.seed = 99;
  const MonteCarloResult b = monte_carlo_contact(outline, targets, kR, p);
  ASSERT_GT(a.fraction(), 0.05);  // a case where both outcomes occur
  ASSERT_LT(a.fraction(), 0.95);
  EXPECT_NEAR(a.standard_error(), std::sqrt(a.fraction() * (1 - a.fraction()) / 4000), 1e-15);
  EXPECT_NEAR(a.standard_error() / b.standard_error(), 2.0, 0.2);
  const double combined = std::hypot(a.standard_error(), b.standard_error());
  EXPECT_LT(std::abs(a.fraction() - b.fraction()), 4 * combined);
  // Same seed, same samples.
  p.samples = 4000;
  p.seed = 1;
  EXPECT_EQ(monte_carlo_contact(outline, targets, kR, p).kept, a.kept);
}

// max_translation = 0: a sample is kept when every r - d_i(theta) > 0 (Eq. 10), as long as the
// feet of the fingertips stay on their faces. Constructed on the 40 mm square: three contacts
// 10 mm off the centre lines, so p x n = 10 mm for each and rotation lifts them all for
// theta > 0 (Eq. 10: d - d(0) = (r - dr - p.n)(cos theta - 1) + (p x n) sin theta; p.n = -20 mm);
// dr = 0.5 mm loses contact from theta ~ 0.055 rad. phi = 0.15 rad moves the feet by at most
// 0.15 x 34 mm = 5 mm, so they stay >= 5 mm from the corners, where Eq. 10 is exact. (The
// paper's contacts would not do: their rotation only presses them deeper for |theta| < 0.25.)
// The expected fraction is the measure of that theta set over 2 phi, on a fine grid.
TEST(MonteCarloContact, RotationOnlyLimitAgreesWithEq10) {
  const double dr = 0.0005, phi = 0.15;
  PlanarContacts c;
  c.p_OC = {V(0.02, 0.01), V(-0.02, -0.01), V(-0.01, 0.02)};
  c.n_hat = {V(-1, 0), V(1, 0), V(0, -1)};
  std::array<V, 3> targets;
  for (int i = 0; i < 3; ++i) targets[i] = fingertip_target(c.p_OC[i], c.n_hat[i], kR, dr);
  const int grid = 200001;
  int inside = 0;
  for (int k = 0; k < grid; ++k) {
    const double theta = -phi + 2 * phi * k / (grid - 1);
    bool all = true;
    for (int i = 0; i < 3; ++i)
      all = all && depth_margin_at(c.p_OC[i], c.n_hat[i], kR, dr, theta) > 0;
    inside += all;
  }
  const double expected = static_cast<double>(inside) / grid;
  MonteCarloParams p;
  p.max_translation_m = 0.0;
  p.phi_rad = phi;
  p.samples = 40000;
  const MonteCarloResult r = monte_carlo_contact(ConvexOutline(kSquare), targets, kR, p);
  ASSERT_GT(expected, 0.1);
  ASSERT_LT(expected, 0.9);
  EXPECT_NEAR(r.fraction(), expected, 4 * r.standard_error() + 2.0 / grid);
  // And with a tiny translation the answer moves by no more than the noise.
  p.max_translation_m = 1e-7;
  EXPECT_NEAR(monte_carlo_contact(ConvexOutline(kSquare), targets, kR, p).fraction(), expected,
              4 * r.standard_error() + 2.0 / grid);
}

// The Gaussian option stays inside the bounds and keeps contact more often than uniform (its
// samples concentrate near zero error).
TEST(MonteCarloContact, GaussianConcentratesNearZeroError) {
  const ConvexOutline outline(kPentagon);
  MonteCarloParams p;
  p.max_translation_m = 0.003;
  p.samples = 20000;
  const auto targets = paper_targets(1.0);
  const MonteCarloResult uniform = monte_carlo_contact(outline, targets, kR, p);
  p.distribution = PoseDistribution::kGaussian;
  const MonteCarloResult gaussian = monte_carlo_contact(outline, targets, kR, p);
  EXPECT_GT(gaussian.fraction(), uniform.fraction() + 4 * uniform.standard_error());
}

}  // namespace
}  // namespace graspkit::mechanics
