// Contact selection and the extra indices (issue 6): the force-closure test per triple, ranking
// all triples of 3 x 40 candidates through the host's ranking (pinv_polygon + contact_margin
// plugins, as `graspkit plan` scores them), monte_carlo_contact samples, ferrari_canny per grasp.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "../support/paper_example.hpp"
#include "../support/plugin_defaults.hpp"
#include "../support/random_grasps.hpp"
#include "graspkit/pipeline/contact_ranking.hpp"
#include "graspkit/planning/triple_selection.hpp"
#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/epsilon_quality.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/force_closure.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"
#include "graspkit/mechanics/pose_error_contact.hpp"

namespace gm = graspkit::mechanics;

namespace {

// The paper's pentagon (configs/paper_pentagon.yaml).
const std::vector<Eigen::Vector2d> kPentagon = {{-0.0137, 0.0193},
                                                {-0.0137, -0.0257},
                                                {0.00227415046091570, -0.0266091298323270},
                                                {0.0293108655353287, -0.00267676388528312},
                                                {0.0283, 0.0193}};

// 1024 seeded triples, half random grasps on polygons, half arbitrary contacts (both outcomes).
const std::vector<gm::PlanarContacts>& triples() {
  static const auto set = [] {
    std::mt19937 rng(6);
    std::vector<gm::PlanarContacts> v;
    for (int k = 0; k < 1024; ++k) {
      v.push_back(k % 2 ? graspkit::test::random_contact_triple(rng)
                        : graspkit::test::random_grasp(rng));
    }
    return v;
  }();
  return set;
}

// The same baseline as bench_paper_planner, so ratios compare across the benchmark programs.
void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const gm::PlanarContacts c = graspkit::test::paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(gm::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

void BM_ForceClosure_PerTriple(benchmark::State& state) {
  const auto& set = triples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::force_closure(set[i], 0.5));
    i = (i + 1) % set.size();
  }
}
BENCHMARK(BM_ForceClosure_PerTriple);

void BM_FerrariCanny_PerGrasp(benchmark::State& state) {
  const auto& set = triples();
  gm::EpsilonParams params{0.5, static_cast<int>(state.range(0)), 0.03};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::epsilon_l1(set[i].p_OC, set[i].n_hat, params));
    i = (i + 1) % set.size();
  }
}
BENCHMARK(BM_FerrariCanny_PerGrasp)->ArgName("edges")->Arg(2)->Arg(8);

// Samples per second: items_per_second in the output.
void BM_MonteCarloContact_Samples(benchmark::State& state) {
  const gm::ConvexOutline outline(kPentagon);
  const gm::PlanarContacts c = graspkit::test::paper_contacts();
  std::array<Eigen::Vector2d, 3> targets;
  for (int i = 0; i < 3; ++i)
    targets[i] = gm::fingertip_target(c.p_OC[i], c.n_hat[i], 0.012, 0.003);
  gm::MonteCarloParams p;
  p.max_translation_m = 0.004;
  p.samples = 100000;
  p.distribution =
      state.range(0) ? gm::PoseDistribution::kGaussian : gm::PoseDistribution::kUniform;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gm::monte_carlo_contact(outline, targets, 0.012, p));
    ++p.seed;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.samples));
}
BENCHMARK(BM_MonteCarloContact_Samples)
    ->ArgName("gaussian")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

// 40 candidates on each of the three edges of the printed grasp (AB, CD, EA), one per finger:
// 40^3 = 64000 triples, force closure first, then every survivor scored through the plugins.
struct RankingCase {
  graspkit::GraspProblem problem;
  std::vector<gm::EdgeCandidate> candidates;
  std::vector<std::array<int, 3>> triples;
};

RankingCase ranking_case() {
  RankingCase rc;
  rc.problem.prism.polygon_O_m = kPentagon;
  rc.problem.contact_height_m = 0.028;
  gm::EdgeSampling s;
  s.edge_margin_m = 0.0005;
  s.corner_clearance_m = 0.0;
  const int edges[3] = {0, 2, 4};
  for (int e : edges) {
    const Eigen::Vector2d a = kPentagon[e], b = kPentagon[(e + 1) % 5];
    const double length = (b - a).norm();
    for (int k = 0; k < 40; ++k) {
      gm::EdgeCandidate c;
      c.edge = e;
      c.edge_length_m = length;
      c.s_m = length * (k + 0.5) / 40;
      c.p_OC = a + c.s_m * (b - a) / length;
      const Eigen::Vector2d u = (b - a) / length;
      c.n_hat = {-u.y(), u.x()};
      rc.candidates.push_back(c);
    }
  }
  for (int i = 0; i < 40; ++i)
    for (int j = 40; j < 80; ++j)
      for (int k = 80; k < 120; ++k) rc.triples.push_back({i, j, k});
  return rc;
}

void register_ranking(const graspkit::PluginLoader& loader) {
  auto ranking = std::make_shared<graspkit::RankingStages>();
  try {
    ranking->forces =
        graspkit::test::make_plugin<graspkit::ForceDistributor>(loader, "pinv_polygon");
    ranking->forces_stage.plugin = "pinv_polygon";
    ranking->index = graspkit::test::make_plugin<graspkit::IndexEvaluator>(
        loader, "contact_margin", {{"samples", std::int64_t{0}}});
    ranking->index_stage.plugin = "contact_margin";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skipping the ranking benchmark: %s\n", e.what());
    return;
  }
  benchmark::RegisterBenchmark("BM_RankAllTriples/3x40/pinv_polygon+contact_margin",
                               [ranking](benchmark::State& state) {
                                 const RankingCase rc = ranking_case();
                                 const graspkit::SelectionContext context =
                                     graspkit::make_selection_context(rc.problem, ranking, nullptr);
                                 graspkit::TripleSearchOptions options;
                                 for (auto _ : state) {
                                   benchmark::DoNotOptimize(graspkit::search_triples(
                                       rc.problem, context, rc.candidates, rc.triples, options));
                                 }
                               })
      ->Unit(benchmark::kMillisecond);
  // The same ranking with the mechanics called directly (no plugin value types): how much of the
  // time above is the interface.
  benchmark::RegisterBenchmark("BM_RankAllTriples/3x40/mechanics_direct",
                               [](benchmark::State& state) {
                                 const RankingCase rc = ranking_case();
                                 graspkit::SelectionContext context;
                                 context.score = [](const graspkit::ContactSet& set, std::string*) {
                                   gm::PlanarContacts c;
                                   for (int i = 0; i < 3; ++i) {
                                     c.p_OC[i] = set.contacts[i].p_OC.head<2>();
                                     c.n_hat[i] = set.contacts[i].n_hat_O.head<2>();
                                   }
                                   gm::PinvPolygonParams p;
                                   p.maximize_psi = true;
                                   p.fallback = gm::Eq14Fallback::kBalance;
                                   const gm::PinvPolygonPlan plan = gm::plan_pinv_polygon(c, p);
                                   if (!plan.feasible)
                                     return std::numeric_limits<double>::quiet_NaN();
                                   std::array<double, 3> depth{};
                                   for (int i = 0; i < 3; ++i)
                                     depth[i] = std::sqrt(plan.n_N[i] / 4.2e5);
                                   return gm::contact_margins(c, depth, 0.012, 0.25).psi_m_rad;
                                 };
                                 graspkit::TripleSearchOptions options;
                                 for (auto _ : state) {
                                   benchmark::DoNotOptimize(graspkit::search_triples(
                                       rc.problem, context, rc.candidates, rc.triples, options));
                                 }
                               })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RankAllTriples/3x40/geometric", [](benchmark::State& state) {
    const RankingCase rc = ranking_case();
    const graspkit::SelectionContext context;  // no host score: the selector's Psi bound
    graspkit::TripleSearchOptions options;
    for (auto _ : state) {
      benchmark::DoNotOptimize(
          graspkit::search_triples(rc.problem, context, rc.candidates, rc.triples, options));
    }
  })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  graspkit::LoaderOptions options;
  options.use_environment = false;
  const graspkit::PluginLoader loader(options);
  register_ranking(loader);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
