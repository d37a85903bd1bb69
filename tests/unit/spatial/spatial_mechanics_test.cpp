// The spatial contact model, index and force solver (mechanics/spatial_*.hpp) on their own.
//
// What is checked, and the tolerances:
// - the tangent frame: orthonormal, right-handed, and for a horizontal normal the paper's planar
//   tangent with t2 = +z (exact up to rounding, 1e-15);
// - the torsion lever against its formula at hand-computed depths;
// - the closed form of Phi_{i,a} against a numerical integral of r - d_i(theta) (composite
//   Simpson, 2000 intervals: error ~ phi^5 / n^4 ~ 1e-17, so 1e-12 relative is the check);
// - the planar limit: axes [z] and a horizontal normal give the paper's Eq. 11 (contact_margin)
//   to 1e-12 relative, on the paper case and 100 random planar contacts;
// - the force solver's planar limit: the paper problem without gravity and torsion gives
//   exact_max_psi's Psi to 1e-7 relative (the barrier's gap is 1e-9 of the Psi scale);
// - 200 seeded random spatial grasps with gravity and soft torsion: equilibrium residual
//   <= 1e-9, every cone (with the torsion lever at the planned depth) and bound held to 1e-9 N,
//   max-Psi's Psi >= min-force's, min-force's total force <= max-Psi's (fewer under ASan);
// - bad input: too few contacts, a normal that is not unit, a wrench no contact can balance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "../../support/sanitizer.hpp"
#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/mechanics/random_grasp.hpp"
#include "graspkit/mechanics/random_spatial_grasp.hpp"
#include "graspkit/mechanics/spatial_forces.hpp"

namespace graspkit::mechanics {
namespace {

const std::vector<Eigen::Vector3d> kZ = {Eigen::Vector3d::UnitZ()};
const std::vector<Eigen::Vector3d> kXYZ = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ()};

// The paper's Sec. 6 contacts, at the simulation's contact height.
std::vector<Eigen::Vector3d> paper_points() {
  return {{0.0120, -0.0180, 0.028}, {-0.0137, -0.00130, 0.028}, {0.00172, 0.0193, 0.028}};
}
std::vector<Eigen::Vector3d> paper_normals() {
  return {Eigen::Vector3d(-0.663, 0.749, 0).normalized(), {1, 0, 0}, {0, -1, 0}};
}

SpatialInnerSolver barrier() {
  return [](const SpatialForceProblem& p, SpatialObjective o, const SpatialForces* s) {
    return solve_spatial_barrier(p, o, s);
  };
}

TEST(TangentFrame, HorizontalNormalGivesThePlanarTangentAndUp) {
  const Eigen::Vector3d n = Eigen::Vector3d(-0.663, 0.749, 0).normalized();
  const TangentFrame f = tangent_frame(n);
  const Eigen::Vector2d planar = tangent_of(n.head<2>());
  EXPECT_NEAR(f.t1_hat.x(), planar.x(), 1e-15);
  EXPECT_NEAR(f.t1_hat.y(), planar.y(), 1e-15);
  EXPECT_NEAR(f.t1_hat.z(), 0.0, 1e-15);
  EXPECT_NEAR((f.t2_hat - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(TangentFrame, OrthonormalAndRightHandedEverywhereIncludingThePoles) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> normals = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 100; ++k)
    normals.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  for (const Eigen::Vector3d& n : normals) {
    const TangentFrame f = tangent_frame(n);
    EXPECT_NEAR(f.t1_hat.norm(), 1.0, 1e-14);
    EXPECT_NEAR(f.t2_hat.norm(), 1.0, 1e-14);
    EXPECT_NEAR(f.t1_hat.dot(n), 0.0, 1e-14);
    EXPECT_NEAR(f.t2_hat.dot(n), 0.0, 1e-14);
    EXPECT_NEAR((n.cross(f.t1_hat) - f.t2_hat).norm(), 0.0, 1e-14);
  }
}

TEST(TorsionLever, HertzianDiscRadius) {
  // dr = 2 mm on r = 12 mm: a = sqrt(0.002 * 0.022) = 6.633 mm, e = 3 pi / 16 * a.
  EXPECT_NEAR(torsion_lever_m(0.012, 0.002), 3 * std::numbers::pi / 16 * std::sqrt(0.002 * 0.022),
              1e-18);
  EXPECT_EQ(torsion_lever_m(0.012, 0.0), 0.0);
  EXPECT_EQ(torsion_lever_m(0.012, -1e-3), 0.0);
  // Beyond r the disc is the hemisphere's full section: a = r.
  EXPECT_NEAR(torsion_lever_m(0.012, 0.02), 3 * std::numbers::pi / 16 * 0.012, 1e-18);
}

double simpson(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double r, double dr,
               const Eigen::Vector3d& a, double phi) {
  constexpr int kIntervals = 2000;
  const double h = 2 * phi / kIntervals;
  double sum = 0.0;
  for (int k = 0; k <= kIntervals; ++k) {
    const double w = (k == 0 || k == kIntervals) ? 1 : (k % 2 ? 4 : 2);
    sum += w * spatial_depth_margin_at(p, n, r, dr, a, -phi + k * h);
  }
  return sum * h / 3;
}

TEST(SpatialMargin, ClosedFormMatchesTheIntegral) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d p(0.03 * g(rng), 0.03 * g(rng), 0.03 * g(rng));
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double r = 0.012, dr = 0.004 * u(rng), phi = 0.05 + 0.4 * u(rng);
    const std::vector<Eigen::Vector3d> axes = {a};
    const SpatialMarginTerms t = spatial_margin_terms(p, n, r, phi, axes);
    const double numeric = simpson(p, n, r, dr, a, phi);
    EXPECT_NEAR(t.gain * dr + t.offset, numeric, 1e-12 * std::max(1e-3, std::abs(numeric)));
  }
}

TEST(SpatialMargin, PlanarLimitIsEquation11) {
  std::mt19937 rng(3);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cases;
  for (int i = 0; i < 3; ++i) cases.emplace_back(paper_points()[i], paper_normals()[i]);
  for (int k = 0; k < 100; ++k) {
    const RandomPlanarGrasp g = random_planar_grasp(rng);
    const int i = k % 3;
    cases.emplace_back(Eigen::Vector3d(g.contacts.p_OC[i].x(), g.contacts.p_OC[i].y(), 0.05),
                       Eigen::Vector3d(g.contacts.n_hat[i].x(), g.contacts.n_hat[i].y(), 0.0));
  }
  for (const auto& [p, n] : cases) {
    for (double dr : {0.0, 0.001, 0.0034}) {
      const SpatialMarginTerms t = spatial_margin_terms(p, n, 0.012, 0.25, kZ);
      const double eq11 = contact_margin_phi(p.head<2>(), n.head<2>(), 0.012, dr, 0.25);
      EXPECT_NEAR(t.gain * dr + t.offset, eq11, 1e-12 * std::abs(eq11));
    }
  }
}

SpatialForceProblem problem_of(const std::vector<Eigen::Vector3d>& p,
                               const std::vector<Eigen::Vector3d>& n, bool torsion, double mass,
                               const Eigen::Vector3d& com, const std::vector<Eigen::Vector3d>& axes,
                               const Eigen::Vector3d& gravity = {0, 0, -9.81}) {
  const SpatialGraspResult g = make_spatial_grasp(p, n, torsion, mass, com, gravity);
  EXPECT_TRUE(g.ok) << g.reason;
  const SpatialForceProblemResult r = make_spatial_force_problem(g.grasp, {}, 0.25, axes);
  EXPECT_TRUE(r.ok) << r.reason;
  return r.problem;
}

TEST(SpatialForces, PlanarLimitGivesTheExactPlanarOptimum) {
  const SpatialForceProblem sp =
      problem_of(paper_points(), paper_normals(), false, 0.0, Eigen::Vector3d::Zero(), kZ);
  const SpatialSolveResult s = solve_spatial_forces(sp, SpatialObjective::kMaxPsi, true, barrier());
  ASSERT_TRUE(s.feasible) << s.reason;
  EXPECT_TRUE(s.converged);
  // The closed-form optimum of the paper case (finger 2 at f_max binds): see ipopt_nlopt_test.
  const double paper_psi =
      2 * std::sin(0.25) * std::sqrt(5 / 4.2e5) + 2 * (0.25 - std::sin(0.25)) * (0.012 + 0.0137);
  EXPECT_NEAR(s.psi_m_rad, paper_psi, 1e-7 * paper_psi);
  // The vertical components vanish: three non-collinear contacts cannot balance vertical forces
  // otherwise.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.x(3 * i + 2), 0.0, 1e-9);

  // And on random planar triples, against exact_max_psi's bisection.
  std::mt19937 rng(5);
  int compared = 0;
  for (const RandomPlanarGrasp& g :
       random_force_closure_grasps(test::kSanitized ? 20 : 100, 9, 0.5)) {
    std::vector<Eigen::Vector3d> p, n;
    for (int i = 0; i < 3; ++i) {
      p.emplace_back(g.contacts.p_OC[i].x(), g.contacts.p_OC[i].y(), 0.03);
      n.emplace_back(g.contacts.n_hat[i].x(), g.contacts.n_hat[i].y(), 0.0);
    }
    MaxPsiParams mp;
    const MaxPsiProblemResult planar = make_max_psi_problem(g.contacts, mp);
    ASSERT_TRUE(planar.ok);
    const MaxPsiResult exact = solve_max_psi_exact(planar.problem);
    const SpatialSolveResult ours =
        solve_spatial_forces(problem_of(p, n, false, 0.0, Eigen::Vector3d::Zero(), kZ),
                             SpatialObjective::kMaxPsi, false, barrier());
    ASSERT_EQ(exact.feasible, ours.feasible) << exact.reason << " / " << ours.reason;
    if (!exact.feasible) continue;
    ++compared;
    EXPECT_NEAR(ours.psi_m_rad, exact.psi_m_rad, 1e-6 * std::abs(exact.psi_m_rad));
  }
  EXPECT_GE(compared, test::kSanitized ? 15 : 80);
}

TEST(SpatialForces, RandomGraspsWithGravityAndTorsionHoldEveryConstraint) {
  SpatialForceLimits limits;
  const int count = test::kSanitized ? 40 : 200;
  const auto grasps = random_holdable_spatial_grasps(count, 42, limits, {0, 0, -9.81}, true);
  ASSERT_EQ(static_cast<int>(grasps.size()), count);
  int torsion_used = 0;
  for (const RandomSpatialGrasp& g : grasps) {
    const SpatialForceProblem p = problem_of(g.p_OC, g.n_hat, true, g.mass_kg, g.p_OBcm_m, kXYZ);
    const SpatialSolveResult best =
        solve_spatial_forces(p, SpatialObjective::kMaxPsi, true, barrier());
    const SpatialSolveResult least =
        solve_spatial_forces(p, SpatialObjective::kMinForce, false, barrier());
    ASSERT_TRUE(best.feasible) << best.reason;
    ASSERT_TRUE(least.feasible) << least.reason;
    double sum_best = 0, sum_least = 0;
    for (const SpatialSolveResult* r : {&best, &least}) {
      EXPECT_LE(spatial_equilibrium_residual(p.grasp, r->x), 1e-9);
      for (int i = 0; i < 3; ++i) {
        const double n = r->x(p.grasp.normal_var(i));
        EXPECT_LE(cone_violation_n(p.grasp, r->x, i, limits.mu, limits.stiffness_N_per_m2,
                                   limits.radius_m),
                  1e-9);
        EXPECT_GE(n, limits.n_min - 1e-9);
        EXPECT_LE(n, limits.f_max + 1e-9);
        (r == &best ? sum_best : sum_least) += n;
        if (std::abs(contact_torsion(p.grasp, r->x, i)) > 1e-6) ++torsion_used;
      }
    }
    EXPECT_GE(best.psi_m_rad, least.psi_m_rad - 1e-12);
    EXPECT_LE(sum_least, sum_best + 1e-9);
  }
  // The generator's objects are heavy enough that torsion carries load in some grasps.
  EXPECT_GT(torsion_used, 0);
}

TEST(SpatialForces, BadInputIsAReasonNotANumber) {
  const std::vector<Eigen::Vector3d> one = {{0, 0, 0}};
  EXPECT_FALSE(make_spatial_grasp(one, one, true, 0.0, {0, 0, 0}, {0, 0, 0}).ok);
  std::vector<Eigen::Vector3d> n = paper_normals();
  n[1] = {2, 0, 0};
  const SpatialGraspResult bad =
      make_spatial_grasp(paper_points(), n, true, 0.0, {0, 0, 0}, {0, 0, 0});
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.reason.find("contact 2"), std::string::npos) << bad.reason;
  // Two point contacts cannot resist the weight's moment about the line through them.
  const std::vector<Eigen::Vector3d> p2 = {{-0.02, 0, 0.05}, {0.02, 0, 0.05}};
  const std::vector<Eigen::Vector3d> n2 = {{1, 0, 0}, {-1, 0, 0}};
  const SpatialGraspResult two =
      make_spatial_grasp(p2, n2, false, 0.1, {0, 0.01, 0.05}, {0, 0, -9.81});
  ASSERT_TRUE(two.ok);
  const SpatialForceProblemResult r = make_spatial_force_problem(two.grasp, {}, 0.25, kXYZ);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("cannot balance"), std::string::npos) << r.reason;
  // With soft fingers the same pinch can hold a centred load.
  const SpatialGraspResult soft =
      make_spatial_grasp(p2, n2, true, 0.05, {0, 0, 0.05}, {0, 0, -9.81});
  const SpatialForceProblemResult ok = make_spatial_force_problem(soft.grasp, {}, 0.25, kXYZ);
  ASSERT_TRUE(ok.ok) << ok.reason;
  EXPECT_TRUE(
      solve_spatial_forces(ok.problem, SpatialObjective::kMinForce, false, barrier()).feasible);
}

TEST(SpatialForces, TooHeavyIsInfeasibleWithTheWeightInTheReason) {
  // mu = 0.5 and f_max = 5 N on three side contacts: the friction can carry at most 3 x 2.5 N.
  const SpatialForceProblem p = problem_of(paper_points(), paper_normals(), false, 1.0,
                                           Eigen::Vector3d(0.001, 0, 0.05), kXYZ);
  const SpatialSolveResult r =
      solve_spatial_forces(p, SpatialObjective::kMinForce, false, barrier());
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("weight (9.81 N)"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace graspkit::mechanics
