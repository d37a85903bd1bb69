// One simulated second of the paper's grasp (configs/paper_pentagon.yaml, Eq. 16 targets) at the
// sim actuator's default step; the goal (issue 7) is >= 50x real time. With MuJoCo, the same
// second in the mujoco actuator at its default step beside it (issue 15: goal >= 10x).
// The spatial lift (issue 19): configs/spatial_auto.yaml's plan executed as its actuator stage
// does (fingers closing from the pre-grasp along the contact normals over 1 s, 1 s hold on the
// table, 5 cm lift, 0.5 s hold; 3.5 s simulated; 2: the same from open, the approach before the
// pre-grasp, as the baseline of the closing's cost) on the shipped rounded box and on the same box
// with every triangle split into four until it has >= 16 384 (the same surface, so the same grasp,
// at the YCB scans' triangle count). Goal: >= 20x real time.
// Beside it the contact query alone on a YCB scan: the box tree against the loop over all
// triangles. real_time_factor is simulated seconds per CPU second of this process (CPU, not wall
// time: the machine is shared, as in bench_paper_planner); step_s the integration step used.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>

#include "../support/paper_example.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/simulation/mesh_nearest.hpp"
#include "graspkit/simulation/sim_setup.hpp"
#ifdef GRASPKIT_HAVE_MUJOCO
#include "mujoco_simulation.hpp"
#endif

namespace {

namespace gs = graspkit::simulation;

const graspkit::PlanResult& paper_plan() {
  static const graspkit::PlanResult plan = [] {
    const graspkit::Config config = graspkit::Config::load_file(std::string(GRASPKIT_SOURCE_DIR) +
                                                                "/configs/paper_pentagon.yaml");
    const graspkit::PluginLoader loader(graspkit::loader_options(config));
    return graspkit::Pipeline(config, loader).plan();
  }();
  return plan;
}

// Fig. 6's cases: 0 = no pose error, 1 = p_obj = (1, 1) mm, theta = -0.1 rad.
// A fixed small computation in the same process, for ratios (as in bench_paper_planner).
void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const graspkit::mechanics::PlanarContacts c = graspkit::test::paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::mechanics::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

void BM_SimulateOneSecond(benchmark::State& state) {
  const graspkit::ActuatorSetup setup = graspkit::actuator_setup(paper_plan(), {}, "bench");
  gs::SimOptions o;  // the plugin's defaults
  if (state.range(0) == 1) {
    o.initial_offset_m = {0.001, 0.001, 0.0};
    o.initial_rpy_rad = {0.0, 0.0, -0.1};
  }
  o.scenario.hold_s = 10.0;  // stays in the hold for the whole second
  for (auto _ : state) {
    gs::GraspSimulation sim = gs::make_grasp_simulation(setup, o);
    sim.command(setup.q_target_rad, 0.0);
    for (int i = 0; i < 100; ++i) sim.advance(0.01);  // as the host polls: 10 ms per wait
    benchmark::DoNotOptimize(sim.world().body().p_WBcm);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["step_s"] = o.scenario.dt_s;
}
BENCHMARK(BM_SimulateOneSecond)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

const graspkit::PlanResult& spatial_plan() {
  static const graspkit::PlanResult plan = [] {
    const graspkit::Config config = graspkit::Config::load_file(std::string(GRASPKIT_SOURCE_DIR) +
                                                                "/configs/spatial_auto.yaml");
    const graspkit::PluginLoader loader(graspkit::loader_options(config));
    return graspkit::Pipeline(config, loader).plan();
  }();
  return plan;
}

// Every triangle split into four at its edge midpoints (shared midpoints not merged: the contact
// query does not need a connected mesh, and the surface is the same).
graspkit::MeshShape split_until(graspkit::MeshShape mesh, std::size_t min_triangles) {
  while (mesh.triangles.size() < min_triangles) {
    graspkit::MeshShape out;
    out.vertices_O_m = mesh.vertices_O_m;
    for (const auto& t : mesh.triangles) {
      const int base = static_cast<int>(out.vertices_O_m.size());
      for (int k = 0; k < 3; ++k) {
        out.vertices_O_m.push_back(0.5 *
                                   (mesh.vertices_O_m[t[k]] + mesh.vertices_O_m[t[(k + 1) % 3]]));
      }
      const int ab = base, bc = base + 1, ca = base + 2;
      out.triangles.push_back({t[0], ab, ca});
      out.triangles.push_back({ab, t[1], bc});
      out.triangles.push_back({ca, bc, t[2]});
      out.triangles.push_back({ab, bc, ca});
    }
    mesh = std::move(out);
  }
  return mesh;
}

// 0: the shipped rounded box; 1: the same box split to >= 16 384 triangles; 2: the shipped box
// closed from open; 3: the shipped box on point contacts (torsional_friction false).
void BM_SpatialLift(benchmark::State& state) {
  const graspkit::PlanResult& plan = spatial_plan();
  if (!plan.feasible) {
    state.SkipWithError(("spatial_auto.yaml did not plan: " + plan.reason).c_str());
    return;
  }
  graspkit::ActuatorSetup setup = graspkit::actuator_setup(plan, {}, "bench");
  if (state.range(0) == 1) setup.problem.mesh = split_until(setup.problem.mesh, 16384);
  gs::SimOptions o;  // the plugin's defaults and the config's actuator stage
  o.approach = true;
  if (state.range(0) == 2) o.approach_posture = gs::ApproachPosture::kOpen;
  // The same plan on point contacts (the simulator before torsional friction): the twist
  // springs' cost is /0 against /3.
  if (state.range(0) == 3) o.torsional_friction = false;
  o.world.support.enabled = true;
  o.scenario.lift_height_m = 0.05;
  double simulated = 0.0;
  bool held = true;
  for (auto _ : state) {
    gs::GraspSimulation sim = gs::make_grasp_simulation(setup, o);
    sim.command(setup.q_target_rad, 1.0);
    while (sim.busy()) sim.advance(0.01);
    simulated += sim.world().time();
    held = held && sim.summary().held.value_or(false);
  }
  if (!held) state.SkipWithError("the lift did not hold");
  state.counters["triangles"] = static_cast<double>(setup.problem.mesh.triangles.size());
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SpatialLift)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// The nearest-surface query on the mustard bottle scan (16 384 triangles) at random centres
// within 5 mm of its surface: 0 = the box tree (with the simulation's hint, the last answer),
// 1 = the loop over all triangles. The ratio of the two is the tree's gain per query.
void BM_MeshNearestYcb(benchmark::State& state) {
  const std::filesystem::path file =
      std::filesystem::path(GRASPKIT_OBJECTS_DIR) / "mustard_bottle.stl";
  const graspkit::geometry::MeshLoadResult loaded = graspkit::geometry::load_mesh(file);
  if (!loaded.ok) {
    state.SkipWithError(("YCB scan not found: " + file.string()).c_str());
    return;
  }
  graspkit::MeshShape mesh;
  mesh.vertices_O_m = loaded.mesh.vertices_m;
  mesh.triangles = loaded.mesh.triangles;
  const gs::MeshNearest tree(mesh);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.vertices_O_m.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < 256; ++k) {
    centres.push_back(mesh.vertices_O_m[pick(rng)] +
                      Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
  }
  std::size_t k = 0;
  std::int32_t hint = -1;
  for (auto _ : state) {
    const Eigen::Vector3d& c = centres[k++ % centres.size()];
    benchmark::DoNotOptimize(state.range(0) == 0 ? tree.nearest(c, &hint)
                                                 : gs::mesh_nearest_brute_force(mesh, c));
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_MeshNearestYcb)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

#ifdef GRASPKIT_HAVE_MUJOCO
// The same second in MuJoCo at the mujoco actuator's defaults (step 1e-3 s, impratio 100); the
// model is compiled in each iteration, as configure() does for every execution.
void BM_SimulateOneSecondMujoco(benchmark::State& state) {
  namespace gm = graspkit::mujoco_sim;
  const graspkit::ActuatorSetup setup = graspkit::actuator_setup(paper_plan(), {}, "bench");
  gm::MujocoOptions o;
  o.sim.scenario.dt_s = 1e-3;
  if (state.range(0) == 1) {
    o.sim.initial_offset_m = {0.001, 0.001, 0.0};
    o.sim.initial_rpy_rad = {0.0, 0.0, -0.1};
  }
  o.sim.scenario.hold_s = 10.0;
  for (auto _ : state) {
    gm::MujocoSimulation sim = gm::make_mujoco_simulation(setup, o);
    sim.command(setup.q_target_rad, 0.0);
    for (int i = 0; i < 100; ++i) sim.advance(0.01);
    benchmark::DoNotOptimize(sim.world().body().p_WBcm);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["step_s"] = o.sim.scenario.dt_s;
}
BENCHMARK(BM_SimulateOneSecondMujoco)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
