// One simulated second of the paper's grasp (configs/paper_pentagon.yaml, Eq. 16 targets) at the
// sim actuator's default step; the goal (issue 7) is >= 50x real time. With MuJoCo, the same
// second in the mujoco actuator at its default step beside it (issue 15: goal >= 10x).
// real_time_factor is simulated seconds per CPU second of this process (CPU, not wall time: the
// machine is shared, as in bench_paper_planner); step_s the integration step used.
#include <benchmark/benchmark.h>

#include <string>

#include "../support/paper_example.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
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
