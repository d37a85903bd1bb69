// The spatial palm search (issue 19: selection + palm search + plan <= 2 s on a 16k-triangle YCB
// scan): the whole `graspkit plan` of configs/spatial_auto.yaml on the shipped rounded box, the
// mug, the mustard bottle and the cracker box (stage times as counters: contacts includes the
// selector's palm checks, ik the final palm search; all four reached); the
// final palm search alone on the box plan's targets, against the baseline run in the same
// process: the same search with palm-down only (one direction); and the hand's collision test on
// the mug: the full report (check, every shape exact: the baseline) against the search's boolean
// test with early exit (first_hit), on the same seeded poses; and one (finger, target) pair's
// reach shell test against the one-finger IK it spares (the IK the baseline).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "../support/plugin_defaults.hpp"
#include "graspkit/kinematics/reach_shell.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace {

namespace gk = graspkit;

const std::string kSpatialPalmBenchRepo = GRASPKIT_SOURCE_DIR;
// 0: the shipped box; 1-3: YCB scans with their masses.
struct SpatialPalmBenchObject {
  const char* label;
  const char* file;  // in GRASPKIT_OBJECTS_DIR; nullptr: the config's own mesh
  const char* mass;
};
constexpr SpatialPalmBenchObject kSpatialPalmBenchObjects[] = {
    {"rounded_box", nullptr, nullptr},
    {"mug", "mug.obj", "0.118"},
    {"mustard_bottle", "mustard_bottle.stl", "0.603"},
    {"cracker_box", "cracker_box.obj", "0.411"}};

std::filesystem::path spatial_palm_bench_scan(int object) {
  return std::filesystem::path(GRASPKIT_OBJECTS_DIR) / kSpatialPalmBenchObjects[object].file;
}

std::vector<std::string> spatial_palm_bench_overrides(int object) {
  if (!kSpatialPalmBenchObjects[object].file) return {};
  return {"object.mesh.file=" + spatial_palm_bench_scan(object).string(),
          std::string("object.mass=") + kSpatialPalmBenchObjects[object].mass};
}

struct SpatialPalmBenchSetup {
  gk::Config config;
  gk::PluginLoader loader;
  gk::Pipeline pipeline;
  explicit SpatialPalmBenchSetup(int object)
      : config(gk::Config::load_file(kSpatialPalmBenchRepo + "/configs/spatial_auto.yaml",
                                     spatial_palm_bench_overrides(object))),
        loader(gk::loader_options(config)),
        pipeline(config, loader) {}
};

SpatialPalmBenchSetup& spatial_palm_setup(int object) {
  static SpatialPalmBenchSetup box(0);
  if (object == 0) return box;
  if (object == 1) {
    static SpatialPalmBenchSetup mug(1);
    return mug;
  }
  if (object == 2) {
    static SpatialPalmBenchSetup bottle(2);
    return bottle;
  }
  static SpatialPalmBenchSetup cracker(3);
  return cracker;
}

bool spatial_palm_bench_has(int object, benchmark::State& state) {
  if (!kSpatialPalmBenchObjects[object].file ||
      std::filesystem::exists(spatial_palm_bench_scan(object)))
    return true;
  state.SkipWithError(("no YCB scan at " + spatial_palm_bench_scan(object).string()).c_str());
  return false;
}

void BM_SpatialPlan(benchmark::State& state) {
  const int object = static_cast<int>(state.range(0));
  if (!spatial_palm_bench_has(object, state)) return;
  const gk::Pipeline& pipeline = spatial_palm_setup(object).pipeline;
  gk::PlanResult r;
  for (auto _ : state) {
    r = pipeline.plan();
    benchmark::DoNotOptimize(r.feasible);
  }
  state.SetLabel(std::string(kSpatialPalmBenchObjects[object].label) +
                 (r.feasible ? "" : " (infeasible)"));
  for (const gk::StageTiming& t : r.timing) state.counters[t.stage + "_s"] = t.seconds;
}
BENCHMARK(BM_SpatialPlan)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The rounded box's plan (planned once) and the reference hand, for the benches below.
const gk::PlanResult& box_plan(SpatialPalmBenchSetup& setup) {
  static const gk::PlanResult plan = setup.pipeline.plan();
  return plan;
}

gk::kinematics::HandLoadResult reference_hand() {
  return gk::kinematics::load_hand(kSpatialPalmBenchRepo + "/configs/hands/reference_hand.yaml");
}

// The hand against the mug: 256 seeded palm poses around it (approach over the lower
// hemisphere, stand-off 30..150 mm from a point inside it) with joint values drawn within the
// limits; 0: check (every shape's exact clearance, the baseline), 1: first_hit. The counter
// `colliding` is the share of poses in collision (the same for both).
void BM_HandCollision(benchmark::State& state) {
  if (!spatial_palm_bench_has(1, state)) return;
  const gk::PlanResult& plan = []() -> const gk::PlanResult& {
    static const gk::PlanResult r = spatial_palm_setup(1).pipeline.plan();
    return r;
  }();
  const gk::kinematics::HandLoadResult loaded = reference_hand();
  const gk::geometry::TriangleMesh mesh{plan.problem.mesh.vertices_O_m,
                                        plan.problem.mesh.triangles};
  const gk::HandCollisionChecker checker(loaded, mesh);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices_m) centre += v;
  centre /= static_cast<double>(mesh.vertices_m.size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<std::vector<double>> qs;
  for (int i = 0; i < 256; ++i) {
    const Eigen::Vector3d a = Eigen::Vector3d(unit(rng), unit(rng), -std::abs(unit(rng)));
    const double s = 0.09 + 0.06 * unit(rng);
    poses.push_back(gk::approach_pose(a.normalized(), std::numbers::pi * unit(rng),
                                      centre - s * a.normalized()));
    std::vector<double> q;
    for (const gk::FingerModel& f : loaded.hand.fingers) {
      for (const gk::JointModel& j : f.joints)
        q.push_back(j.lower_rad + (j.upper_rad - j.lower_rad) * (0.5 + 0.5 * unit(rng)));
    }
    qs.push_back(std::move(q));
  }
  const std::vector<double> dr = {0.002, 0.002, 0.002};
  std::size_t colliding = 0;
  for (auto _ : state) {
    colliding = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const bool hit = state.range(0) == 0
                           ? !checker.check(poses[i], qs[i], dr).collision_free
                           : checker.first_hit(poses[i], qs[i], dr) != gk::HandHit::kNone;
      colliding += hit ? 1 : 0;
    }
    benchmark::DoNotOptimize(colliding);
  }
  state.SetLabel(state.range(0) == 0 ? "baseline: check (full report)" : "first_hit");
  state.counters["colliding"] = static_cast<double>(colliding) / static_cast<double>(poses.size());
  state.counters["per_pose_us"] = benchmark::Counter(
      static_cast<double>(poses.size()) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_HandCollision)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The final palm search alone, on the box plan's targets: every direction (0), palm-down only
// (1, the baseline), or every direction without the reach shell before IK (2: each (finger,
// target) pair goes to the IK stage, as before the shell).
void BM_SpatialPalmSearch(benchmark::State& state) {
  SpatialPalmBenchSetup& setup = spatial_palm_setup(0);
  const gk::PlanResult& plan = box_plan(setup);
  if (!plan.feasible) {
    state.SkipWithError(plan.reason.c_str());
    return;
  }
  const gk::kinematics::HandLoadResult loaded = reference_hand();
  const gk::geometry::TriangleMesh mesh{plan.problem.mesh.vertices_O_m,
                                        plan.problem.mesh.triangles};
  const gk::HandCollisionChecker checker(loaded, mesh);
  const auto hand = std::make_shared<const gk::HandModel>(loaded.hand);
  const auto ik = gk::test::make_plugin<gk::IkSolver>(setup.loader, "analytic");
  gk::SpatialPalmOptions options;  // as the pipeline's final search: every FCL check allowed
  options.max_collision_checks = std::numeric_limits<std::size_t>::max();
  if (state.range(0) == 1) options.directions = 1;
  if (state.range(0) == 2) options.reach_shell = false;
  gk::PalmSearchResult found;
  for (auto _ : state) {
    found = gk::search_spatial_palm_pose(hand, *ik, checker, plan.fingertip_targets_O,
                                         plan.deformation_m, options);
    benchmark::DoNotOptimize(found.found);
  }
  state.SetLabel(state.range(0) == 1   ? "baseline: palm-down only"
                 : state.range(0) == 2 ? "whole sphere, no reach shell"
                                       : "whole sphere");
  state.counters["poses"] = static_cast<double>(found.poses + found.refined_poses);
  state.counters["found"] = found.found ? 1 : 0;
}
BENCHMARK(BM_SpatialPalmSearch)->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

// One (finger, target) pair: the one-finger IK the search asks (0, the baseline) against the
// reach shell's test (1), on the pairs of the box plan's coarse grid (48 x 12 x 16 poses, 3
// fingers x 3 targets: 82 944 pairs). Counters: the share of pairs the IK reaches, and the share
// the shell rejects (all of them among those the IK misses).
void BM_FingerReachTest(benchmark::State& state) {
  SpatialPalmBenchSetup& setup = spatial_palm_setup(0);
  const gk::PlanResult& plan = box_plan(setup);
  if (!plan.feasible) {
    state.SkipWithError(plan.reason.c_str());
    return;
  }
  const gk::kinematics::HandLoadResult loaded = reference_hand();
  const auto ik = gk::test::make_plugin<gk::IkSolver>(setup.loader, "analytic");
  const gk::SpatialPalmOptions o;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& t : plan.fingertip_targets_O) c += t;
  c /= static_cast<double>(plan.fingertip_targets_O.size());
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> pairs;  // finger, target in H
  for (const Eigen::Vector3d& a : gk::fibonacci_directions(o.directions)) {
    for (int ir = 0; ir < o.rolls; ++ir) {
      for (int is = 0; is < 16; ++is) {
        const Eigen::Isometry3d X_HO =
            gk::approach_pose(a, 2 * std::numbers::pi * ir / o.rolls, c - is * 0.01 * a).inverse();
        for (std::size_t f = 0; f < loaded.hand.fingers.size(); ++f) {
          for (const Eigen::Vector3d& t : plan.fingertip_targets_O) pairs.emplace_back(f, X_HO * t);
        }
      }
    }
  }
  std::vector<gk::kinematics::FingerReachShell> shells;
  std::vector<gk::IkRequest> requests;
  for (const gk::FingerModel& f : loaded.hand.fingers) {
    shells.emplace_back(f);
    auto one = std::make_shared<gk::HandModel>();
    one->fingers = {f};
    gk::IkRequest request;
    request.hand = std::move(one);
    request.stop_at_unreachable = true;
    requests.push_back(std::move(request));
  }
  std::size_t yes = 0;
  for (auto _ : state) {
    yes = 0;
    for (const auto& [f, p] : pairs) {
      if (state.range(0) == 0) {
        requests[f].p_HF_targets.assign(1, p);
        const gk::IkResult r = ik->solve(requests[f]);
        yes += r.status == gk::StageStatus::kOk && r.reachable.front() ? 1 : 0;
      } else {
        yes += shells[f].may_reach(p, o.reach_slack_m) ? 1 : 0;
      }
    }
    benchmark::DoNotOptimize(yes);
  }
  const double n = static_cast<double>(pairs.size());
  state.SetLabel(state.range(0) == 0 ? "baseline: one-finger IK" : "reach shell");
  state.counters[state.range(0) == 0 ? "reached" : "in_shell"] = static_cast<double>(yes) / n;
  state.counters["per_pair_ns"] = benchmark::Counter(
      n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FingerReachTest)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
