#pragma once
// The paper's grasp (configs/paper_pentagon.yaml, Eq. 16 unless overridden) planned through the
// pipeline and simulated through the same setup the `sim` actuator builds.
#include <string>
#include <vector>

#include "graspkit/execution/execution.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/simulation/sim_setup.hpp"

namespace graspkit::simulation::testing {

inline PlanResult paper_plan(const std::vector<std::string>& overrides = {}) {
  const Config config = Config::load_file(
      std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml", overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

// Short horizons for CI: the grasp settles in tens of ms (docs/simulation.md).
inline SimOptions short_options() {
  SimOptions o;
  o.scenario.hold_s = 0.4;
  o.scenario.settle_window_s = 0.1;
  o.scenario.lift_hold_s = 0.2;
  return o;
}

// Commands the IK targets (playtime 0: the joints are already there) and runs until done.
inline GraspSimulation run_paper(const PlanResult& plan, const SimOptions& o,
                                 const Eigen::Vector3d& palm_shift = Eigen::Vector3d::Zero()) {
  ActuatorSetup setup = actuator_setup(plan, {}, "test");
  setup.X_OH.translation() += palm_shift;
  GraspSimulation sim = make_grasp_simulation(setup, o);
  sim.command(setup.q_target_rad, 0.0);
  for (int i = 0; i < 100000 && sim.busy(); ++i) sim.advance(0.01);
  return sim;
}

}  // namespace graspkit::simulation::testing
