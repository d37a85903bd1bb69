// exact_max_psi: the optimum of the max-Psi problem on the paper's example and on random grasps,
// checked against closed forms, the constraints, the paper's planner, and random sampling.
#include <gtest/gtest.h>

#include "../../support/paper_example.hpp"

#include <cmath>
#include <random>

#include "../../support/random_grasps.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

namespace graspkit::mechanics {
namespace {

constexpr double kPhi = 0.25, kR = 0.012, kKe = 4.2e5, kFmax = 5.0, kMu = 0.5;

MaxPsiParams paper_params() {
  MaxPsiParams p;
  p.friction_coefficient = kMu;
  p.max_normal_force_N = kFmax;
  p.min_normal_force_N = 0.01;
  p.stiffness_N_per_m2 = kKe;
  p.radius_m = kR;
  p.phi_rad = kPhi;
  return p;
}

using test::paper_contacts;

MaxPsiProblem problem_for(const PlanarContacts& c, double mu = kMu) {
  MaxPsiParams params = paper_params();
  params.friction_coefficient = mu;
  const MaxPsiProblemResult made = make_max_psi_problem(c, params);
  EXPECT_TRUE(made.ok) << made.reason;
  return made.problem;
}

double pinv_psi(const PlanarContacts& c, bool eq14, bool* feasible) {
  PinvPolygonParams p;
  p.friction_coefficient = kMu;
  p.max_normal_force_N = kFmax;
  p.stiffness_N_per_m2 = kKe;
  p.phi_rad = kPhi;
  p.maximize_psi = eq14;
  p.fallback = Eq14Fallback::kNone;
  const PinvPolygonPlan plan = plan_pinv_polygon(c, p);
  *feasible = plan.feasible;
  if (!plan.feasible) return 0.0;
  const MaxPsiProblem problem = problem_for(c);
  return psi_of(problem, plan.f_all);
}

TEST(ExactMaxPsi, PaperExampleReachesTheClosedFormOptimum) {
  const MaxPsiProblem p = problem_for(paper_contacts());
  const MaxPsiResult r = solve_max_psi_exact(p);
  ASSERT_TRUE(r.feasible) << r.reason;
  // Finger 2 has the smallest offset (largest p.n = -0.0137), so Psi <= Phi_2(f_max) =
  // 2 sin(0.25) sqrt(5 / 4.2e5) + 2 (0.25 - sin 0.25)(0.012 + 0.0137) = 0.0018406860095823748,
  // and Eq. 16 (pinv_polygon with Eq. 14) attains it, so this is the optimum.
  EXPECT_NEAR(r.psi_m_rad, 0.0018406860095823748, 1e-9 * 0.0018406860095823748);
  EXPECT_NEAR(r.f(normal_slot(1)), kFmax, 1e-12);
  const ConstraintViolation v = constraint_violation(p, r.f);
  EXPECT_TRUE(v.within(1e-9)) << v.equilibrium_residual << " " << v.friction_N << " " << v.bounds_N;
  // Least total force: every finger presses exactly as hard as Psi needs, so all Phi_i = Psi.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(phi_of(p, i, r.f(normal_slot(i))), r.psi_m_rad, 1e-12);
}

TEST(ExactMaxPsi, NoRandomFeasiblePointBeatsIt) {
  // Independent check of optimality: sample the null space (f = Z x, |x| <= |f|max), keep the
  // feasible samples, and compare their Psi with the optimum. 200000 samples per grasp.
  std::mt19937 rng(7);
  const auto grasps = test::random_grasps(30, 11);
  int checked = 0;
  for (const PlanarContacts& c : grasps) {
    const MaxPsiProblem p = problem_for(c);
    const MaxPsiResult r = solve_max_psi_exact(p);
    if (!r.feasible) continue;
    ++checked;
    std::uniform_real_distribution<double> box(-2 * kFmax, 2 * kFmax);
    double best_sample = -INFINITY;
    for (int k = 0; k < 200000; ++k) {
      const ForceVector f = p.Z * Eigen::Vector3d(box(rng), box(rng), box(rng));
      if (constraint_violation(p, f).within(0.0)) best_sample = std::max(best_sample, psi_of(p, f));
    }
    // A sample is feasible exactly, so it can never exceed the optimum (beyond rounding, 1e-15).
    EXPECT_LE(best_sample, r.psi_m_rad * (1 + 1e-12));
  }
  EXPECT_GE(checked, 10);
}

TEST(ExactMaxPsi, RandomGraspsSatisfyTheConstraintsAndBeatThePapersRule) {
  const auto grasps = test::random_grasps(300, 20261213);
  int feasible = 0, eq14_infeasible_but_solved = 0, pinv_feasible = 0;
  for (const PlanarContacts& c : grasps) {
    const MaxPsiProblem p = problem_for(c);
    const MaxPsiResult r = solve_max_psi_exact(p);
    bool eq_ok = false, eq14_ok = false;
    const double psi_eq = pinv_psi(c, false, &eq_ok);
    const double psi_eq14 = pinv_psi(c, true, &eq14_ok);
    if (eq_ok) {
      // pinv_polygon's plan is one of the candidates the optimum is taken over (when its
      // smallest n_i is at least n_min).
      ++pinv_feasible;
      EXPECT_TRUE(r.feasible) << r.reason;
      EXPECT_GE(r.psi_m_rad, std::max(psi_eq, eq14_ok ? psi_eq14 : 0.0) * (1 - 1e-9));
    }
    if (!r.feasible) {
      EXPECT_FALSE(r.reason.empty());
      continue;
    }
    ++feasible;
    if (!eq14_ok) ++eq14_infeasible_but_solved;
    const ConstraintViolation v = constraint_violation(p, r.f);
    EXPECT_TRUE(v.within(1e-9)) << v.equilibrium_residual << " " << v.friction_N << " " << v.bounds_N;
    EXPECT_NEAR(psi_of(p, r.f), r.psi_m_rad, 0.0);
  }
  std::printf("exact_max_psi on 300 random grasps: %d feasible, %d with pinv_polygon (Eqs. 7-8) "
              "feasible, %d where Eq. 14 is infeasible but exact_max_psi finds a grasp\n",
              feasible, pinv_feasible, eq14_infeasible_but_solved);
  EXPECT_GT(eq14_infeasible_but_solved, 0);
  EXPECT_GT(feasible, 100);
}

TEST(ExactMaxPsi, NoForceClosureIsInfeasibleWithAReason) {
  // Three contacts on one side (normals all +y): no balance of the y force.
  PlanarContacts one_side;
  one_side.p_OC = {Eigen::Vector2d(-0.02, 0), Eigen::Vector2d(0, 0), Eigen::Vector2d(0.02, 0)};
  one_side.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)};
  const MaxPsiResult r = solve_max_psi_exact(problem_for(one_side));
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("no force closure"), std::string::npos) << r.reason;

  // mu = 0 on the paper's contacts: three frictionless contacts cannot balance a planar object
  // here (the normal lines are not concurrent, so the moment cannot vanish).
  const MaxPsiResult frictionless = solve_max_psi_exact(problem_for(paper_contacts(), 0.0));
  EXPECT_FALSE(frictionless.feasible);
  EXPECT_NE(frictionless.reason.find("mu = 0"), std::string::npos) << frictionless.reason;
}

TEST(ExactMaxPsi, NminAboveWhatTheConeAllowsIsNamed) {
  // With n_min = f_max every finger must press exactly f_max. On the paper's contacts equal
  // normal forces balance only with enough friction: at mu = 0.5 they do (this solver finds them),
  // at mu = 0.3 the tangential forces needed exceed the cones, while smaller normal forces on
  // fingers 1 and 3 still balance (the problem with n_min = 0.01 N is feasible).
  MaxPsiParams params = paper_params();
  params.friction_coefficient = 0.3;
  ASSERT_TRUE(solve_max_psi_exact(make_max_psi_problem(paper_contacts(), params).problem).feasible);
  params.min_normal_force_N = kFmax;
  const MaxPsiProblemResult made = make_max_psi_problem(paper_contacts(), params);
  ASSERT_TRUE(made.ok);
  const MaxPsiResult r = solve_max_psi_exact(made.problem);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("lower n_min"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace graspkit::mechanics
