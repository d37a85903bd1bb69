// The spatial force planners (mechanics/spatial_forces.hpp, docs/spatial.md) on seeded random
// holdable prisms with gravity and soft torsion, and on the paper's contacts in the planar limit.
// scripts/bench reports medians and ratios to BM_Baseline_GraspMap (building one grasp map),
// measured in the same process; exact_max_psi (planar) runs beside them for scale.
// BM_IpoptMaxPsi: the ipopt_max_psi plugin (Ipopt as the inner solver of the same torsion loop)
// through the plugin loader, on the same prisms as GraspProblems (the defaults match the
// problems above: mu 0.5, f_max 5 N, phi 0.25, axes x, y, z, n_min 0.01 N).
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/mechanics/random_spatial_grasp.hpp"
#include "graspkit/mechanics/spatial_forces.hpp"

namespace gm = graspkit::mechanics;

namespace {

const std::vector<Eigen::Vector3d> kXYZ = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ()};

const std::vector<gm::SpatialForceProblem>& problems(bool torsion) {
  static const auto make = [](bool soft) {
    std::vector<gm::SpatialForceProblem> out;
    for (const gm::RandomSpatialGrasp& g :
         gm::random_holdable_spatial_grasps(64, 20261217, {}, {0, 0, -9.81}, soft)) {
      const gm::SpatialGraspResult grasp =
          gm::make_spatial_grasp(g.p_OC, g.n_hat, soft, g.mass_kg, g.p_OBcm_m, {0, 0, -9.81});
      out.push_back(gm::make_spatial_force_problem(grasp.grasp, {}, 0.25, kXYZ).problem);
    }
    return out;
  };
  static const std::vector<gm::SpatialForceProblem> soft = make(true), point = make(false);
  return torsion ? soft : point;
}

const gm::SpatialInnerSolver& barrier() {
  static const gm::SpatialInnerSolver inner =
      [](const gm::SpatialForceProblem& p, gm::SpatialObjective o, const gm::SpatialForces* s) {
        return gm::solve_spatial_barrier(p, o, s);
      };
  return inner;
}

void BM_Baseline_GraspMap(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> p = {
      {0.012, -0.018, 0.028}, {-0.0137, -0.0013, 0.028}, {0.00172, 0.0193, 0.028}};
  const std::vector<Eigen::Vector3d> n = {
      Eigen::Vector3d(-0.663, 0.749, 0).normalized(), {1, 0, 0}, {0, -1, 0}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::make_spatial_grasp(p, n, true, 0.05, {0, 0, 0.05}, {0, 0, -9.81}));
  }
}
BENCHMARK(BM_Baseline_GraspMap);

// The planners' solve: solve_spatial_true_lever (what spatial_max_psi and min_force run) or,
// rounds = true, the torsion rounds (solve_spatial_forces with the barrier; they ran before).
gm::SpatialSolveResult solve(const gm::SpatialForceProblem& p, gm::SpatialObjective objective,
                             bool tie_break, bool rounds) {
  return rounds ? gm::solve_spatial_forces(p, objective, tie_break, barrier())
                : gm::solve_spatial_true_lever(p, objective, tie_break);
}

// arg 0: torsion (1 soft, 0 none); arg 1: least-force tie-break; arg 2: the torsion rounds (1)
// or the true-lever solve (0). Without torsion the two are the same one convex solve.
void BM_SpatialMaxPsi(benchmark::State& state) {
  const auto& set = problems(state.range(0) != 0);
  std::size_t k = 0;
  double steps = 0.0;
  for (auto _ : state) {
    const gm::SpatialSolveResult r = solve(set[k++ % set.size()], gm::SpatialObjective::kMaxPsi,
                                           state.range(1) != 0, state.range(2) != 0);
    steps += r.newton_steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["newton_steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SpatialMaxPsi)
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Args({0, 0, 0})
    ->Args({1, 1, 1})
    ->Args({1, 0, 1})
    ->Unit(benchmark::kMicrosecond);

// arg 0: torsion; arg 1: the torsion rounds (1) or the true-lever solve (0).
void BM_MinForce(benchmark::State& state) {
  const auto& set = problems(state.range(0) != 0);
  std::size_t k = 0;
  double steps = 0.0;
  for (auto _ : state) {
    const gm::SpatialSolveResult r =
        solve(set[k++ % set.size()], gm::SpatialObjective::kMinForce, false, state.range(1) != 0);
    steps += r.newton_steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["newton_steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MinForce)->Args({1, 0})->Args({0, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond);

struct PlannerCase {
  graspkit::GraspProblem problem;
  graspkit::ContactSet contacts;
};

const std::vector<PlannerCase>& planner_cases(bool torsion) {
  static const auto make = [](bool soft) {
    std::vector<PlannerCase> out;
    for (const gm::RandomSpatialGrasp& g :
         gm::random_holdable_spatial_grasps(64, 20261217, {}, {0, 0, -9.81}, soft)) {
      PlannerCase c;
      c.problem.model = graspkit::GraspModel::kSpatial;
      c.problem.torsion = soft ? graspkit::TorsionModel::kSoft : graspkit::TorsionModel::kNone;
      c.problem.prism.polygon_O_m = g.polygon_O_m;
      c.problem.prism.height_m = g.height_m;
      c.problem.object_mass_kg = g.mass_kg;
      c.problem.p_OBcm_m = g.p_OBcm_m;
      for (std::size_t i = 0; i < g.p_OC.size(); ++i)
        c.contacts.contacts.push_back({g.p_OC[i], g.n_hat[i]});
      out.push_back(std::move(c));
    }
    return out;
  };
  static const std::vector<PlannerCase> soft = make(true), point = make(false);
  return torsion ? soft : point;
}

void run_ipopt(benchmark::State& state, bool torsion,
               const std::vector<std::pair<std::string, std::string>>& overrides) {
  static const graspkit::PluginLoader loader{graspkit::LoaderOptions{}};
  graspkit::Params params;
  for (const graspkit::ParamInfo& p : loader.load_class("ipopt_max_psi").params)
    params.set(p.name, graspkit::parse_default(p));
  for (const auto& [key, value] : overrides) params.set(key, value);
  const auto planner = loader.create<graspkit::ForceDistributor>("ipopt_max_psi", params);
  const auto& set = planner_cases(torsion);
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const PlannerCase& c = set[k++ % set.size()];
    const graspkit::ForcePlan plan = planner->distribute(c.problem, c.contacts);
    if (plan.status != graspkit::StageStatus::kOk) state.SkipWithError(plan.reason.c_str());
    iterations += plan.iterations;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["ipopt_iterations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

// arg 0: torsion (1 soft, 0 none); arg 1: tie_break least_force (1) or central (0); arg 2:
// warm_start barrier (1) or none (0). With soft torsion and no barrier start the plugin solves
// the true problem (the exact lever) in one Ipopt solve; with the barrier start, the rounds.
void BM_IpoptMaxPsi(benchmark::State& state) {
  std::vector<std::pair<std::string, std::string>> overrides;
  if (state.range(1) != 0) overrides.emplace_back("tie_break", "least_force");
  if (state.range(2) != 0) overrides.emplace_back("warm_start", "barrier");
  run_ipopt(state, state.range(0) != 0, overrides);
}
BENCHMARK(BM_IpoptMaxPsi)
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Args({0, 0, 0})
    ->Args({1, 0, 1})
    ->Args({0, 0, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
