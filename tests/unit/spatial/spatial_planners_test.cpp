// The spatial ForceDistributor plugins against each other, through the plugin loader, on seeded
// random spatial grasps (random_holdable_spatial_grasps: random prisms with their weight, soft
// torsion, rotation axes x, y, z).
//
// What is checked, and the tolerances:
// - ipopt_max_psi and spatial_max_psi (the barrier method): without torsion the problem is
//   convex and solved once, so their Psi agree to 1e-6 relative (the issue's bound; each is
//   within ~1e-9 of the optimum: the barrier's gap, Ipopt's tolerance and cone margin);
// - with soft torsion the lever follows the force and the true problem is not convex. Both
//   solve it in one solve with the lever exact in the cone (ipopt_max_psi: its exact-lever NLP;
//   spatial_max_psi: solve_spatial_true_lever, the barrier on the true cones), so they too must
//   agree to 1e-6 relative on these 100 grasps. Each is a local method; the checks that they
//   reach the same, best answer: (1) spatial_max_psi is not below the torsion rounds
//   (solve_spatial_forces with the barrier: convex solves whose lower bounds only rise, every
//   answer feasible for the true problem) by more than 1e-8 (each within 1e-9 of the Psi scale);
//   on many grasps it is far above them (grasp 90: 1.085e-3 against the rounds' 6.45e-4: the
//   rounds keep finger 1 at round 1's 4.30 N); (2) for each of the two answers, the barrier's
//   optimum of the convex restriction at its depths (n_i >= n_i (1 - 1e-6), the lever fixed at
//   that bound, every point of which is feasible for the true problem) equals its Psi to 1e-6:
//   nothing above it among force sets pressing at least as hard;
// - ipopt_max_psi with `warm_start: barrier` runs the torsion rounds, each convex solve from the
//   barrier's answer: held to the barrier's rounds to 1e-5 (several force sets are optimal in a
//   round and each solver returns its own; the worst of 200 was 6.9e-6 when Ipopt ran the rounds
//   from its own start) and to at most spatial_max_psi's true optimum (+1e-6);
// - every plan holds equilibrium with gravity (residual <= 1e-9), every cone at its own depth and
//   the force bounds (1e-9 N);
// - min_force's Psi is not above either max-Psi planner's, and its total normal force is not
//   above theirs;
// - the planar limit (no gravity, axes [z], no torsion) of the paper case: ipopt_max_psi gives
//   the closed-form Eq. 16 optimum (finger 2 at f_max) to 1e-7 relative.
#include <gtest/gtest.h>

#include <cmath>

#include "../../support/sanitizer.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/mechanics/random_spatial_grasp.hpp"
#include "graspkit/planning/spatial_plan.hpp"

namespace graspkit {
namespace {

using V3 = Eigen::Vector3d;

PluginLoader& loader() {
  static PluginLoader instance([] {
    LoaderOptions options;
    options.use_environment = false;
    return options;
  }());
  return instance;
}

// overrides: string parameters to set (e.g. {{"warm_start", "barrier"}}).
std::shared_ptr<ForceDistributor> make(
    const std::string& name,
    const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  Params params;
  for (const ParamInfo& p : loader().load_class(name).params) params.set(p.name, parse_default(p));
  for (const auto& [key, value] : overrides) params.set(key, value);
  return loader().create<ForceDistributor>(name, params);
}

GraspProblem problem_of(const mechanics::RandomSpatialGrasp& g, TorsionModel torsion) {
  GraspProblem p;
  p.torsion = torsion;
  p.model = GraspModel::kSpatial;
  p.prism.polygon_O_m = g.polygon_O_m;
  p.prism.height_m = g.height_m;
  p.object_mass_kg = g.mass_kg;
  p.p_OBcm_m = g.p_OBcm_m;
  p.friction = 0.5;
  p.f_max_n = 5.0;
  return p;
}

ContactSet contacts_of(const mechanics::RandomSpatialGrasp& g) {
  ContactSet c;
  for (std::size_t i = 0; i < g.p_OC.size(); ++i) c.contacts.push_back({g.p_OC[i], g.n_hat[i]});
  return c;
}

double total(const ForcePlan& plan) {
  double sum = 0.0;
  for (double n : plan.normal_n) sum += n;
  return sum;
}

// The barrier's optimum of the convex restriction of the true problem at plan's depths (see the
// top): n_lo_i = n_i (1 - 1e-6), the lever fixed at e(n_lo_i).
double restricted_barrier_psi(const GraspProblem& problem, const ContactSet& contacts,
                              const ForcePlan& plan) {
  const SpatialSetup setup = spatial_force_setup(problem, contacts, 0.01);
  EXPECT_TRUE(setup.ok) << setup.reason;
  mechanics::SpatialForceProblem q = setup.problem;
  for (std::size_t i = 0; i < plan.normal_n.size(); ++i) {
    q.n_lo[i] = std::max(q.limits.n_min, plan.normal_n[i] * (1.0 - 1e-6));
    q.lever_m[i] = mechanics::torsion_lever_m(q.limits.radius_m,
                                              std::sqrt(q.n_lo[i] / q.limits.stiffness_N_per_m2));
  }
  // A thin set (n_i within 1e-6 of the bound) can take the barrier more than its default 400
  // Newton steps (2 of the 200 plans with torsion): this reference solve may take more.
  mechanics::SpatialSolveOptions options;
  options.max_newton_steps = 4000;
  const mechanics::SpatialSolveResult r =
      mechanics::solve_spatial_barrier(q, mechanics::SpatialObjective::kMaxPsi, nullptr, options);
  EXPECT_TRUE(r.feasible) << plan.method_used << ": " << r.reason << " after " << r.newton_steps
                          << " steps; n " << plan.normal_n[0] << " " << plan.normal_n[1] << " "
                          << plan.normal_n[2];
  return r.psi_m_rad;
}

// The torsion rounds (solve_spatial_forces with the barrier, levers only ever raised): the
// conservative answer the true-lever solve replaced, a lower bound of the true optimum.
double rounds_psi(const GraspProblem& problem, const ContactSet& contacts) {
  const SpatialSetup setup = spatial_force_setup(problem, contacts, 0.01);
  EXPECT_TRUE(setup.ok) << setup.reason;
  const mechanics::SpatialSolveResult r = mechanics::solve_spatial_forces(
      setup.problem, mechanics::SpatialObjective::kMaxPsi, false, barrier_inner_solver());
  EXPECT_TRUE(r.feasible) << r.reason;
  return r.psi_m_rad;
}

// exact_lever: both max-Psi planners solve soft torsion's true problem (ipopt without a barrier
// start), so besides the agreement spatial_max_psi is held to be no lower than the torsion
// rounds, and both answers to the restriction check (see the top).
void planners_agree(TorsionModel torsion, double psi_rel, int count,
                    const std::vector<std::pair<std::string, std::string>>& ipopt_params = {},
                    bool exact_lever = false) {
  const auto ipopt = make("ipopt_max_psi", ipopt_params);
  const auto barrier = make("spatial_max_psi");
  const auto least = make("min_force");
  mechanics::SpatialForceLimits limits;  // the GraspProblem defaults: mu 0.5, f_max 5 N
  if (test::kSanitized) count = 10;
  const bool soft = torsion == TorsionModel::kSoft;
  const auto grasps =
      mechanics::random_holdable_spatial_grasps(count, 7, limits, {0, 0, -9.81}, soft);
  ASSERT_EQ(static_cast<int>(grasps.size()), count);
  double worst_rel = 0.0, worst_ipopt_cone = -HUGE_VAL;
  int above = 0, retried = 0;
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    const GraspProblem problem = problem_of(grasps[k], torsion);
    const ContactSet contacts = contacts_of(grasps[k]);
    const ForcePlan a = ipopt->distribute(problem, contacts);
    const ForcePlan b = barrier->distribute(problem, contacts);
    const ForcePlan c = least->distribute(problem, contacts);
    for (const ForcePlan* plan : {&a, &b, &c}) {
      ASSERT_EQ(plan->status, StageStatus::kOk) << "grasp " << k << ": " << plan->reason;
      EXPECT_LE(plan->diagnostics.at("equilibrium_residual_rel"), 1e-9) << "grasp " << k;
      EXPECT_LE(plan->diagnostics.at("cone_violation_n"), 1e-9) << "grasp " << k;
      for (double n : plan->normal_n) {
        EXPECT_GE(n, 0.01 - 1e-9);
        EXPECT_LE(n, 5.0 + 1e-9);
      }
    }
    const double psi_a = a.diagnostics.at("psi_m_rad"), psi_b = b.diagnostics.at("psi_m_rad");
    // Ipopt running the torsion rounds (warm_start: barrier with soft torsion) is held to the
    // barrier's rounds; otherwise both solve the same problem (the true one with torsion).
    const bool ipopt_rounds = soft && !exact_lever;
    const double psi_other = ipopt_rounds ? rounds_psi(problem, contacts) : psi_b;
    const double rel = std::abs(psi_a - psi_other) / std::abs(psi_other);
    worst_rel = std::max(worst_rel, rel);
    EXPECT_LE(rel, psi_rel) << "grasp " << k << ": ipopt " << psi_a << ", "
                            << (ipopt_rounds ? "barrier rounds " : "barrier ") << psi_other;
    if (ipopt_rounds) {
      EXPECT_LE(psi_a, psi_b + 1e-6 * std::abs(psi_b)) << "grasp " << k;
    }
    worst_ipopt_cone = std::max(worst_ipopt_cone, a.diagnostics.at("cone_violation_n"));
    if (exact_lever) {
      EXPECT_EQ(a.diagnostics.at("exact_lever"), 1.0) << "grasp " << k;
      if (a.diagnostics.at("exact_lever_retried") != 0.0) ++retried;
      const double rounds = rounds_psi(problem, contacts);
      // spatial_max_psi's default least-force tie-break may give up to its slack below its own
      // largest Psi (mechanics::spatial_tie_break_floor).
      const SpatialSetup setup = spatial_force_setup(problem, contacts, 0.01);
      const double floor = mechanics::spatial_tie_break_floor(setup.problem, rounds);
      EXPECT_GE(psi_b, floor - 1e-8 * std::abs(rounds))
          << "grasp " << k << ": barrier " << psi_b << ", its rounds " << rounds;
      if (psi_b - rounds > psi_rel * std::abs(rounds)) ++above;
      for (const ForcePlan* plan : {&a, &b}) {
        const double psi = plan->diagnostics.at("psi_m_rad");
        SCOPED_TRACE("grasp " + std::to_string(k));
        const double restricted = restricted_barrier_psi(problem, contacts, *plan);
        EXPECT_NEAR(restricted, psi, psi_rel * std::abs(psi))
            << "grasp " << k << ": " << plan->method_used << " " << psi
            << ", the barrier at its depths " << restricted;
      }
    }
    const double psi_c = c.diagnostics.at("psi_m_rad");
    EXPECT_LE(psi_c, std::max(psi_a, psi_b) + 1e-12) << "grasp " << k;
    EXPECT_LE(total(c), std::min(total(a), total(b)) + 1e-9) << "grasp " << k;
  }
  ::testing::Test::RecordProperty("worst_psi_rel_difference",
                                  (::testing::Message() << worst_rel).GetString());
  ::testing::Test::RecordProperty("worst_ipopt_cone_violation_n",
                                  (::testing::Message() << worst_ipopt_cone).GetString());
  if (exact_lever) {
    ::testing::Test::RecordProperty("barrier_above_the_rounds", above);
    ::testing::Test::RecordProperty("ipopt_exact_lever_retried", retried);
  }
}

TEST(SpatialPlanners, WithoutTorsionIpoptAndTheBarrierAgreeTo1e6) {
  planners_agree(TorsionModel::kNone, 1e-6, 200);
}

TEST(SpatialPlanners, WithSoftTorsionIpoptAndTheBarrierAgreeTo1e6AndMinForceIsLeast) {
  planners_agree(TorsionModel::kSoft, 1e-6, 100, {}, true);
}

// Issue #18: two of the 400 seeded grasps (seed 7, as above) where ipopt_max_psi's exact-lever
// solve failed the agreement test's checks. Grasp 251: Ipopt's solve did not converge
// (max_iter), so the torsion rounds answered (exact_lever 0).
// Grasp 397: Ipopt stopped at Solved_To_Acceptable_Level with its point 1.4e-8 N outside a
// contact's true cone, which the plan carried (the test allows 1e-9 N). Both now take a second
// exact-lever solve from the barrier's true-lever answer (exact_lever_retried). Grasp 366: see
// below. The
// reference is spatial_max_psi (solve_spatial_true_lever, the barrier: strictly feasible
// iterates), which the agreement test holds to the torsion rounds and its own restriction.
TEST(SpatialPlanners, IpoptExactLeverConvergesAndStaysInTheConeOnIssue18Grasps) {
  const auto ipopt = make("ipopt_max_psi");
  const auto barrier = make("spatial_max_psi");
  const mechanics::SpatialForceLimits limits;
  const auto grasps =
      mechanics::random_holdable_spatial_grasps(398, 7, limits, {0, 0, -9.81}, true);
  ASSERT_EQ(grasps.size(), 398u);
  for (const std::size_t k : {std::size_t{251}, std::size_t{397}}) {
    SCOPED_TRACE("grasp " + std::to_string(k));
    const GraspProblem problem = problem_of(grasps[k], TorsionModel::kSoft);
    const ContactSet contacts = contacts_of(grasps[k]);
    const ForcePlan a = ipopt->distribute(problem, contacts);
    const ForcePlan b = barrier->distribute(problem, contacts);
    ASSERT_EQ(a.status, StageStatus::kOk) << a.reason;
    ASSERT_EQ(b.status, StageStatus::kOk) << b.reason;
    EXPECT_EQ(a.diagnostics.at("exact_lever"), 1.0);
    EXPECT_LE(a.diagnostics.at("cone_violation_n"), 1e-9);
    EXPECT_LE(a.diagnostics.at("equilibrium_residual_rel"), 1e-9);
    const double psi_a = a.diagnostics.at("psi_m_rad"), psi_b = b.diagnostics.at("psi_m_rad");
    EXPECT_NEAR(psi_a, psi_b, 1e-6 * std::abs(psi_b)) << "ipopt " << psi_a << ", barrier " << psi_b;
  }
  // Grasp 366 with warm_start: barrier (the torsion rounds, each round after the first from the
  // last round's duals): a round stopped at Solved_To_Acceptable_Level outside its own cones and
  // the plan ended 6.4e-7 N outside its true cone. Held to the barrier's rounds to 1e-5 as in
  // IpoptFromTheBarrierAnswerKeepsTheBounds.
  const GraspProblem problem = problem_of(grasps[366], TorsionModel::kSoft);
  const ContactSet contacts = contacts_of(grasps[366]);
  const ForcePlan a =
      make("ipopt_max_psi", {{"warm_start", "barrier"}})->distribute(problem, contacts);
  ASSERT_EQ(a.status, StageStatus::kOk) << a.reason;
  EXPECT_LE(a.diagnostics.at("cone_violation_n"), 1e-9);
  EXPECT_LE(a.diagnostics.at("equilibrium_residual_rel"), 1e-9);
  const double rounds = rounds_psi(problem, contacts);
  EXPECT_NEAR(a.diagnostics.at("psi_m_rad"), rounds, 1e-5 * std::abs(rounds));
}

// warm_start: barrier (the torsion rounds, Ipopt starting each convex solve at the barrier's
// answer): the same bounds as the independent cold start without torsion, the rounds' 1e-5 with
// it, on fewer grasps (it is no independent check of the barrier).
TEST(SpatialPlanners, IpoptFromTheBarrierAnswerKeepsTheBounds) {
  planners_agree(TorsionModel::kNone, 1e-6, 50, {{"warm_start", "barrier"}});
  planners_agree(TorsionModel::kSoft, 1e-5, 50, {{"warm_start", "barrier"}});
}

TEST(SpatialPlanners, IpoptPlanarLimitIsEquation16) {
  // Sec. 6 of the paper at the simulation's contact height; finger 2 (p.n = -0.0137 m) binds at
  // f_max: Psi = 2 sin(phi) sqrt(f_max / k_e) + 2 (phi - sin(phi)) (r - p.n).
  GraspProblem p;
  p.model = GraspModel::kSpatial;
  p.gravity_O_m_s2 = V3::Zero();
  p.rotation_axes_O = {V3::UnitZ()};
  p.torsion = TorsionModel::kNone;
  ContactSet c;
  c.contacts = {{V3(0.0120, -0.0180, 0.028), V3(-0.663, 0.749, 0).normalized()},
                {V3(-0.0137, -0.00130, 0.028), V3(1, 0, 0)},
                {V3(0.00172, 0.0193, 0.028), V3(0, -1, 0)}};
  const double expected =
      2 * std::sin(0.25) * std::sqrt(5 / 4.2e5) + 2 * (0.25 - std::sin(0.25)) * (0.012 + 0.0137);
  const ForcePlan plan = make("ipopt_max_psi")->distribute(p, c);
  ASSERT_EQ(plan.status, StageStatus::kOk) << plan.reason;
  EXPECT_EQ(plan.method_used, "ipopt_max_psi");
  EXPECT_NEAR(plan.diagnostics.at("psi_m_rad"), expected, 1e-7 * expected);
}

}  // namespace
}  // namespace graspkit
