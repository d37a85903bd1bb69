// ipopt_max_psi and nlopt_max_psi: the max-Psi problem (graspkit/mechanics/max_psi_problem.hpp)
// solved by two general solvers, loaded as plugins exactly as a pipeline loads them.
//
// What is checked, and the tolerances:
// - the paper case reaches the closed-form optimum (finger 2 at f_max binds);
// - every feasible plan satisfies the constraints to 1e-9 (fill_force_plan's diagnostics);
// - the two solvers agree on Psi to 1e-6 relative on 200 seeded random planar triples, and
//   cases where only one of them finds a feasible plan are counted and printed (fewer random
//   cases under AddressSanitizer: see kRandomCases);
// - problems without force closure end as kInfeasible/kFailed with a reason, in bounded time;
// - tie_break least_force presses no harder than none at the same Psi; warm_start pinv_polygon
//   reaches the same Psi.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../../support/sanitizer.hpp"
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/config/problem_config.hpp"

namespace graspkit {
namespace {

const char* const kSolvers[] = {"ipopt_max_psi", "nlopt_max_psi"};

// The tie_break value that skips the second solve: ipopt calls it central (its barrier's own
// secondary goal), nlopt none.
const char* single_solve(const char* solver) {
  return std::string(solver) == "ipopt_max_psi" ? "central" : "none";
}

// Sec. 6 of the paper: finger 2 (p.n = -0.0137 m) at f_max = 5 N binds, so
// Psi* = 2 sin(phi) sqrt(f_max / k_e) + 2 (phi - sin phi)(r + 0.0137).
const double kPaperPsi =
    2 * std::sin(0.25) * std::sqrt(5 / 4.2e5) + 2 * (0.25 - std::sin(0.25)) * (0.012 + 0.0137);

// Constraint acceptance, relative (to f_max for forces): what fill_force_plan enforces, and
// three orders of magnitude above the solvers' own tolerances (1e-10 N Ipopt, 1e-12 N NLopt).
constexpr double kConstraintRel = 1e-9;
// Two solvers on one convex problem: both reach the unique optimal value; 1e-6 is the agreement
// promised with exact_max_psi, and leaves room for Ipopt's interior-point gap (~1e-10 relative).
constexpr double kAgreeRel = 1e-6;
// The tie-break keeps Psi to s* - 1e-9 |s*| by definition; the least-force plan then has Psi
// exactly there (its binding fingers sit on that bound).

const PluginLoader& loader() {
  // Default options: GRASPKIT_PLUGIN_PATH (emptied by the test properties), then the build tree.
  static const PluginLoader instance{LoaderOptions{}};
  return instance;
}

using With = std::map<std::string, ParamValue>;

// Random cases per test, fewer from the same seeded generators under AddressSanitizer: Ipopt
// takes about 5 ms a solve (ten times that under ASan, mostly MUMPS's large allocations going
// through ASan's allocator), which made these tests the longest of the asan run with
// PlannerComparison. ASan looks for memory errors, which a quarter to a third of the cases
// exercise as all of them do; the statistics (agreement, feasibility, counts printed) come from
// the default build's full counts. The count thresholds scale with the counts: agree >= 1/4 both
// feasible (108 of 200 are), least_force >= 1/4 compared, warm_start >= 1/8 warm-started.
struct RandomCases {
  int agree, least_force, warm_start;
};
constexpr RandomCases kRandomCases =
    test::kSanitized ? RandomCases{50, 20, 16} : RandomCases{200, 60, 40};

std::shared_ptr<ForceDistributor> make(const std::string& name, const With& with = {}) {
  const ClassInfo info = loader().load_class(name);
  Params params;
  for (const ParamInfo& p : info.params) params.set(p.name, parse_default(p));
  for (const auto& [key, value] : with) params.set(key, value);
  return loader().create<ForceDistributor>(name, params);
}

ParamValue text(const char* s) { return ParamValue(std::string(s)); }

double psi(const ForcePlan& plan) { return plan.diagnostics.at("psi_m_rad"); }
double total_normal(const ForcePlan& plan) {
  double sum = 0;
  for (double n : plan.normal_n) sum += n;
  return sum;
}

void expect_constraints_hold(const ForcePlan& plan, double f_max, const std::string& what) {
  EXPECT_LE(plan.diagnostics.at("equilibrium_residual_rel"), kConstraintRel) << what;
  EXPECT_LE(plan.diagnostics.at("friction_violation_n"), kConstraintRel * f_max) << what;
  EXPECT_LE(plan.diagnostics.at("bound_violation_n"), kConstraintRel * f_max) << what;
  ASSERT_EQ(plan.normal_n.size(), 3u) << what;
  EXPECT_EQ(plan.tangential_n.size(), 3u) << what;
  EXPECT_EQ(plan.force_O_n.size(), 3u) << what;
}

struct Case {
  GraspProblem problem;
  ContactSet contacts;
};

Contact contact(double x, double y, double nx, double ny, double z = 0.0) {
  Contact c;
  c.p_OC = {x, y, z};
  c.n_hat_O = Eigen::Vector3d(nx, ny, 0).normalized();
  return c;
}

Case paper_case() {
  Case c;
  c.problem.fingertip = {0.012, 4.2e5};
  c.problem.friction = 0.5;
  c.problem.f_max_n = 5.0;
  c.problem.phi_rad = 0.25;
  c.problem.contact_height_m = 0.028;
  c.contacts.contacts = {contact(0.0120, -0.0180, -0.663, 0.749, 0.028),
                         contact(-0.0137, -0.00130, 1, 0, 0.028),
                         contact(0.00172, 0.0193, 0, -1, 0.028)};
  return c;
}

// A random convex polygon (vertices on an ellipse, counter-clockwise, the object origin near
// its middle) with one contact on each of three distinct edges, inward edge normals, and random
// friction, f_max, phi and fingertip. Such triples are often, not always, force closure.
Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const int k = 3 + static_cast<int>(rng() % 6);  // 3..8 vertices
  std::vector<double> angle(k);
  for (double& a : angle) a = in(0, 2 * std::numbers::pi);
  std::sort(angle.begin(), angle.end());
  const double ax = in(0.015, 0.05), ay = in(0.015, 0.05);
  const Eigen::Vector2d centre(in(-0.005, 0.005), in(-0.005, 0.005));
  std::vector<Eigen::Vector2d> v;
  for (double a : angle) v.push_back(centre + Eigen::Vector2d(ax * std::cos(a), ay * std::sin(a)));
  std::vector<int> edges(k);
  for (int e = 0; e < k; ++e) edges[e] = e;
  std::shuffle(edges.begin(), edges.end(), rng);
  Case c;
  c.problem.fingertip = {in(0.008, 0.015), 4.2e5 * in(0.5, 2.0)};
  c.problem.friction = in(0.2, 1.0);
  c.problem.f_max_n = in(1.0, 10.0);
  c.problem.phi_rad = in(0.1, 0.5);
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector2d a = v[edges[j]], b = v[(edges[j] + 1) % k];
    const Eigen::Vector2d p = a + in(0.1, 0.9) * (b - a);
    const Eigen::Vector2d n(-(b - a).y(), (b - a).x());  // left of a CCW edge = inward
    c.contacts.contacts.push_back(contact(p.x(), p.y(), n.x(), n.y()));
  }
  return c;
}

PlanResult plan_paper_config(const std::vector<std::string>& overrides) {
  const Config config = Config::load_file(
      std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml", overrides);
  const PluginLoader pipeline_loader(loader_options(config));
  return Pipeline(config, pipeline_loader).plan();
}

TEST(MaxPsiSolvers, PaperConfigReachesTheClosedFormOptimum) {
  for (const char* solver : kSolvers) {
    // One solve (tie_break none / central): the max-Psi solve alone must be optimal to 1e-9.
    const PlanResult none =
        plan_paper_config({std::string("stages.forces.plugin=") + solver,
                           std::string("stages.forces.with.tie_break=") + single_solve(solver)});
    ASSERT_TRUE(none.feasible) << solver << ": " << none.reason;
    EXPECT_EQ(none.forces.method_used, solver);
    EXPECT_GE(psi(none.forces), kPaperPsi * (1 - 1e-9)) << solver;
    EXPECT_LE(psi(none.forces), kPaperPsi * (1 + 1e-9)) << solver;  // and not above it
    expect_constraints_hold(none.forces, 5.0, solver);
    EXPECT_NEAR(none.forces.normal_n[1], 5.0, 1e-9 * 5.0) << solver << ": finger 2 binds";
    EXPECT_EQ(none.forces.diagnostics.at("solves"), 1.0);

    // tie_break least_force: the second solve gives away kTieBreakSlackRel (1e-10) of Psi by
    // definition, so Psi lies within 1e-10 (slack) + 1e-9 (solver) of the closed form.
    const PlanResult least = plan_paper_config({std::string("stages.forces.plugin=") + solver,
                                                "stages.forces.with.tie_break=least_force"});
    ASSERT_TRUE(least.feasible) << solver << ": " << least.reason;
    EXPECT_GE(psi(least.forces), kPaperPsi * (1 - kTieBreakSlackRel - 1e-9)) << solver;
    EXPECT_LE(psi(least.forces), kPaperPsi * (1 + 1e-9)) << solver;
    expect_constraints_hold(least.forces, 5.0, solver);
    EXPECT_EQ(least.forces.diagnostics.at("solves"), 2.0);
    EXPECT_LE(total_normal(least.forces), total_normal(none.forces) + 1e-6) << solver;
    EXPECT_GT(least.forces.iterations, 0) << solver;
    EXPECT_FALSE(least.forces.solver_status.empty()) << solver;
    // The index stage recomputes Psi from the forces: the same number.
    ASSERT_TRUE(least.index.has_value());
    EXPECT_NEAR(least.index->scalars.at("psi"), psi(least.forces), 1e-12 * kPaperPsi) << solver;
  }
}

TEST(MaxPsiSolvers, SolverStatusIsTheSolversOwnCode) {
  const Case c = paper_case();
  EXPECT_EQ(make("ipopt_max_psi")->distribute(c.problem, c.contacts).solver_status,
            "Solve_Succeeded");
  const ForcePlan nlopt = make("nlopt_max_psi")->distribute(c.problem, c.contacts);
  // NLopt's result codes as nlopt_result_to_string spells them.
  EXPECT_TRUE(nlopt.solver_status.starts_with("FTOL_REACHED") ||
              nlopt.solver_status.starts_with("XTOL_REACHED") ||
              nlopt.solver_status.starts_with("SUCCESS") ||
              nlopt.solver_status.starts_with("ROUNDOFF_LIMITED"))
      << nlopt.solver_status;
}

TEST(MaxPsiSolvers, IpoptIsSilentByDefault) {
  const Case c = paper_case();
  const auto ipopt = make("ipopt_max_psi");
  testing::internal::CaptureStdout();
  const ForcePlan plan = ipopt->distribute(c.problem, c.contacts);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(plan.status, StageStatus::kOk);
  EXPECT_EQ(out, "");  // neither the banner nor the iteration log
}

TEST(MaxPsiSolvers, AgreeOnRandomForceClosureTriples) {
  const auto ipopt = make("ipopt_max_psi");
  const auto nlopt = make("nlopt_max_psi");
  std::mt19937_64 rng(20240611);
  int both = 0, neither = 0, ipopt_only = 0, nlopt_only = 0, disagree_psi = 0;
  double worst = 0;
  for (int trial = 0; trial < kRandomCases.agree; ++trial) {
    const Case c = random_case(rng);
    const ForcePlan a = ipopt->distribute(c.problem, c.contacts);
    const ForcePlan b = nlopt->distribute(c.problem, c.contacts);
    const std::string what = "trial " + std::to_string(trial);
    const bool ok_a = a.status == StageStatus::kOk, ok_b = b.status == StageStatus::kOk;
    if (!ok_a) {
      EXPECT_FALSE(a.reason.empty()) << what;
    }
    if (!ok_b) {
      EXPECT_FALSE(b.reason.empty()) << what;
    }
    if (ok_a) expect_constraints_hold(a, c.problem.f_max_n, what + " ipopt");
    if (ok_b) expect_constraints_hold(b, c.problem.f_max_n, what + " nlopt");
    if (ok_a && ok_b) {
      ++both;
      const double rel = std::abs(psi(a) - psi(b)) / std::max(std::abs(psi(a)), std::abs(psi(b)));
      worst = std::max(worst, rel);
      if (rel > kAgreeRel) ++disagree_psi;
      EXPECT_LE(rel, kAgreeRel) << what << ": ipopt " << psi(a) << ", nlopt " << psi(b);
    } else if (ok_a || ok_b) {
      (ok_a ? ipopt_only : nlopt_only) += 1;
      std::cout << "feasibility disagreement, " << what << ": ipopt " << to_string(a.status) << " ("
                << a.solver_status << ") " << a.reason << "; nlopt " << to_string(b.status) << " ("
                << b.solver_status << ") " << b.reason << "\n";
    } else {
      ++neither;
    }
  }
  std::cout << "random triples: both feasible " << both << ", neither " << neither
            << ", only ipopt " << ipopt_only << ", only nlopt " << nlopt_only
            << ", Psi disagreements " << disagree_psi << ", worst relative Psi difference " << worst
            << "\n";
  RecordProperty("both_feasible", both);
  RecordProperty("feasibility_disagreements", ipopt_only + nlopt_only);
  // Enough force-closure cases to mean something, and no feasibility disagreement: both
  // solvers see the same convex feasible set.
  EXPECT_GE(both, kRandomCases.agree / 4);
  EXPECT_EQ(ipopt_only + nlopt_only, 0);
}

TEST(MaxPsiSolvers, LeastForceTieBreakPressesNoHarder) {
  std::mt19937_64 rng(7);
  for (const char* solver : kSolvers) {
    const auto least = make(solver, {{"tie_break", text("least_force")}});
    const auto none = make(solver, {{"tie_break", text(single_solve(solver))}});
    int compared = 0;
    for (int trial = 0; trial < kRandomCases.least_force; ++trial) {
      const Case c = trial == 0 ? paper_case() : random_case(rng);
      const ForcePlan a = least->distribute(c.problem, c.contacts);
      const ForcePlan b = none->distribute(c.problem, c.contacts);
      if (a.status != StageStatus::kOk || b.status != StageStatus::kOk) continue;
      ++compared;
      const std::string what = std::string(solver) + " trial " + std::to_string(trial);
      EXPECT_NEAR(psi(a), psi(b), kAgreeRel * std::abs(psi(b))) << what;
      EXPECT_LE(total_normal(a), total_normal(b) + 1e-6) << what;
      EXPECT_EQ(a.diagnostics.at("solves"), 2.0) << what;
      EXPECT_TRUE(a.reason.empty()) << what << ": " << a.reason;  // the tie-break solve worked
    }
    EXPECT_GE(compared, kRandomCases.least_force / 4) << solver;
  }
}

TEST(MaxPsiSolvers, PinvPolygonWarmStartReachesTheSamePsi) {
  std::mt19937_64 rng(11);
  for (const char* solver : kSolvers) {
    const auto cold = make(solver);
    const auto warm = make(solver, {{"warm_start", text("pinv_polygon")}});
    int warm_started = 0;
    for (int trial = 0; trial < kRandomCases.warm_start; ++trial) {
      const Case c = trial == 0 ? paper_case() : random_case(rng);
      const ForcePlan a = cold->distribute(c.problem, c.contacts);
      const ForcePlan b = warm->distribute(c.problem, c.contacts);
      const std::string what = std::string(solver) + " trial " + std::to_string(trial);
      ASSERT_EQ(a.status, b.status) << what << ": " << a.reason << " / " << b.reason;
      if (a.status != StageStatus::kOk) continue;
      EXPECT_EQ(a.diagnostics.at("warm_started"), 0.0);
      warm_started += b.diagnostics.at("warm_started") == 1.0;
      if (trial == 0) {
        EXPECT_EQ(b.diagnostics.at("warm_started"), 1.0) << what;
      }
      EXPECT_NEAR(psi(a), psi(b), kAgreeRel * std::abs(psi(a))) << what;
    }
    EXPECT_GE(warm_started, kRandomCases.warm_start / 8) << solver;
  }
}

// Problems with no balanced force set inside the cones and [n_min, f_max].
std::vector<std::pair<std::string, Case>> infeasible_cases() {
  std::vector<std::pair<std::string, Case>> cases;
  Case base;
  base.problem.f_max_n = 5.0;
  base.problem.friction = 0.5;
  // All normals parallel: three contacts on the bottom edge of a square, every n_i pushes +y
  // and friction acts only along x.
  Case parallel = base;
  parallel.contacts.contacts = {contact(-0.01, -0.02, 0, 1), contact(0.0, -0.02, 0, 1),
                                contact(0.01, -0.02, 0, 1)};
  cases.emplace_back("all normals parallel", parallel);
  // Two contacts on one side (the bottom) and one on the left: y balance needs
  // |t_3| = n_1 + n_2 <= mu n_3, x balance needs n_3 = t_1 + t_2 <= mu (n_1 + n_2): only for
  // mu >= 1.
  Case one_side = base;
  one_side.contacts.contacts = {contact(-0.005, -0.02, 0, 1), contact(0.01, -0.02, 0, 1),
                                contact(-0.02, 0.0, 1, 0)};
  cases.emplace_back("two contacts on one side", one_side);
  // mu = 0 on the paper's triangle: the three lines of action do not meet in one point, so the
  // moment cannot balance with normal forces alone.
  Case frictionless = paper_case();
  frictionless.problem.friction = 0.0;
  cases.emplace_back("mu = 0", frictionless);
  return cases;
}

TEST(MaxPsiSolvers, NoForceClosureIsInfeasibleInBoundedTime) {
  for (const char* solver : kSolvers) {
    const auto plugin = make(solver);
    for (const auto& [name, c] : infeasible_cases()) {
      const auto start = std::chrono::steady_clock::now();
      const ForcePlan plan = plugin->distribute(c.problem, c.contacts);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string what = std::string(solver) + ", " + name;
      EXPECT_NE(plan.status, StageStatus::kOk) << what;
      EXPECT_FALSE(plan.reason.empty()) << what;
      EXPECT_FALSE(plan.solver_status.empty()) << what;
      EXPECT_EQ(plan.method_used, solver) << what;
      // max_iter 200 / max_eval 2000 on a 7-variable problem: well under a second (generous
      // for a loaded machine; a typical infeasible case takes a few milliseconds).
      EXPECT_LT(seconds, 2.0) << what;
      std::cout << what << ": " << to_string(plan.status) << ", " << plan.solver_status << ", "
                << plan.reason << "\n";
    }
  }
}

TEST(MaxPsiSolvers, PlanarCheckAndBadBoundsAreInfeasibleWithAReason) {
  for (const char* solver : kSolvers) {
    const auto plugin = make(solver);
    Case two = paper_case();
    two.contacts.contacts.pop_back();
    ForcePlan plan = plugin->distribute(two.problem, two.contacts);
    EXPECT_EQ(plan.status, StageStatus::kInfeasible) << solver;
    EXPECT_NE(plan.reason.find("planar 3-finger"), std::string::npos) << plan.reason;

    Case tilted = paper_case();
    tilted.contacts.contacts[0].p_OC.z() += 1e-3;  // not at one height
    plan = plugin->distribute(tilted.problem, tilted.contacts);
    EXPECT_EQ(plan.status, StageStatus::kInfeasible) << solver;
    EXPECT_FALSE(plan.reason.empty());

    // n_min above f_max: checked before any solve.
    const auto strict = make(solver, {{"n_min", 6.0}});
    const Case c = paper_case();
    plan = strict->distribute(c.problem, c.contacts);
    EXPECT_EQ(plan.status, StageStatus::kInfeasible) << solver;
    EXPECT_NE(plan.reason.find("n_min"), std::string::npos) << plan.reason;
  }
}

TEST(MaxPsiSolvers, IterationLimitIsAFailureNotAnException) {
  const Case c = paper_case();
  const ForcePlan ipopt =
      make("ipopt_max_psi", {{"max_iter", std::int64_t{2}}})->distribute(c.problem, c.contacts);
  EXPECT_EQ(ipopt.status, StageStatus::kFailed);
  EXPECT_EQ(ipopt.solver_status, "Maximum_Iterations_Exceeded");
  EXPECT_FALSE(ipopt.reason.empty());
  const ForcePlan nlopt =
      make("nlopt_max_psi", {{"max_eval", std::int64_t{2}}})->distribute(c.problem, c.contacts);
  EXPECT_NE(nlopt.status, StageStatus::kOk);
  EXPECT_FALSE(nlopt.reason.empty());
  EXPECT_LE(nlopt.iterations, 2);
}

}  // namespace
}  // namespace graspkit
