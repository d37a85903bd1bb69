#pragma once
// The `mujoco` actuator's simulation: MujocoWorld run through the grasp scenario shared with
// `sim` (core/simulation/scenario.hpp), built from the same SimInputs as `sim`'s world.
#include <memory>
#include <string>
#include <vector>

#include "graspkit/actuator.hpp"
#include "graspkit/simulation/scenario.hpp"
#include "graspkit/simulation/sim_setup.hpp"
#include "mujoco_world.hpp"

namespace graspkit::mujoco_sim {

struct MujocoOptions {
  simulation::SimOptions sim;  // the parameters shared with `sim`; scenario.dt_s is the step
  SolverOptions solver;        // its timestep is taken from sim.scenario.dt_s
};

class MujocoSimulation {
 public:
  using Phase = simulation::Scenario::Phase;

  MujocoSimulation(MujocoWorld world, simulation::ScenarioParams scenario)
      : world_(std::move(world)), scenario_(scenario, world_) {}

  void command(const std::vector<double>& q_goal, double duration_s) {
    scenario_.command(world_, q_goal, duration_s);
  }
  void advance(double seconds) { scenario_.advance(world_, seconds); }
  bool busy() const { return scenario_.busy(); }
  Phase phase() const { return scenario_.phase(); }
  const MujocoWorld& world() const { return world_; }
  const std::vector<simulation::Sample>& samples() const { return scenario_.samples(); }
  simulation::SimSummary summary() const { return scenario_.summary(world_); }
  std::string csv() const { return scenario_.csv(world_); }

 private:
  MujocoWorld world_;
  simulation::Scenario scenario_;
};

// Throws std::invalid_argument (setup) or MujocoError (model).
[[nodiscard]] inline MujocoSimulation make_mujoco_simulation(const ActuatorSetup& setup,
                                                             const MujocoOptions& options) {
  const simulation::SimInputs in = simulation::sim_inputs(setup, options.sim, "mujoco");
  SolverOptions solver = options.solver;
  solver.timestep_s = options.sim.scenario.dt_s;
  return MujocoSimulation(MujocoWorld(setup.hand, setup.X_OH, in, solver), options.sim.scenario);
}

}  // namespace graspkit::mujoco_sim
