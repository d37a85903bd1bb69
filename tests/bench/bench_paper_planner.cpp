// The paper's planner and index: the mechanics functions alone, and the whole pipeline through
// the plugin interfaces. scripts/bench runs this and reports medians and ratios to the
// baseline BM_Baseline_EquilibriumMatrix, measured in the same process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../support/paper_example.hpp"
#include "../support/plugin_defaults.hpp"
#include "../support/random_grasps.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

namespace gm = graspkit::mechanics;

namespace {

using graspkit::test::paper_contacts;

gm::PinvPolygonParams paper_params(bool maximize_psi) {
  gm::PinvPolygonParams p;
  p.friction_coefficient = 0.5;
  p.max_normal_force_N = 5.0;
  p.stiffness_N_per_m2 = 4.2e5;
  p.phi_rad = 0.25;
  p.maximize_psi = maximize_psi;
  p.fallback = gm::Eq14Fallback::kBalance;
  return p;
}

// Seeded random grasps on random convex polygons (tests/support/random_grasps.hpp), the same set
// on every run: 256 with force closure (the equilibrium-only paper planner finds forces), and 256
// without, where every planner takes its failure path and builds a reason.
const std::vector<gm::PlanarContacts>& random_set(bool force_closure = true) {
  static const auto split = [] {
    std::array<std::vector<gm::PlanarContacts>, 2> sets;
    gm::PinvPolygonParams p;
    p.maximize_psi = false;
    std::mt19937 rng(20261213);
    while (sets[0].size() < 256 || sets[1].size() < 256) {
      const gm::PlanarContacts c = graspkit::test::random_grasp(rng);
      auto& set = sets[gm::plan_pinv_polygon(c, p).feasible ? 1 : 0];
      if (set.size() < 256) set.push_back(c);
    }
    return sets;
  }();
  return split[force_closure ? 1 : 0];
}

void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const gm::PlanarContacts c = paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(gm::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

void BM_PinvPolygon_Paper(benchmark::State& state) {
  const gm::PlanarContacts c = paper_contacts();
  const gm::PinvPolygonParams p = paper_params(state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(gm::plan_pinv_polygon(c, p));
}
BENCHMARK(BM_PinvPolygon_Paper)->ArgName("eq14")->Arg(0)->Arg(1);

void BM_PinvPolygon_Random(benchmark::State& state) {
  const auto& cases = random_set();
  const gm::PinvPolygonParams p = paper_params(state.range(0) != 0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::plan_pinv_polygon(cases[i], p));
    i = (i + 1) % cases.size();
  }
}
BENCHMARK(BM_PinvPolygon_Random)->ArgName("eq14")->Arg(0)->Arg(1);

void BM_ContactMargin_Paper(benchmark::State& state) {
  const gm::PlanarContacts c = paper_contacts();
  const std::array<double, 3> depth = {0.00341, 0.00345, 0.00342};
  for (auto _ : state) benchmark::DoNotOptimize(gm::contact_margins(c, depth, 0.012, 0.25));
}
BENCHMARK(BM_ContactMargin_Paper);

void BM_ContactMargin_Random(benchmark::State& state) {
  const auto& cases = random_set();
  const std::array<double, 3> depth = {0.0030, 0.0032, 0.0034};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::contact_margins(cases[i], depth, 0.012, 0.25));
    i = (i + 1) % cases.size();
  }
}
BENCHMARK(BM_ContactMargin_Random);

gm::MaxPsiProblem max_psi_problem(const gm::PlanarContacts& c) {
  gm::MaxPsiParams p;
  return gm::make_max_psi_problem(c, p).problem;  // defaults are the paper's values
}

void BM_ExactMaxPsi_Paper(benchmark::State& state) {
  const gm::MaxPsiProblem problem = max_psi_problem(paper_contacts());
  for (auto _ : state) benchmark::DoNotOptimize(gm::solve_max_psi_exact(problem));
}
BENCHMARK(BM_ExactMaxPsi_Paper);

void BM_ExactMaxPsi_Random(benchmark::State& state) {
  std::vector<gm::MaxPsiProblem> problems;
  for (const auto& c : random_set()) problems.push_back(max_psi_problem(c));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::solve_max_psi_exact(problems[i]));
    i = (i + 1) % problems.size();
  }
}
BENCHMARK(BM_ExactMaxPsi_Random);

// Every force planner through its plugin interface, on the paper's case and the random set, so
// that they compare on equal terms (BM_Planner/pinv_polygon/... is the reference for ratios).
graspkit::ContactSet contact_set(const gm::PlanarContacts& c) {
  graspkit::ContactSet set;
  for (int i = 0; i < 3; ++i) {
    set.contacts.push_back({Eigen::Vector3d(c.p_OC[i].x(), c.p_OC[i].y(), 0.028),
                            Eigen::Vector3d(c.n_hat[i].x(), c.n_hat[i].y(), 0.0)});
  }
  return set;
}

void register_planner_benchmarks(const graspkit::PluginLoader& loader) {
  static graspkit::GraspProblem problem;  // defaults: the paper's mu, f_max, phi, r, k_e
  for (const char* name : {"pinv_polygon", "exact_max_psi", "nlopt_max_psi", "ipopt_max_psi"}) {
    std::shared_ptr<graspkit::ForceDistributor> planner;
    try {
      planner = graspkit::test::make_plugin<graspkit::ForceDistributor>(loader, name);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skipping planner %s: %s\n", name, e.what());
      continue;
    }
    benchmark::RegisterBenchmark((std::string("BM_Planner/") + name + "/paper").c_str(),
                                 [planner](benchmark::State& state) {
                                   const graspkit::ContactSet set = contact_set(paper_contacts());
                                   for (auto _ : state)
                                     benchmark::DoNotOptimize(planner->distribute(problem, set));
                                 });
    benchmark::RegisterBenchmark(
        (std::string("BM_Planner/") + name + "/random").c_str(),
        [planner](benchmark::State& state) {
          std::vector<graspkit::ContactSet> sets;
          for (const auto& c : random_set()) sets.push_back(contact_set(c));
          std::size_t i = 0;
          for (auto _ : state) {
            benchmark::DoNotOptimize(planner->distribute(problem, sets[i]));
            i = (i + 1) % sets.size();
          }
        });
    benchmark::RegisterBenchmark(
        (std::string("BM_Planner/") + name + "/no_closure").c_str(),
        [planner](benchmark::State& state) {
          std::vector<graspkit::ContactSet> sets;
          for (const auto& c : random_set(false)) sets.push_back(contact_set(c));
          std::size_t i = 0;
          for (auto _ : state) {
            benchmark::DoNotOptimize(planner->distribute(problem, sets[i]));
            i = (i + 1) % sets.size();
          }
        });
  }
}

// The whole plan as the CLI runs it: plugins through their interfaces, JSON-ready results
// (vectors, strings), Eq. 9 targets and the index with its 101-point curves.
void BM_Pipeline_PaperPentagon(benchmark::State& state) {
  const graspkit::Config config =
      graspkit::Config::load_file(std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml",
                                  {"stages.index.with.samples=" + std::to_string(state.range(0))});
  const graspkit::PluginLoader loader(graspkit::loader_options(config));
  const graspkit::Pipeline pipeline(config, loader);
  for (auto _ : state) benchmark::DoNotOptimize(pipeline.plan());
}
BENCHMARK(BM_Pipeline_PaperPentagon)->ArgName("samples")->Arg(0)->Arg(101);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  graspkit::LoaderOptions options;
  options.use_environment = false;
  const graspkit::PluginLoader loader(options);
  register_planner_benchmarks(loader);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
