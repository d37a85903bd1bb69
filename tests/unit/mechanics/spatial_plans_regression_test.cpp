// The spatial force planners' answers (solve_spatial_forces with the barrier solver) stay what
// they were before the speed work of issue #18 (docs/spatial.md, the performance paragraph): the
// table spatial_plans_reference.inc holds, per case, whether it was feasible, Psi and every
// contact's (n, t1, t2, m), as the solver of commit 693bb9a (before any speed change) printed them.
//
// Cases: the first draws of random_spatial_grasp for the benchmark's seed (20261217, the default
// limits: the benchmark's prisms are the holdable ones among them) and for a second seed with
// other limits (mu 0.8, f_max 10 N, n_min 0.05 N), each with soft torsion and without, and each
// planned three ways: max-Psi, max-Psi with the least-force tie-break, min-force.
//
// Tolerances (what "equal to the solver tolerance" means here):
// - feasibility: identical;
// - Psi, every mode: 1e-7 of the Psi scale (gain sqrt(f_max / k_e)). One barrier solve closes its
//   gap to 1e-9 of that scale; the torsion rounds stop once a round raises Psi by < 1e-6
//   relative, so two runs whose rounds end one round apart may differ by up to ~5e-7 of Psi;
// - min-force: every force to 1e-6 of f_max (its optimum is a single point here);
// - max-Psi without torsion (one convex solve): every force to 1e-5 of f_max. The maximisers are
//   not unique (only the contacts that set the minimum are pinned); the barrier returns the
//   central point at its last t, which is unique, reached to the centring's precision;
// - max-Psi with torsion: forces to 1e-2 of f_max only. Each torsion round raises n_lo to the
//   last answer, so a different maximiser in round 1 (rounding: the maximisers are not unique)
//   leads the rounds elsewhere within the same Psi (docs/spatial.md: seen 1.8e-3 of f_max);
// - the least-force tie-break: the total normal force no larger than the reference's (+1e-6 of
//   f_max; with torsion +1e-2, the rounds' path dependence: seen 2.4e-3). Its set (Psi >= Psi* (1 -
//   1e-9)) is so thin that the barrier stops where precision ends; the reference solver stopped 4 %
//   above the least total on one case (seed set 0, draw 19, no torsion), so the forces themselves
//   are not a reproducible answer.
// Regenerate (only with a solver whose answers you mean to keep):
//   GRASPKIT_WRITE_SPATIAL_REFERENCE=path build/bin/mechanics_cone_test
//     --gtest_filter='SpatialPlansRegression.*'   (one command line)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "graspkit/mechanics/random_spatial_grasp.hpp"
#include "graspkit/mechanics/spatial_forces.hpp"

namespace graspkit::mechanics {
namespace {

struct SpatialPlanReference {
  int seed_set;  // 0: the benchmark's seed and limits; 1: the second seed, tight limits
  int draw;      // index of the draw from random_spatial_grasp
  int torsion;   // 1 soft, 0 none
  int mode;      // 0 max-Psi, 1 max-Psi + least-force tie-break, 2 min-force
  int feasible;
  double psi_m_rad;
  std::array<double, 12> x;  // (n, t1, t2, m) per contact; m = 0 without torsion
};

const SpatialPlanReference kSpatialPlanReferences[] = {
#include "spatial_plans_reference.inc"
};

constexpr int kRegressionDraws[2] = {96, 32};
constexpr unsigned kRegressionSeeds[2] = {20261217u, 7301u};

SpatialForceLimits regression_limits(int seed_set) {
  SpatialForceLimits l;
  if (seed_set == 1) {
    l.mu = 0.8;
    l.f_max = 10.0;
    l.n_min = 0.05;
  }
  return l;
}

std::vector<RandomSpatialGrasp> regression_draws(int seed_set) {
  std::mt19937 rng(kRegressionSeeds[seed_set]);
  std::vector<RandomSpatialGrasp> out;
  for (int k = 0; k < kRegressionDraws[seed_set]; ++k) out.push_back(random_spatial_grasp(rng));
  return out;
}

SpatialPlanReference plan_case(const RandomSpatialGrasp& g, int seed_set, int draw, int torsion,
                               int mode) {
  static const std::vector<Eigen::Vector3d> xyz = {
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  SpatialPlanReference r{seed_set, draw, torsion, mode, 0, 0.0, {}};
  const SpatialGraspResult grasp =
      make_spatial_grasp(g.p_OC, g.n_hat, torsion != 0, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
  if (!grasp.ok) return r;
  const SpatialForceProblemResult p =
      make_spatial_force_problem(grasp.grasp, regression_limits(seed_set), 0.25, xyz);
  if (!p.ok) return r;
  const SpatialInnerSolver inner = [](const SpatialForceProblem& q, SpatialObjective o,
                                      const SpatialForces* s) {
    return solve_spatial_barrier(q, o, s);
  };
  const SpatialSolveResult s = solve_spatial_forces(
      p.problem, mode == 2 ? SpatialObjective::kMinForce : SpatialObjective::kMaxPsi, mode == 1,
      inner);
  if (!s.feasible) return r;
  r.feasible = 1;
  r.psi_m_rad = s.psi_m_rad;
  const int vars = grasp.grasp.vars_per_contact;
  for (int i = 0; i < grasp.grasp.contact_count; ++i) {
    for (int j = 0; j < vars; ++j) r.x[4 * i + j] = s.x(vars * i + j);
  }
  return r;
}

std::vector<SpatialPlanReference> plan_all_cases() {
  std::vector<SpatialPlanReference> out;
  for (int set = 0; set < 2; ++set) {
    const std::vector<RandomSpatialGrasp> draws = regression_draws(set);
    for (int k = 0; k < static_cast<int>(draws.size()); ++k) {
      for (int torsion = 1; torsion >= 0; --torsion) {
        for (int mode = 0; mode < 3; ++mode) {
          out.push_back(plan_case(draws[k], set, k, torsion, mode));
        }
      }
    }
  }
  return out;
}

// The Psi scale of the tolerance: max_i gain_i sqrt(f_max / k_e) of the case's problem.
double regression_psi_scale(const RandomSpatialGrasp& g, int seed_set) {
  const SpatialForceLimits l = regression_limits(seed_set);
  const std::vector<Eigen::Vector3d> xyz = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};
  const SpatialGraspResult grasp =
      make_spatial_grasp(g.p_OC, g.n_hat, false, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
  return spatial_psi_scale(make_spatial_force_problem(grasp.grasp, l, 0.25, xyz).problem);
}

TEST(SpatialPlansRegression, PlansEqualTheReferenceTableToSolverTolerance) {
  const std::vector<SpatialPlanReference> now = plan_all_cases();
  if (const char* path = std::getenv("GRASPKIT_WRITE_SPATIAL_REFERENCE")) {
    std::FILE* f = std::fopen(path, "w");
    ASSERT_NE(f, nullptr) << path;
    for (const SpatialPlanReference& r : now) {
      std::fprintf(f, "{%d, %d, %d, %d, %d, %.17g, {", r.seed_set, r.draw, r.torsion, r.mode,
                   r.feasible, r.psi_m_rad);
      for (std::size_t j = 0; j < r.x.size(); ++j) {
        std::fprintf(f, "%s%.17g", j ? ", " : "", r.x[j]);
      }
      std::fprintf(f, "}},\n");
    }
    std::fclose(f);
  }
  const std::size_t expected = sizeof kSpatialPlanReferences / sizeof kSpatialPlanReferences[0];
  ASSERT_EQ(now.size(), expected);
  std::array<std::vector<RandomSpatialGrasp>, 2> draws = {regression_draws(0), regression_draws(1)};
  int feasible_cases = 0;
  double worst_psi = 0.0;
  double worst_force[3] = {0.0, 0.0, 0.0};  // max-Psi without torsion, with, min-force
  for (std::size_t c = 0; c < expected; ++c) {
    const SpatialPlanReference& ref = kSpatialPlanReferences[c];
    const SpatialPlanReference& got = now[c];
    SCOPED_TRACE(testing::Message() << "seed set " << ref.seed_set << ", draw " << ref.draw
                                    << ", torsion " << ref.torsion << ", mode " << ref.mode);
    ASSERT_EQ(got.seed_set, ref.seed_set);
    ASSERT_EQ(got.draw, ref.draw);
    ASSERT_EQ(got.feasible, ref.feasible);
    if (!ref.feasible) continue;
    ++feasible_cases;
    const double scale = regression_psi_scale(draws[ref.seed_set][ref.draw], ref.seed_set);
    const double psi_err = std::abs(got.psi_m_rad - ref.psi_m_rad) / scale;
    worst_psi = std::max(worst_psi, psi_err);
    EXPECT_LE(psi_err, 1e-7) << got.psi_m_rad << " vs " << ref.psi_m_rad;
    const double f_max = regression_limits(ref.seed_set).f_max;
    double total_ref = 0.0, total_got = 0.0, force_err = 0.0;
    for (std::size_t j = 0; j < ref.x.size(); ++j) {
      force_err = std::max(force_err, std::abs(got.x[j] - ref.x[j]) / f_max);
      if (j % 4 == 0) {
        total_ref += ref.x[j];
        total_got += got.x[j];
      }
    }
    if (ref.mode == 1) {
      // With torsion the floor of each n_i is where the rounds left it (the path dependence
      // above), so the least total moves with them.
      const double slack = ref.torsion ? 1e-2 : 1e-6;
      EXPECT_LE(total_got, total_ref + slack * f_max) << "the tie-break presses harder than before";
      continue;
    }
    const double force_tol = ref.mode == 2 ? 1e-6 : (ref.torsion ? 1e-2 : 1e-5);
    EXPECT_LE(force_err, force_tol);
    worst_force[ref.mode == 2 ? 2 : ref.torsion] =
        std::max(worst_force[ref.mode == 2 ? 2 : ref.torsion], force_err);
  }
  // The table must exercise the solver: 127 of its 768 cases are feasible (about one draw in five
  // of the first seed holds the prism at mu 0.5 and f_max 5 N).
  EXPECT_EQ(feasible_cases, 127);
  std::printf(
      "worst Psi difference %.3g of the Psi scale; worst force difference (of f_max): max-Psi "
      "%.3g without torsion, %.3g with; min-force %.3g\n",
      worst_psi, worst_force[0], worst_force[1], worst_force[2]);
}

// Every draw of both regression sets with soft torsion that makes a grasp and a force problem:
// visit(set, draw, limits, grasp, problem).
template <class Visit>
void for_each_regression_problem(const Visit& visit) {
  static const std::vector<Eigen::Vector3d> xyz = {
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int set = 0; set < 2; ++set) {
    const SpatialForceLimits l = regression_limits(set);
    const std::vector<RandomSpatialGrasp> draws = regression_draws(set);
    for (int k = 0; k < static_cast<int>(draws.size()); ++k) {
      const RandomSpatialGrasp& g = draws[k];
      const SpatialGraspResult grasp =
          make_spatial_grasp(g.p_OC, g.n_hat, true, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
      if (!grasp.ok) continue;
      const SpatialForceProblemResult p = make_spatial_force_problem(grasp.grasp, l, 0.25, xyz);
      if (!p.ok) continue;
      visit(set, k, l, grasp, p);
    }
  }
}

// solve_spatial_true_lever (spatial_max_psi's and min_force's solve since the true-lever work of
// issue #18) on the same cases with soft torsion, against the torsion rounds above (the table's
// solver). Its forces are not pinned: with torsion the maximisers are not unique and the rounds'
// are not the true problem's. What is unique and checked instead:
// - feasibility: the same verdict as the rounds (its phase I and theirs start alike);
// - every answer inside the true cones at its own depths (cone_violation_n <= 0, not a
//   tolerance: the barrier keeps every iterate strictly inside), the bounds and equilibrium
//   (1e-12: x = x_p + Z y);
// - max-Psi: Psi no lower than the rounds' (their answer is feasible for the true problem) by
//   more than 1e-8 of it (each solve's gap is 1e-9 of the Psi scale), and above it on some cases
//   (the rounds are conservative: counted, and more than none);
// - min-force: total normal force no larger than the rounds' + 1e-7 f_max (theirs is feasible).
TEST(SpatialPlansRegression, TrueLeverIsNoWorseThanTheRoundsAndFeasible) {
  const SpatialInnerSolver inner = [](const SpatialForceProblem& q, SpatialObjective o,
                                      const SpatialForces* s) {
    return solve_spatial_barrier(q, o, s);
  };
  int higher = 0, solved = 0;
  for_each_regression_problem([&](int set, int k, const SpatialForceLimits& l,
                                  const SpatialGraspResult& grasp,
                                  const SpatialForceProblemResult& p) {
    for (const SpatialObjective o : {SpatialObjective::kMaxPsi, SpatialObjective::kMinForce}) {
      SCOPED_TRACE(testing::Message() << "set " << set << ", draw " << k << ", "
                                      << (o == SpatialObjective::kMaxPsi ? "max-Psi" : "min"));
      const SpatialSolveResult rounds = solve_spatial_forces(p.problem, o, false, inner);
      const SpatialSolveResult exact = solve_spatial_true_lever(p.problem, o, false);
      ASSERT_EQ(exact.feasible, rounds.feasible) << exact.reason << " / " << rounds.reason;
      if (!exact.feasible) continue;
      ++solved;
      double total_exact = 0.0, total_rounds = 0.0;
      for (int i = 0; i < grasp.grasp.contact_count; ++i) {
        const int v = grasp.grasp.normal_var(i);
        EXPECT_LE(cone_violation_n(grasp.grasp, exact.x, i, l.mu, l.stiffness_N_per_m2, l.radius_m),
                  0.0);
        EXPECT_GE(exact.x(v), l.n_min);
        EXPECT_LE(exact.x(v), l.f_max);
        total_exact += exact.x(v);
        total_rounds += rounds.x(v);
      }
      EXPECT_LE(spatial_equilibrium_residual(grasp.grasp, exact.x), 1e-12);
      if (o == SpatialObjective::kMaxPsi) {
        EXPECT_GE(exact.psi_m_rad, rounds.psi_m_rad - 1e-8 * std::abs(rounds.psi_m_rad));
        if (exact.psi_m_rad > rounds.psi_m_rad + 1e-6 * std::abs(rounds.psi_m_rad)) ++higher;
      } else {
        EXPECT_LE(total_exact, total_rounds + 1e-7 * l.f_max);
      }
    }
  });
  EXPECT_GT(higher, 0);
  std::printf("true lever: %d feasible plans, max-Psi above the rounds by > 1e-6 on %d\n", solved,
              higher);
}

// The true-lever tie-break's primal-dual path (solve_spatial_true_lever) against the barrier's
// centrings alone (SpatialSolveOptions::primal_dual = false), from the same max-Psi answer and
// floor (spatial_tie_break_floor), on the cases above with soft torsion: both end at the central
// point of the same t_final, so Psi agrees to 1e-9 relative and the total normal force, the
// objective, to 1e-9 f_max (measured: 3.9e-11). The forces themselves only to 1e-3 f_max
// (measured 3.9e-4): the least totals form a face, along which the objective is flat and the
// barrier's pull at t_final ~1e10 too weak to fix the point to the last digits of either path.
TEST(SpatialPlansRegression, TrueLeverTieBreakEndsWhereTheClassicPathEnds) {
  int compared = 0;
  double worst_total = 0.0, worst_force = 0.0;
  for_each_regression_problem([&](int set, int k, const SpatialForceLimits& l,
                                  const SpatialGraspResult& grasp,
                                  const SpatialForceProblemResult& p) {
    SCOPED_TRACE(testing::Message() << "set " << set << ", draw " << k);
    SpatialForceProblem exact = p.problem;
    exact.exact_lever = true;
    // Only where the one solve is the answer (else both run the torsion rounds' tie-break).
    const SpatialSolveResult one = solve_spatial_barrier(exact, SpatialObjective::kMaxPsi);
    if (!one.feasible || !one.converged) return;
    bool inside = true;
    for (int i = 0; i < grasp.grasp.contact_count; ++i) {
      inside = inside &&
               cone_violation_n(grasp.grasp, one.x, i, l.mu, l.stiffness_N_per_m2, l.radius_m) <=
                   1e-12 * std::max(1.0, one.x(grasp.grasp.normal_var(i)));
    }
    if (!inside) return;
    const SpatialSolveResult fast =
        solve_spatial_true_lever(p.problem, SpatialObjective::kMaxPsi, true);
    SpatialForceProblem q = exact;
    q.psi_floor = spatial_tie_break_floor(exact, one.psi_m_rad);
    SpatialSolveOptions centrings;
    centrings.primal_dual = false;
    const SpatialSolveResult classic =
        solve_spatial_barrier(q, SpatialObjective::kMinForce, &one.x, centrings);
    ASSERT_TRUE(classic.feasible && classic.converged) << classic.reason;
    ASSERT_TRUE(fast.feasible && fast.converged) << fast.reason;
    ++compared;
    EXPECT_GE(fast.psi_m_rad, q.psi_floor);
    EXPECT_NEAR(fast.psi_m_rad, classic.psi_m_rad, 1e-9 * std::abs(classic.psi_m_rad));
    double total_fast = 0.0, total_classic = 0.0;
    for (int i = 0; i < grasp.grasp.contact_count; ++i) {
      total_fast += fast.x(grasp.grasp.normal_var(i));
      total_classic += classic.x(grasp.grasp.normal_var(i));
    }
    worst_total = std::max(worst_total, std::abs(total_fast - total_classic) / l.f_max);
    worst_force = std::max(worst_force, (fast.x - classic.x).cwiseAbs().maxCoeff() / l.f_max);
    EXPECT_NEAR(total_fast, total_classic, 1e-9 * l.f_max);
    EXPECT_LE((fast.x - classic.x).cwiseAbs().maxCoeff(), 1e-3 * l.f_max);
  });
  EXPECT_GT(compared, 20);
  std::printf("tie-break: %d plans compared, worst total difference %.3g of f_max, force %.3g\n",
              compared, worst_total, worst_force);
}

// The min-force stage (primal-dual since issue #18) against a closed form: three contacts 120
// degrees apart around a vertical cylinder of radius 30 mm, normals towards the axis, the centre
// of mass on the axis at the contacts' height, gravity along -z. By symmetry each finger carries
// W / 3 by vertical friction (no moment about any axis is left), and the least normal force that
// keeps it inside its cone is n = W / (3 mu), so the least total is W / mu, the normal forces
// cancel in the plane, and no torsion is needed. With and without the torsion term, and with
// n_min above W / (3 mu) (then n_i = n_min: the lower bound binds).
TEST(SpatialPlansRegression, MinForceOnASymmetricGraspIsWeightOverMu) {
  const double radius = 0.03, height = 0.028, mass = 0.2, g = 9.81, mu = 0.5;
  std::vector<Eigen::Vector3d> p, n;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a), height);
    n.emplace_back(-std::cos(a), -std::sin(a), 0.0);
  }
  const double weight = mass * g;
  const std::vector<Eigen::Vector3d> xyz = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};
  const SpatialInnerSolver inner = [](const SpatialForceProblem& q, SpatialObjective o,
                                      const SpatialForces* s) {
    return solve_spatial_barrier(q, o, s);
  };
  for (const bool torsion : {false, true}) {
    for (const double n_min : {0.01, 2.0}) {
      SCOPED_TRACE(testing::Message() << "torsion " << torsion << ", n_min " << n_min);
      const SpatialGraspResult grasp =
          make_spatial_grasp(p, n, torsion, mass, {0, 0, height}, {0, 0, -g});
      ASSERT_TRUE(grasp.ok) << grasp.reason;
      SpatialForceLimits limits;
      limits.mu = mu;
      limits.n_min = n_min;
      const SpatialForceProblemResult problem =
          make_spatial_force_problem(grasp.grasp, limits, 0.25, xyz);
      ASSERT_TRUE(problem.ok) << problem.reason;
      // The torsion rounds and (with torsion) the true-lever solve: no torsion is needed here,
      // so both reach the same closed form.
      for (const bool true_lever : {false, true}) {
        const SpatialSolveResult r =
            true_lever
                ? solve_spatial_true_lever(problem.problem, SpatialObjective::kMinForce, false)
                : solve_spatial_forces(problem.problem, SpatialObjective::kMinForce, false, inner);
        ASSERT_TRUE(r.feasible) << r.reason;
        EXPECT_TRUE(r.converged);
        const double expected = std::max(n_min, weight / (3.0 * mu));  // 1.308 N, or n_min
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(r.x(grasp.grasp.normal_var(i)), expected, 1e-7 * limits.f_max);
          EXPECT_LE(
              cone_violation_n(grasp.grasp, r.x, i, mu, limits.stiffness_N_per_m2, limits.radius_m),
              1e-9);
        }
        EXPECT_LE(spatial_equilibrium_residual(grasp.grasp, r.x), 1e-12);
      }
    }
  }
}

// The tie-break on the thinnest of the table's sets (seed set 0, draw 19, no torsion): with the
// floor at 1e-9 of Psi's scale the barrier stopped where the Psi row's cancellation left no
// digits, at 7.56 N in total (the table's reference) or 7.77 N (the same centrings after the
// session-11 rewrite), while the set's least total is 2.14 N. Independent check: the least total
// with a floor 100x lower (Psi* less 1e-6 of the scale: a wider set, so a least total no larger),
// by the centrings alone; the tie-break's must lie within 1e-4 N above it (a floor 1e-8 lower than
// Psi* costs the least total by estimate 1e-5 N here; measured 2.1407166 vs 2.1406532 N).
TEST(SpatialPlansRegression, TieBreakReachesTheLeastTotalOnAThinSet) {
  const std::vector<RandomSpatialGrasp> draws = regression_draws(0);
  const RandomSpatialGrasp& g = draws[19];
  const SpatialForceLimits l = regression_limits(0);
  const std::vector<Eigen::Vector3d> xyz = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};
  const SpatialGraspResult grasp =
      make_spatial_grasp(g.p_OC, g.n_hat, false, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
  ASSERT_TRUE(grasp.ok) << grasp.reason;
  const SpatialForceProblemResult p = make_spatial_force_problem(grasp.grasp, l, 0.25, xyz);
  ASSERT_TRUE(p.ok) << p.reason;
  const SpatialSolveResult tied =
      solve_spatial_true_lever(p.problem, SpatialObjective::kMaxPsi, true);
  ASSERT_TRUE(tied.feasible && tied.converged) << tied.reason;
  const SpatialSolveResult best = solve_spatial_barrier(p.problem, SpatialObjective::kMaxPsi);
  ASSERT_TRUE(best.feasible && best.converged) << best.reason;
  SpatialForceProblem wide = p.problem;
  wide.psi_floor =
      best.psi_m_rad - 1e-6 * std::max(std::abs(best.psi_m_rad), spatial_psi_scale(p.problem));
  SpatialSolveOptions centrings;
  centrings.primal_dual = false;
  const SpatialSolveResult least =
      solve_spatial_barrier(wide, SpatialObjective::kMinForce, &best.x, centrings);
  ASSERT_TRUE(least.feasible && least.converged) << least.reason;
  const auto total = [&](const SpatialForces& x) {
    double sum = 0.0;
    for (int i = 0; i < grasp.grasp.contact_count; ++i) sum += x(grasp.grasp.normal_var(i));
    return sum;
  };
  EXPECT_GE(tied.psi_m_rad, spatial_tie_break_floor(p.problem, best.psi_m_rad));
  EXPECT_GE(total(tied.x), total(least.x) - 1e-9 * l.f_max);
  EXPECT_LE(total(tied.x), total(least.x) + 1e-4);
  EXPECT_LT(total(tied.x), 0.5 * total(best.x));  // the max-Psi answer presses 7.82 N
  ::testing::Test::RecordProperty("tie_break_total_n", std::to_string(total(tied.x)));
  ::testing::Test::RecordProperty("wide_floor_least_total_n", std::to_string(total(least.x)));
}

// The primal-dual stage does not stall on the benchmark's 64 prisms with soft torsion (seed
// 20261217, the default limits): with the multiplier clamp at 10x two min-force plans ran its
// 100 steps and fell back to the centrings (157 and 159 Newton steps a plan, the tie-broken
// max-Psi plans up to 185); now every min-force plan takes at most 60 and every tie-broken one
// at most 100 (measured: 37 and 83, the latter a plan whose tie-break's Cholesky failed and
// which the centrings finished), and the means are 22.3 and 49.8.
TEST(SpatialPlansRegression, PrimalDualStagesDoNotStallOnTheBenchmarksPrisms) {
  const std::vector<Eigen::Vector3d> xyz = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};
  int worst_min = 0, worst_tied = 0, plans = 0;
  for (const RandomSpatialGrasp& g :
       random_holdable_spatial_grasps(64, 20261217, {}, {0, 0, -9.81}, true)) {
    const SpatialGraspResult grasp =
        make_spatial_grasp(g.p_OC, g.n_hat, true, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
    ASSERT_TRUE(grasp.ok) << grasp.reason;
    const SpatialForceProblemResult p = make_spatial_force_problem(grasp.grasp, {}, 0.25, xyz);
    ASSERT_TRUE(p.ok) << p.reason;
    const SpatialSolveResult least =
        solve_spatial_true_lever(p.problem, SpatialObjective::kMinForce, false);
    const SpatialSolveResult tied =
        solve_spatial_true_lever(p.problem, SpatialObjective::kMaxPsi, true);
    ASSERT_TRUE(least.feasible && least.converged && tied.feasible && tied.converged);
    worst_min = std::max(worst_min, least.newton_steps);
    worst_tied = std::max(worst_tied, tied.newton_steps);
    ++plans;
  }
  EXPECT_EQ(plans, 64);
  EXPECT_LE(worst_min, 60);
  EXPECT_LE(worst_tied, 100);
  ::testing::Test::RecordProperty("worst_min_force_steps", worst_min);
  ::testing::Test::RecordProperty("worst_tie_break_steps", worst_tied);
  std::printf("worst Newton steps a plan: min-force %d, tie-broken max-Psi %d\n", worst_min,
              worst_tied);
}

}  // namespace
}  // namespace graspkit::mechanics
