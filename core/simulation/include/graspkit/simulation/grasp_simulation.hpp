#pragma once
// The `sim` actuator's simulation: our own physics (GraspWorld) run through the shared grasp
// scenario (scenario.hpp: moving -> hold -> lift -> lift hold -> done, the record, the summary).
#include <string>
#include <vector>

#include "graspkit/simulation/grasp_world.hpp"
#include "graspkit/simulation/scenario.hpp"

namespace graspkit::simulation {

class GraspSimulation {
 public:
  using Phase = Scenario::Phase;

  // approach: the start posture as the report names it (SimInputs::approach_note).
  GraspSimulation(GraspWorld world, ScenarioParams scenario, std::string approach = {})
      : world_(std::move(world)), scenario_(scenario, world_), approach_(std::move(approach)) {}

  void command(const std::vector<double>& q_goal, double duration_s) {
    scenario_.command(world_, q_goal, duration_s);
  }
  void advance(double seconds) { scenario_.advance(world_, seconds); }
  bool busy() const { return scenario_.busy(); }
  Phase phase() const { return scenario_.phase(); }
  const GraspWorld& world() const { return world_; }
  const std::vector<Sample>& samples() const { return scenario_.samples(); }
  SimSummary summary() const {
    SimSummary s = scenario_.summary(world_);
    s.approach = approach_;
    return s;
  }
  std::string csv() const { return scenario_.csv(world_); }

 private:
  GraspWorld world_;
  Scenario scenario_;
  std::string approach_;
};

}  // namespace graspkit::simulation
