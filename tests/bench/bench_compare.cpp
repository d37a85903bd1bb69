// graspkit compare (issue 9): the cost of one cell (config load, pipeline build, 1 plan, the
// headline's measures: contact_margin, ferrari_canny, monte_carlo_contact with 10 000 samples)
// per planner, on the first generated problem of configs/compare_paper.yaml, one thread. The
// headline experiment is 201 such cells per planner, times its 3 repeats of the plan.
#include <benchmark/benchmark.h>

#include "../support/paper_example.hpp"
#include "graspkit/comparison/comparison_run.hpp"
#include "graspkit/comparison/comparison_spec.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/mechanics/equilibrium.hpp"

namespace {

const std::string kConfig = std::string(GRASPKIT_SOURCE_DIR) + "/configs/compare_paper.yaml";

// The same baseline as the other benchmark programs, so ratios compare across them.
void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const graspkit::mechanics::PlanarContacts c = graspkit::test::paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::mechanics::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

// One variant of the headline on one generated problem, without the error sweep and with one
// plan per cell.
graspkit::ComparisonSpec one_cell(std::size_t variant) {
  const graspkit::Config config = graspkit::Config::load_file(kConfig);
  const graspkit::PluginLoader loader(graspkit::loader_options(config));
  graspkit::ComparisonSpec spec = graspkit::load_comparison(config, loader);
  spec.variants = {spec.variants.at(variant)};
  spec.problems = {spec.problems.at(1)};
  spec.sweep.translations_m.clear();
  spec.repeats = 1;
  spec.curves_problem.clear();
  return spec;
}

void BM_CompareCell(benchmark::State& state) {
  const graspkit::ComparisonSpec spec = one_cell(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(spec.variants.front().name);
  const graspkit::PluginLoader loader{graspkit::LoaderOptions{}};
  graspkit::ComparisonOptions options;
  options.threads = 1;
  for (auto _ : state) {
    const graspkit::ComparisonResult r = graspkit::run_comparison(spec, loader, options);
    if (!r.cells.front().planned) state.SkipWithError(r.cells.front().reason.c_str());
    benchmark::DoNotOptimize(r.cells.front().measures.size());
  }
}
// 0 eq15, 1 eq16, 2 ipopt, 3 nlopt, 4 exact (the order of configs/compare_paper.yaml).
BENCHMARK(BM_CompareCell)->ArgName("variant")->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
