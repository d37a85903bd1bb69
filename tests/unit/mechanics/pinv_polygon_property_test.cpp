// Seeded random grasps on random convex polygons: every feasible plan must satisfy Eqs. 3, 7, 8
// (and 14 when used), and maximizing Psi must never lose to the equilibrium-only plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

// cddlib 0.94m leaks its artificial ray when the cone is lower-dimensional or {0}
// (dd_AddArtificialRay / dd_AddRay memory that dd_FreePolyhedra never releases). The leak is inside
// the library, so LeakSanitizer is told to ignore frames from libcdd only; leaks of ours still
// fail.
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions() { return "leak:libcdd.so\n"; }

namespace graspkit::mechanics {
namespace {

constexpr double kR = 0.012;
constexpr double kKe = 4.20e5;
constexpr double kFmax = 5.0;
constexpr double kPhi = 0.25;
// The rays are feasible to 1e-12 (the enumerator's tolerance) in unit-row terms, and forces are
// O(f_max): 1e-9 f_max bounds any violation that rounding can produce and is far below a real one.
constexpr double kForceTol = 1e-9 * kFmax;

struct Grasp {
  PlanarContacts contacts;
  bool same_edge = false;
};

// Vertices on a circle in increasing angle form a convex polygon, counter-clockwise, so the inward
// normal of edge (a -> b) is the edge direction rotated by +pi/2.
Grasp random_grasp(std::mt19937& rng) {
  std::uniform_int_distribution<int> sides(3, 8);
  std::uniform_real_distribution<double> radius(0.02, 0.06);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> along(0.1, 0.9);
  const int m = sides(rng);
  const double rad = radius(rng);
  std::vector<double> a(m);
  for (auto& x : a) x = angle(rng);
  std::sort(a.begin(), a.end());
  std::vector<Eigen::Vector2d> v(m);
  for (int k = 0; k < m; ++k) v[k] = rad * Eigen::Vector2d(std::cos(a[k]), std::sin(a[k]));
  std::uniform_int_distribution<int> edge(0, m - 1);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  Grasp g;
  std::array<int, 3> e{};
  // Mostly three distinct edges (the interesting case); a fifth of the time any edges, so that
  // two contacts on one edge (a rank-deficient E) are exercised too.
  const bool distinct = coin(rng) < 0.8;
  do {
    for (int i = 0; i < 3; ++i) e[i] = edge(rng);
  } while (distinct && (e[0] == e[1] || e[1] == e[2] || e[0] == e[2]));
  g.same_edge = e[0] == e[1] || e[1] == e[2] || e[0] == e[2];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& p = v[e[i]];
    const Eigen::Vector2d& q = v[(e[i] + 1) % m];
    g.contacts.p_OC[i] = p + along(rng) * (q - p);
    g.contacts.n_hat[i] = tangent_of((q - p).normalized());
  }
  // O_obj = centroid of the contact triangle, as in the paper.
  const Eigen::Vector2d o = (g.contacts.p_OC[0] + g.contacts.p_OC[1] + g.contacts.p_OC[2]) / 3.0;
  for (auto& p : g.contacts.p_OC) p -= o;
  return g;
}

void expect_valid(const Grasp& g, const PinvPolygonPlan& plan, double mu, int trial) {
  const EquilibriumMatrix A = equilibrium_matrix(g.contacts);
  EXPECT_LT((A * plan.f_all).norm() / (A.norm() * plan.f_all.norm()), 1e-9) << "trial " << trial;
  double max_n = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(plan.n_N[i], 0.0) << "trial " << trial;
    EXPECT_LE(std::abs(plan.t_N[i]), mu * plan.n_N[i] + kForceTol) << "trial " << trial;
    max_n = std::max(max_n, plan.n_N[i]);
  }
  EXPECT_NEAR(max_n, kFmax, 1e-12) << "trial " << trial;
  if (!plan.used_eq14) return;
  const int alpha = plan.alpha;
  for (int i = 0; i < 3; ++i) {
    if (i == alpha) continue;
    const double lower = plan.c[i] >= 1.0 ? 0.0 : (1.0 - plan.c[i]) * (1.0 - plan.c[i]);
    EXPECT_LE(plan.n_N[i], plan.n_N[alpha] + kForceTol) << "trial " << trial;
    EXPECT_GE(plan.n_N[i], lower * plan.n_N[alpha] - kForceTol) << "trial " << trial;
  }
  EXPECT_NEAR(plan.n_N[alpha], kFmax, 1e-12) << "trial " << trial;
}

double psi_of(const Grasp& g, const PinvPolygonPlan& plan) {
  const FingertipTargets t = fingertip_targets(g.contacts, plan.n_N, kR, kKe);
  EXPECT_TRUE(t.ok) << t.reason;
  return contact_margins(g.contacts, t.depth_m, kR, kPhi).psi_m_rad;
}

TEST(PinvPolygonProperty, RandomConvexPolygons) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> friction(0.2, 1.0);
  int trials = 0, same_edge = 0, eq_feasible = 0, psi_feasible = 0, eq14_only_infeasible = 0;
  int degenerate = 0;
  double worst_residual = 0.0;
  double min_psi_gain = 1e300;
  for (int trial = 0; trial < 500; ++trial) {
    const Grasp g = random_grasp(rng);
    const double mu = friction(rng);
    ++trials;
    same_edge += g.same_edge;
    PinvPolygonParams p;
    p.friction_coefficient = mu;
    p.max_normal_force_N = kFmax;
    p.stiffness_N_per_m2 = kKe;
    p.phi_rad = kPhi;
    const PinvPolygonPlan eq = plan_pinv_polygon(g.contacts, p);
    p.maximize_psi = true;
    const PinvPolygonPlan psi = plan_pinv_polygon(g.contacts, p);
    p.fallback = Eq14Fallback::kBalance;
    const PinvPolygonPlan bal = plan_pinv_polygon(g.contacts, p);

    // The planner's own cones, exact enumerator against cddlib (9 rows, and 13 when alpha is set).
    for (int alpha : {-1, psi.alpha}) {
      if (eq.E.isZero()) break;
      HomogeneousCone3 cone;
      build_solution_cone(eq.E, mu, alpha, psi.c, cone);
      const ConeGenerators a = extreme_rays_exact(cone);
      const ConeGenerators b = extreme_rays_cdd(cone);
      ASSERT_EQ(a.shape, b.shape) << "trial " << trial << " alpha " << alpha;
      ASSERT_EQ(a.ray_count, b.ray_count) << "trial " << trial << " alpha " << alpha;
      for (const auto& r : a.ray_span()) {
        double best = 1e300;
        for (const auto& q : b.ray_span()) best = std::min(best, (r - q).norm());
        EXPECT_LT(best, 1e-9) << "trial " << trial << " alpha " << alpha;  // see cone_test
      }
    }

    if (!eq.feasible) {
      EXPECT_FALSE(eq.reason.empty());
      EXPECT_FALSE(psi.feasible) << "trial " << trial << ": Eq. 14 adds rows, cannot help";
      EXPECT_FALSE(bal.feasible);
    }
    if (eq.rays.shape == ConeShape::kContainsLine) {
      ++degenerate;
      // Two contacts on one edge make two tangent lines coincide: E is rank-deficient.
      EXPECT_FALSE(eq.feasible);
      EXPECT_NE(eq.reason.find("rank-deficient"), std::string::npos) << eq.reason;
    }
    if (eq.feasible) {
      ++eq_feasible;
      expect_valid(g, eq, mu, trial);
      worst_residual = std::max(worst_residual, eq.equilibrium_residual);
    }
    if (psi.feasible) {
      ++psi_feasible;
      EXPECT_TRUE(psi.used_eq14);
      expect_valid(g, psi, mu, trial);
      worst_residual = std::max(worst_residual, psi.equilibrium_residual);
      ASSERT_TRUE(eq.feasible);
      // Psi with Eq. 14 is Phi(alpha) at dr_max, the largest value any plan with max n_i <= f_max
      // can have (Phi(alpha) grows with dr_alpha <= dr_max and Psi <= Phi(alpha)); so it can never
      // be below the equilibrium-only Psi. The stronger, exact statement is asserted too.
      const double psi_max = psi_of(g, psi);
      const double psi_eq = psi_of(g, eq);
      EXPECT_GE(psi_max, psi_eq - 1e-15) << "trial " << trial;
      const double pn = g.contacts.p_OC[psi.alpha].dot(g.contacts.n_hat[psi.alpha]);
      const double bound =
          2.0 * std::sin(kPhi) * std::sqrt(kFmax / kKe) + 2.0 * (kPhi - std::sin(kPhi)) * (kR - pn);
      EXPECT_NEAR(psi_max, bound, 1e-15) << "trial " << trial;
      min_psi_gain = std::min(min_psi_gain, psi_max - psi_eq);
      EXPECT_EQ(bal.method_used, kMethodMaxPsi);
    } else if (eq.feasible) {
      ++eq14_only_infeasible;
      EXPECT_NE(psi.reason.find("Eq. 14 infeasible"), std::string::npos) << psi.reason;
      EXPECT_NE(psi.reason.find("Eq. 14 ("), std::string::npos) << psi.reason;
      ASSERT_TRUE(bal.feasible) << "trial " << trial;
      EXPECT_EQ(bal.method_used, kMethodFallback);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(bal.n_N[i], eq.n_N[i]);
    }
  }
  std::printf(
      "random grasps: %d (same edge %d, degenerate E %d); Eqs. 7-8 feasible %d; Eq. 14 feasible "
      "%d; Eq. 14 infeasible while Eqs. 7-8 feasible %d; worst residual %.3g; min Psi gain %.3g "
      "m rad\n",
      trials, same_edge, degenerate, eq_feasible, psi_feasible, eq14_only_infeasible,
      worst_residual, min_psi_gain);
  // The sample must exercise every branch for the assertions above to mean something.
  EXPECT_GT(eq_feasible, 50);
  EXPECT_GT(psi_feasible, 20);
  EXPECT_GT(eq14_only_infeasible, 5);
  EXPECT_GT(degenerate, 5);
}

}  // namespace
}  // namespace graspkit::mechanics
