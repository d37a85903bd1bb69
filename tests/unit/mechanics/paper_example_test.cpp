// The worked example of the paper (Sec. 6.1, Eqs. 15-16), reproduced digit by digit.
//
// Reference values come from an independent script (plain Python floats, Cramer's rule for the
// 3x3 solves of Eq. 5, and the cone's cross-section on the plane a_1 + a_2 + a_3 = 1 obtained by
// Sutherland-Hodgman clipping of a large triangle instead of pairs of planes). It agreed with this
// library to 14-15 significant digits on every number below:
//   Eq. 15 (Eqs. 7-8):  a_e = (0.688637929925949, 0.472706520662974, 0.549842110782731), 3 rays
//     n = (5, 3.37542348513645, 3.84097519650808) N, t = (-0.380066544911759, -0.154870269045776,
//     -0.345956602337779) N, dr = (3.45032779671177e-3, 2.83491138903109e-3, 3.02409970723601e-3) m
//     p_r1 = (0.0176668178577687, -0.0244018802043269), p_r2 = (-0.0228650886109689, -0.0013),
//     p_r3 = (0.00172, 0.028275900292764); Phi = (1.88083062697915e-3, 1.53617309788158e-3,
//     1.65886063216813e-3) m rad.
//   Eq. 16 (with Eq. 14, phi = 0.25): alpha = 2, c_1 = 0.02351420635228598, c_3 =
//     0.017030701188884192, a_e = (0.29429747192302, 0.686947974069634, 0.664448251515003), 4 rays
//     n = (4.88433916207834, 5, 4.91472452311641) N, t = (0.0100850615660615, 1.26408117167369,
//     -1.75505410226212) N, dr = (3.41018752524394e-3, 3.45032779671177e-3, 3.42077842822932e-3) m
//     p_r1 = (0.0176934232762878, -0.0244319367027746), p_r2 = (-0.0222496722032882, -0.0013),
//     p_r3 = (0.00172, 0.0278792215717707); Phi = (1.86096890280577e-3, 1.84068600958237e-3,
//     1.85514040441966e-3) m rad.
#include <gtest/gtest.h>

#include "../../support/paper_example.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

namespace graspkit::mechanics {
namespace {

constexpr double kR = 0.012;
constexpr double kKe = 4.20e5;
constexpr double kFmax = 5.0;
constexpr double kPhi = 0.25;
// The independent script shares only IEEE doubles with this code; the two agree to ~1e-15
// relative, so 1e-12 relative is loose for agreement and tight for any real difference.
constexpr double kRel = 1e-12;

using test::paper_contacts;

struct Reproduced {
  PinvPolygonPlan plan;
  FingertipTargets targets;
  ContactMargins margins;
};

Reproduced reproduce(bool maximize_psi) {
  PinvPolygonParams p;
  p.friction_coefficient = 0.5;
  p.max_normal_force_N = kFmax;
  p.stiffness_N_per_m2 = kKe;
  p.phi_rad = kPhi;
  p.maximize_psi = maximize_psi;
  Reproduced r;
  r.plan = plan_pinv_polygon(paper_contacts(), p);
  r.targets = fingertip_targets(paper_contacts(), r.plan.n_N, kR, kKe);
  r.margins = contact_margins(paper_contacts(), r.targets.depth_m, kR, kPhi);
  return r;
}

// The printed value has 3 significant digits: ours matches when it rounds to the same.
double round3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return std::stod(buf);
}

void print_table(const char* title, const Reproduced& r, const double printed[3][2]) {
  std::printf("%s (method %s)\n", title, std::string(r.plan.method_used).c_str());
  for (int i = 0; i < 3; ++i) {
    std::printf("  finger %d: n = %.17g N, t = %.17g N, dr = %.17g m, Phi = %.17g m rad\n", i + 1,
                r.plan.n_N[i], r.plan.t_N[i], r.targets.depth_m[i], r.margins.phi_m_rad[i]);
    for (int k = 0; k < 2; ++k) {
      const double ours = r.targets.p_OR[i](k);
      std::printf("    p_r%d.%c = %.17g (3 s.f. %.3g) printed %.3g diff %+.3g %s\n", i + 1, "xy"[k],
                  ours, ours, printed[i][k], ours - printed[i][k],
                  round3(ours) == printed[i][k] ? "match" : "MISMATCH");
    }
  }
  std::printf("  Psi = %.17g m rad\n", r.margins.psi_m_rad);
}

constexpr double kEq15[3][2] = {{0.0172, -0.0239}, {-0.0229, -0.00130}, {0.00172, 0.0283}};
constexpr double kEq16[3][2] = {{0.0173, -0.0239}, {-0.0223, -0.00130}, {0.00172, 0.0279}};

TEST(PaperExample, NormalLinesAreNotConcurrent) {
  // By hand: normals 2 and 3 meet at (0.00172, -0.0013). Line 1 through p_1 along n_1 passes it at
  // distance |(q - p_1) x n_1| = |(-0.01028, 0.0167) x (-0.66281, 0.74879)|
  // = |-0.01028*0.74879 - 0.0167*(-0.66281)| = |-0.0076976 + 0.0110689| = 3.37e-3 m, so pure normal
  // forces (mu = 0) cannot balance, as pinv_polygon_test's mu = 0 case expects.
  const PlanarContacts c = paper_contacts();
  const Eigen::Vector2d q(0.00172, -0.0013);
  const Eigen::Vector2d d = q - c.p_OC[0];
  EXPECT_NEAR(std::abs(d.x() * c.n_hat[0].y() - d.y() * c.n_hat[0].x()), 3.37e-3, 1e-5);
}

TEST(PaperExample, Eq15EquilibriumOnly) {
  const Reproduced r = reproduce(false);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  ASSERT_TRUE(r.targets.ok) << r.targets.reason;
  print_table("Eq. 15", r, kEq15);
  EXPECT_EQ(r.plan.rays.ray_count, 3);
  EXPECT_NEAR(r.plan.a_e(0), 0.688637929925949, kRel);
  EXPECT_NEAR(r.plan.a_e(1), 0.472706520662974, kRel);
  EXPECT_NEAR(r.plan.a_e(2), 0.549842110782731, kRel);
  const double n_ref[3] = {5.0, 3.37542348513645, 3.84097519650808};
  const double t_ref[3] = {-0.380066544911759, -0.154870269045776, -0.345956602337779};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.plan.n_N[i], n_ref[i], kRel * kFmax);
    EXPECT_NEAR(r.plan.t_N[i], t_ref[i], kRel * kFmax);
  }
  // Printed digits that come out: p_r2 and p_r3, both coordinates.
  for (int i : {1, 2}) {
    for (int k = 0; k < 2; ++k) EXPECT_EQ(round3(r.targets.p_OR[i](k)), kEq15[i][k]);
  }
  // p_r1 does not: ours is (0.0177, -0.0244), printed (0.0172, -0.0239). Independent closed form
  // for ours: finger 1 carries f_max, so |p_1 - p_r1| = r - sqrt(f_max/k_e) = 0.012 -
  // 3.450327796711771e-3 = 8.549672203288229e-3 m along n_1.
  const Eigen::Vector2d p1 = paper_contacts().p_OC[0];
  EXPECT_DOUBLE_EQ(r.plan.n_N[0], kFmax);
  EXPECT_NEAR((p1 - r.targets.p_OR[0]).norm(), 8.549672203288229e-3, 1e-17);
  // The printed point sits 7.86e-3 m behind p_1 along n_1, i.e. dr_1 = 4.14e-3 m, n_1 = 7.2 N:
  // more than f_max, so no plan that obeys Eq. 6 can print it. Assert that inconsistency (with the
  // 5e-5 m rounding of the printed digits allowed for).
  const Eigen::Vector2d printed1(kEq15[0][0], kEq15[0][1]);
  const double dr1_printed = kR - (p1 - printed1).dot(paper_contacts().n_hat[0]);
  EXPECT_GT(dr1_printed - 1e-4, std::sqrt(kFmax / kKe))
      << "dr_1 implied by Eq. 15 = " << dr1_printed;
}

TEST(PaperExample, Eq16MaximizingPsi) {
  const Reproduced r = reproduce(true);
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  ASSERT_TRUE(r.targets.ok) << r.targets.reason;
  print_table("Eq. 16", r, kEq16);
  EXPECT_TRUE(r.plan.used_eq14);
  // alpha by hand: p.n = (-0.0214319, -0.0137, -0.0193) -> finger 2 is the largest.
  EXPECT_EQ(r.plan.alpha, 1);
  // c_1 = (0.25 - sin 0.25) / (dr_max sin 0.25) (-0.0137 + 0.021431892780712267)
  //     = 0.0025960407454770617 / (3.450327796711771e-3 * 0.24740395925452294) * 7.7319e-3.
  const double gain = (kPhi - std::sin(kPhi)) / (std::sqrt(kFmax / kKe) * std::sin(kPhi));
  EXPECT_NEAR(r.plan.c[0], gain * (-0.0137 + 0.021431892780712267), 1e-15);
  EXPECT_NEAR(r.plan.c[0], 0.02351420635228598, 1e-15);
  EXPECT_NEAR(r.plan.c[2], 0.017030701188884192, 1e-15);
  EXPECT_EQ(r.plan.rays.ray_count, 4);
  EXPECT_NEAR(r.plan.a_e(0), 0.29429747192302, kRel);
  EXPECT_NEAR(r.plan.a_e(1), 0.686947974069634, kRel);
  EXPECT_NEAR(r.plan.a_e(2), 0.664448251515003, kRel);
  const double n_ref[3] = {4.88433916207834, 5.0, 4.91472452311641};
  const double t_ref[3] = {0.0100850615660615, 1.26408117167369, -1.75505410226212};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.plan.n_N[i], n_ref[i], kRel * kFmax);
    EXPECT_NEAR(r.plan.t_N[i], t_ref[i], kRel * kFmax);
  }
  // Printed digits that come out: p_r2.y, p_r3 (both).
  EXPECT_EQ(round3(r.targets.p_OR[1].y()), kEq16[1][1]);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(round3(r.targets.p_OR[2](k)), kEq16[2][k]);
  // p_r2.x: printed -0.0223, ours -0.02224967 (3 s.f. -0.0222). Closed form: finger 2 = alpha
  // carries f_max, so p_r2.x = p_2.x - r + dr_max = -0.0137 - 0.012 + 3.450327796711771e-3
  // = -0.022249672203288229: 3.3e-7 m from the rounding tie -0.02225. The printed p_2.x = -0.0137
  // itself carries +-5e-5 m of rounding, so a last-digit difference here is within the input's
  // precision; it is still a mismatch of the printed digit and is reported as one.
  EXPECT_NEAR(r.targets.p_OR[1].x(), -0.0137 - kR + std::sqrt(kFmax / kKe), 1e-17);
  EXPECT_NEAR(r.targets.p_OR[1].x(), -0.022249672203288229, 1e-17);
  EXPECT_LT(std::abs(r.targets.p_OR[1].x() + 0.02225), 5e-7);
  // p_r1: printed (0.0173, -0.0239), ours (0.0177, -0.0244). Eq. 14 alone bounds it: n_1 is in
  // [(1 - c_1)^2, 1] f_max, so the depth dr_1 is in [(1 - c_1), 1] dr_max = [3.369e-3, 3.450e-3] m.
  // The printed point implies dr_1 = r - (p_1 - p_r1).n_1 = 4.07e-3 m: outside, whatever the
  // planner.
  const Eigen::Vector2d p1 = paper_contacts().p_OC[0];
  const Eigen::Vector2d n1 = paper_contacts().n_hat[0];
  const double dr_max = std::sqrt(kFmax / kKe);
  EXPECT_GE(r.targets.depth_m[0], (1.0 - r.plan.c[0]) * dr_max);
  EXPECT_LE(r.targets.depth_m[0], dr_max);
  const double dr1_printed = kR - (p1 - Eigen::Vector2d(kEq16[0][0], kEq16[0][1])).dot(n1);
  EXPECT_GT(dr1_printed - 1e-4, dr_max) << "dr_1 implied by Eq. 16 = " << dr1_printed;
}

TEST(PaperExample, MaximizingPsiWidensTheMargin) {
  const Reproduced eq = reproduce(false);
  const Reproduced psi = reproduce(true);
  ASSERT_TRUE(eq.plan.feasible && psi.plan.feasible);
  // Fig. 5's claim, in numbers: Psi 1.53617309788158e-3 -> 1.84068600958237e-3 m rad.
  EXPECT_NEAR(eq.margins.psi_m_rad, 1.53617309788158e-3, 1e-15);
  EXPECT_NEAR(psi.margins.psi_m_rad, 1.84068600958237e-3, 1e-15);
  // With Eq. 14 the minimum is Phi(alpha) at dr_max, the largest Psi any force plan with
  // max n_i <= f_max can reach: 2 sin(phi) dr_max + 2 (phi - sin phi) (r - p_alpha.n_alpha).
  const double bound =
      2.0 * std::sin(kPhi) * std::sqrt(kFmax / kKe) + 2.0 * (kPhi - std::sin(kPhi)) * (kR + 0.0137);
  EXPECT_NEAR(psi.margins.psi_m_rad, bound, 1e-17);
  EXPECT_EQ(psi.margins.argmin, 1);
}

}  // namespace
}  // namespace graspkit::mechanics
