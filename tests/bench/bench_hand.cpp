// The hand: IK per finger (analytic, nlopt), slicing a 10k-triangle mesh, FCL checks of the hand
// against the object, and the automatic palm search. scripts/bench runs this and reports medians
// and ratios to BM_Baseline_FingertipPosition, measured in the same process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "../support/plugin_defaults.hpp"
#include "graspkit/pipeline/hand_collision.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace {

const std::string kRepo = GRASPKIT_SOURCE_DIR;

const graspkit::kinematics::HandLoadResult& hand_data() {
  static const auto loaded =
      graspkit::kinematics::load_hand(kRepo + "/configs/hands/reference_hand.yaml");
  return loaded;
}

std::shared_ptr<const graspkit::HandModel> hand() {
  static const auto model = std::make_shared<const graspkit::HandModel>(hand_data().hand);
  return model;
}

// The paper's plan, as configs/paper_pentagon.yaml computes it (targets, dr, palm, joints).
const graspkit::PlanResult& paper_plan() {
  static const graspkit::PlanResult plan = [] {
    const graspkit::Config config =
        graspkit::Config::load_file(kRepo + "/configs/paper_pentagon.yaml", {});
    const graspkit::PluginLoader loader(graspkit::loader_options(config));
    return graspkit::Pipeline(config, loader).plan();
  }();
  return plan;
}

std::shared_ptr<graspkit::IkSolver> ik(const char* name) {
  static const graspkit::PluginLoader loader{graspkit::LoaderOptions{}};
  return graspkit::test::make_plugin<graspkit::IkSolver>(loader, name);
}

void BM_Baseline_FingertipPosition(benchmark::State& state) {
  const graspkit::FingerModel& finger = hand()->fingers[0];
  const std::vector<double> q = {0.1, 0.2, 0.9};
  for (auto _ : state)
    benchmark::DoNotOptimize(graspkit::kinematics::fingertip_position(finger, q));
}
BENCHMARK(BM_Baseline_FingertipPosition);

// One request for the three fingers at the paper's targets; "per_finger" is the time per finger.
void ik_benchmark(benchmark::State& state, const char* name) {
  const auto solver = ik(name);
  const graspkit::PlanResult& plan = paper_plan();
  graspkit::IkRequest request;
  request.hand = hand();
  for (const auto& p : plan.fingertip_targets_O)
    request.p_HF_targets.push_back(plan.X_OH.inverse() * p);
  for (auto _ : state) benchmark::DoNotOptimize(solver->solve(request));
  state.counters["per_finger"] = benchmark::Counter(
      static_cast<double>(request.p_HF_targets.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(ik_benchmark, analytic, "analytic")->Name("BM_Ik/analytic");
BENCHMARK_CAPTURE(ik_benchmark, nlopt, "nlopt")->Name("BM_Ik/nlopt");

// A closed UV sphere of radius 5 cm on z in [0, 0.1] with 50 x 100 quads: 10 000 triangles (the
// poles' quads are triangles, counted once), sliced at its equator and near a pole.
graspkit::geometry::TriangleMesh uv_sphere(int rings, int segments) {
  graspkit::geometry::TriangleMesh mesh;
  const double r = 0.05;
  mesh.vertices_m.push_back({0, 0, 0});  // south pole
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      mesh.vertices_m.push_back({r * std::sin(theta) * std::cos(phi),
                                 r * std::sin(theta) * std::sin(phi), r - r * std::cos(theta)});
    }
  }
  mesh.vertices_m.push_back({0, 0, 2 * r});  // north pole
  const int north = static_cast<int>(mesh.vertices_m.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({north, ring(rings - 1, j), ring(rings - 1, j + 1)});
  }
  return mesh;
}

void BM_SliceMesh(benchmark::State& state) {
  const graspkit::geometry::TriangleMesh mesh = uv_sphere(51, 100);
  const double z = static_cast<double>(state.range(0)) * 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::geometry::slice_mesh(mesh, z));
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_SliceMesh)->ArgName("z_mm")->Arg(50)->Arg(5);

// Every collision shape of the hand (palm, 9 links, 3 fingertips) against the pentagonal prism,
// at the paper's joint targets.
void BM_HandCollision(benchmark::State& state) {
  const graspkit::PlanResult& plan = paper_plan();
  const graspkit::HandCollisionChecker checker(
      hand_data(),
      graspkit::geometry::prism_mesh(plan.problem.prism.polygon_O_m, plan.problem.prism.height_m));
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.check(plan.X_OH, plan.ik->q_rad, plan.deformation_m));
  }
  state.counters["shapes"] = static_cast<double>(checker.shape_count());
}
BENCHMARK(BM_HandCollision);

void BM_PalmSearch(benchmark::State& state) {
  const graspkit::PlanResult& plan = paper_plan();
  const graspkit::HandCollisionChecker checker(
      hand_data(),
      graspkit::geometry::prism_mesh(plan.problem.prism.polygon_O_m, plan.problem.prism.height_m));
  const auto solver = ik("analytic");
  graspkit::PalmSearchResult result;
  for (auto _ : state) {
    result = graspkit::search_palm_pose(hand(), *solver, checker, plan.fingertip_targets_O,
                                        plan.deformation_m);
    benchmark::DoNotOptimize(result);
  }
  state.counters["poses"] = static_cast<double>(result.poses);
  state.counters["collision_checked"] = static_cast<double>(result.collision_checked);
}
BENCHMARK(BM_PalmSearch)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
