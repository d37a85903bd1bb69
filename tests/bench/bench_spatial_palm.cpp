// The spatial palm search (issue 19: selection + palm search + plan <= 2 s on a 16k-triangle YCB
// scan): the whole `graspkit plan` of configs/spatial_auto.yaml on the shipped rounded box and on
// the mustard bottle (stage times as counters: contacts includes the selector's palm checks, ik
// the final palm search), and the final palm search alone on the plan's targets, against the
// baseline run in the same process: the same search with palm-down only (one direction).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <string>

#include "../support/plugin_defaults.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace {

namespace gk = graspkit;

const std::string kSpatialPalmBenchRepo = GRASPKIT_SOURCE_DIR;
const std::filesystem::path kBottle =
    std::filesystem::path(GRASPKIT_OBJECTS_DIR) / "mustard_bottle.stl";

std::vector<std::string> spatial_palm_bench_overrides(bool bottle) {
  if (!bottle) return {};
  return {"object.mesh.file=" + kBottle.string(), "object.mass=0.603"};
}

struct SpatialPalmBenchSetup {
  gk::Config config;
  gk::PluginLoader loader;
  gk::Pipeline pipeline;
  explicit SpatialPalmBenchSetup(bool bottle)
      : config(gk::Config::load_file(kSpatialPalmBenchRepo + "/configs/spatial_auto.yaml",
                                     spatial_palm_bench_overrides(bottle))),
        loader(gk::loader_options(config)),
        pipeline(config, loader) {}
};

SpatialPalmBenchSetup& spatial_palm_setup(bool bottle) {
  static SpatialPalmBenchSetup box(false);
  if (!bottle) return box;
  static SpatialPalmBenchSetup bottle_setup(true);
  return bottle_setup;
}

void BM_SpatialPlan(benchmark::State& state) {
  const bool bottle = state.range(0) == 1;
  if (bottle && !std::filesystem::exists(kBottle)) {
    state.SkipWithError(("no YCB scan at " + kBottle.string()).c_str());
    return;
  }
  const gk::Pipeline& pipeline = spatial_palm_setup(bottle).pipeline;
  gk::PlanResult r;
  for (auto _ : state) {
    r = pipeline.plan();
    benchmark::DoNotOptimize(r.feasible);
  }
  state.SetLabel(bottle ? "mustard_bottle" : "rounded_box");
  if (!r.feasible) state.SkipWithError(r.reason.c_str());
  for (const gk::StageTiming& t : r.timing) state.counters[t.stage + "_s"] = t.seconds;
}
BENCHMARK(BM_SpatialPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The final palm search alone, on the box plan's targets: every direction (0) or palm-down only
// (1, the baseline).
void BM_SpatialPalmSearch(benchmark::State& state) {
  SpatialPalmBenchSetup& setup = spatial_palm_setup(false);
  static const gk::PlanResult plan = setup.pipeline.plan();
  if (!plan.feasible) {
    state.SkipWithError(plan.reason.c_str());
    return;
  }
  const gk::kinematics::HandLoadResult loaded =
      gk::kinematics::load_hand(kSpatialPalmBenchRepo + "/configs/hands/reference_hand.yaml");
  const gk::geometry::TriangleMesh mesh{plan.problem.mesh.vertices_O_m,
                                        plan.problem.mesh.triangles};
  const gk::HandCollisionChecker checker(loaded, mesh);
  const auto hand = std::make_shared<const gk::HandModel>(loaded.hand);
  const auto ik = gk::test::make_plugin<gk::IkSolver>(setup.loader, "analytic");
  gk::SpatialPalmOptions options;  // as the pipeline's final search: every FCL check allowed
  options.max_collision_checks = std::numeric_limits<std::size_t>::max();
  if (state.range(0) == 1) options.directions = 1;
  gk::PalmSearchResult found;
  for (auto _ : state) {
    found = gk::search_spatial_palm_pose(hand, *ik, checker, plan.fingertip_targets_O,
                                         plan.deformation_m, options);
    benchmark::DoNotOptimize(found.found);
  }
  state.SetLabel(state.range(0) == 1 ? "baseline: palm-down only" : "whole sphere");
  state.counters["poses"] = static_cast<double>(found.poses + found.refined_poses);
  state.counters["found"] = found.found ? 1 : 0;
}
BENCHMARK(BM_SpatialPalmSearch)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
