#include "graspkit/mechanics/pinv_polygon.hpp"

#include <gtest/gtest.h>

#include "../../support/paper_example.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace graspkit::mechanics {
namespace {

using test::paper_contacts;

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

TEST(PinvPolygon, FeasiblePlanSatisfiesEqs3_7_8) {
  for (bool psi : {false, true}) {
    PinvPolygonParams p;
    p.maximize_psi = psi;
    const PinvPolygonPlan plan = plan_pinv_polygon(paper_contacts(), p);
    ASSERT_TRUE(plan.feasible) << plan.reason;
    EXPECT_TRUE(plan.reason.empty());
    EXPECT_EQ(plan.method_used, psi ? kMethodMaxPsi : kMethodEquilibrium);
    EXPECT_EQ(plan.used_eq14, psi);
    EXPECT_EQ(plan.row_count, psi ? 13 : 9);
    // Eq. 3 in relative terms; the computation is a handful of 3x3 solves: ~1e-16 seen, 1e-9 asked.
    EXPECT_LT(plan.equilibrium_residual, 1e-9);
    double max_n = 0.0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(plan.n_N[i], 0.0);
      EXPECT_LE(std::abs(plan.t_N[i]), 0.5 * plan.n_N[i]);
      max_n = std::max(max_n, plan.n_N[i]);
    }
    EXPECT_DOUBLE_EQ(max_n, 5.0);  // f_norm makes max_i n_i = f_max
    EXPECT_NEAR(plan.a_e.norm(), 1.0, 1e-15);
    EXPECT_LT((plan.f_all - plan.f_norm * plan.E * plan.a_e).norm(), 1e-14);
  }
}

// The ray sum must not depend on how the inequalities are written down.
TEST(PinvPolygon, RaySumInvariantToOrderAndScalingOfInequalities) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> logscale(-4.0, 4.0);
  for (bool psi : {false, true}) {
    PinvPolygonParams p;
    p.maximize_psi = psi;
    const PinvPolygonPlan plan = plan_pinv_polygon(paper_contacts(), p);
    ASSERT_TRUE(plan.feasible);
    HomogeneousCone3 cone;
    build_solution_cone(plan.E, p.friction_coefficient, psi ? plan.alpha : -1, plan.c, cone);
    std::vector<Eigen::Vector3d> rows(cone.rows().begin(), cone.rows().end());
    for (int trial = 0; trial < 50; ++trial) {
      std::shuffle(rows.begin(), rows.end(), rng);
      for (auto& h : rows) h *= std::pow(10.0, logscale(rng));
      const ConeGenerators g = extreme_rays_exact(rows);
      ASSERT_EQ(g.shape, ConeShape::kPointed);
      ASSERT_EQ(g.ray_count, plan.rays.ray_count) << "trial " << trial << " psi " << psi;
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for (const auto& r : g.ray_span()) s += r;
      // Rows scaled by up to 1e8 overall renormalise to within ~1 ulp; the Eq. 14 cone is thin
      // (its rays are ~0.03 apart), which amplifies that to ~1e-14: 1e-12 has margin.
      EXPECT_LT((s.normalized() - plan.a_e).norm(), 1e-12) << "trial " << trial;
    }
  }
}

TEST(PinvPolygon, MuZeroIsInfeasibleNamingConstraints) {
  PinvPolygonParams p;
  p.friction_coefficient = 0.0;
  const PinvPolygonPlan plan = plan_pinv_polygon(paper_contacts(), p);
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(plan.method_used.empty());
  // The three normal lines are not concurrent (checked by hand in paper_example_test), so pure
  // normal forces cannot balance; the smallest conflict found is n_1 > 0 with t_i >= 0 for all i
  // (with mu = 0 those rows say t_i >= 0).
  EXPECT_TRUE(contains(plan.reason, "Eqs. 7-8 infeasible")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 7 (n_1 >= 0)")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 8 (-mu n_2 <= t_2)")) << plan.reason;
}

TEST(PinvPolygon, AllContactsOnOneSideIsInfeasible) {
  // Lower half of a regular hexagon of apothem 0.02 m: every inward normal points up (y > 0) and
  // mu = 0.5 (26.6 deg) keeps every force's y component positive, so nothing can balance.
  PlanarContacts c;
  const double a = 0.02;
  const double s60 = std::sqrt(3.0) / 2.0;
  c.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(s60, 0.5), Eigen::Vector2d(-s60, 0.5)};
  for (int i = 0; i < 3; ++i) c.p_OC[i] = -a * c.n_hat[i];
  const PinvPolygonPlan plan = plan_pinv_polygon(c, PinvPolygonParams{});
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(contains(plan.reason, "no force distribution with n_i > 0 satisfies")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 7")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 8")) << plan.reason;
  EXPECT_FALSE(contains(plan.reason, "rank-deficient")) << plan.reason;
}

TEST(PinvPolygon, TwoContactsOnOneEdgeIsInfeasible) {
  // Two fingers under the bottom edge of a square, one on the right edge. Physically: the right
  // push n_3 needs friction t_1 + t_2 <= mu (n_1 + n_2) and the upward pushes need friction at 3,
  // n_1 + n_2 <= mu n_3, so mu >= 1 is necessary; with mu = 0.5 it is infeasible. The two bottom
  // tangent lines coincide, so E is rank-deficient as well, and both are reported.
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(-0.005, -0.01), Eigen::Vector2d(0.005, -0.01),
            Eigen::Vector2d(0.01, 0.0)};
  c.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0)};
  const PinvPolygonPlan plan = plan_pinv_polygon(c, PinvPolygonParams{});
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(contains(plan.reason, "rank-deficient")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 7 (n_1 >= 0)")) << plan.reason;
  EXPECT_EQ(plan.rays.shape, ConeShape::kContainsLine);
}

TEST(PinvPolygon, ParallelNormals) {
  // All three normals the same way: nothing balances. The tangent lines are parallel, so E is
  // rank-deficient and Sigma_a misses one direction of the equilibrium forces; within Sigma_a the
  // smallest conflict found is n_3 > 0 with -mu n_1 <= t_1 (checked: a 2-row subset, so it is
  // named before the 3-row set n_1, n_2, n_3 > 0 that is infeasible physically too).
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(-0.01, -0.01), Eigen::Vector2d(0.01, -0.01), Eigen::Vector2d(0, 0.01)};
  c.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)};
  PinvPolygonPlan plan = plan_pinv_polygon(c, PinvPolygonParams{});
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(contains(plan.reason, "rank-deficient")) << plan.reason;
  EXPECT_TRUE(contains(plan.reason, "Eq. 7 (n_3 >= 0), Eq. 8 (-mu n_1 <= t_1) together"))
      << plan.reason;
  // Two up, one down (a three-finger pinch): physically balanced by n_3 = n_1 + n_2, but the
  // tangent lines are parallel, so a_e1..a_e3 are dependent and the paper's ray sum is undefined.
  // This is a limit of the method, reported as such rather than as incompatible constraints.
  c.n_hat[2] = Eigen::Vector2d(0, -1);
  plan = plan_pinv_polygon(c, PinvPolygonParams{});
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(contains(plan.reason, "rank-deficient")) << plan.reason;
  EXPECT_FALSE(contains(plan.reason, "no force distribution")) << plan.reason;
}

TEST(PinvPolygon, Eq14FallbackPolicies) {
  // The paper's contacts with mu = 0.2: Eqs. 7-8 alone are feasible (their mu = 0.5 plan uses
  // |t_i| / n_i <= 0.09), but Eq. 14 asks n_1 and n_3 to be within 4.7 % and 3.4 % of n_2, and the
  // mu = 0.5 max-Psi plan already needs |t_3| / n_3 = 0.357 there.
  PinvPolygonParams p;
  p.friction_coefficient = 0.2;
  p.maximize_psi = true;
  p.fallback = Eq14Fallback::kNone;
  const PinvPolygonPlan none = plan_pinv_polygon(paper_contacts(), p);
  EXPECT_FALSE(none.feasible);
  EXPECT_EQ(none.alpha, 1);
  EXPECT_TRUE(contains(none.reason, "Eq. 14 infeasible")) << none.reason;
  EXPECT_TRUE(contains(none.reason, "Eq. 14 (n_1 <= n_alpha)")) << none.reason;

  p.fallback = Eq14Fallback::kBalance;
  const PinvPolygonPlan bal = plan_pinv_polygon(paper_contacts(), p);
  ASSERT_TRUE(bal.feasible) << bal.reason;
  EXPECT_EQ(bal.method_used, kMethodFallback);
  EXPECT_FALSE(bal.used_eq14);
  EXPECT_EQ(bal.row_count, 9);
  EXPECT_TRUE(contains(bal.reason, "Eq. 14 infeasible")) << bal.reason;

  PinvPolygonParams eq = p;
  eq.maximize_psi = false;
  const PinvPolygonPlan plain = plan_pinv_polygon(paper_contacts(), eq);
  ASSERT_TRUE(plain.feasible);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(bal.n_N[i], plain.n_N[i]);
}

TEST(PinvPolygon, RejectsBadInputs) {
  PinvPolygonParams p;
  p.max_normal_force_N = 0.0;
  EXPECT_TRUE(contains(plan_pinv_polygon(paper_contacts(), p).reason, "f_max"));
  p = {};
  p.friction_coefficient = -0.1;
  EXPECT_TRUE(contains(plan_pinv_polygon(paper_contacts(), p).reason, "mu"));
  p = {};
  p.maximize_psi = true;
  p.phi_rad = 0.0;
  EXPECT_TRUE(contains(plan_pinv_polygon(paper_contacts(), p).reason, "phi"));
  p.phi_rad = 0.25;
  p.stiffness_N_per_m2 = -1.0;
  EXPECT_TRUE(contains(plan_pinv_polygon(paper_contacts(), p).reason, "k_e"));
  PlanarContacts c = paper_contacts();
  c.n_hat[0] = Eigen::Vector2d(-0.663, 0.749);  // not normalised
  const PinvPolygonPlan plan = plan_pinv_polygon(c, PinvPolygonParams{});
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(contains(plan.reason, "contact 1")) << plan.reason;
}

}  // namespace
}  // namespace graspkit::mechanics
