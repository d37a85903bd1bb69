// The paper's planner and index: the mechanics functions alone, and the whole pipeline through
// the plugin interfaces. scripts/bench runs this and reports medians and ratios to the
// baseline BM_Baseline_EquilibriumMatrix, measured in the same process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "graspkit/core/pipeline.hpp"
#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

namespace gm = graspkit::mechanics;

namespace {

gm::PlanarContacts paper_contacts() {
  gm::PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.0120, -0.0180), Eigen::Vector2d(-0.0137, -0.00130),
            Eigen::Vector2d(0.00172, 0.0193)};
  c.n_hat = {Eigen::Vector2d(-0.663, 0.749).normalized(), Eigen::Vector2d(1, 0),
             Eigen::Vector2d(0, -1)};
  return c;
}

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

// Random three-finger grasps: contacts near a circle of radius 20 mm at spread-out angles,
// normals pointing inwards within +-0.3 rad. Seeded: the same set on every run.
std::vector<gm::PlanarContacts> random_contacts(std::size_t count) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  std::vector<gm::PlanarContacts> cases;
  while (cases.size() < count) {
    gm::PlanarContacts c;
    for (int i = 0; i < 3; ++i) {
      const double angle = 2 * std::numbers::pi * (i + 0.4 * jitter(rng)) / 3;
      const double radius = 0.02 * (1 + 0.3 * jitter(rng));
      c.p_OC[i] = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const double normal_angle = angle + std::numbers::pi + 0.6 * jitter(rng);
      c.n_hat[i] = Eigen::Vector2d(std::cos(normal_angle), std::sin(normal_angle));
    }
    cases.push_back(c);
  }
  return cases;
}

const std::vector<gm::PlanarContacts>& random_set() {
  static const auto cases = random_contacts(256);
  return cases;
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

BENCHMARK_MAIN();
