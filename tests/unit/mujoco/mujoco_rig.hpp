#pragma once
// Small worlds for the mujoco tests: a square prism and a hand of one-hinge fingers whose
// fingertip centres sit exactly where a test puts them (q = 0), and the paper's grasp in MuJoCo.
#include <memory>
#include <vector>

#include "../simulation/paper_sim.hpp"
#include "mujoco_simulation.hpp"

namespace graspkit::mujoco_sim::testing {

inline constexpr double kRadius = 0.012;  // the paper's fingertip, m
inline constexpr double kKe = 4.2e5;      // its stiffness k_e, N/m^2 (Eq. 1)

// One finger per centre; each has one hinge about z through its fingertip centre, so q = 0
// leaves the centre where it is.
inline std::shared_ptr<const HandModel> point_hand(const std::vector<Eigen::Vector3d>& centres) {
  auto hand = std::make_shared<HandModel>();
  for (const Eigen::Vector3d& c : centres) {
    FingerModel f;
    JointModel j;
    j.X_PJ.translation() = c;
    j.lower_rad = -1.0;
    j.upper_rad = 1.0;
    f.joints.push_back(j);
    f.tip_radius_m = kRadius;
    hand->fingers.push_back(f);
  }
  return hand;
}

// A cube of side `side_m` standing on z = 0 of O, centred on the z axis.
inline simulation::SimInputs cube_inputs(std::size_t fingers, double side_m, double mass_kg,
                                         const Eigen::Vector3d& gravity_W) {
  simulation::SimInputs in;
  const double h = side_m / 2;
  in.object.prism.polygon_O_m = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  in.object.prism.height_m = side_m;
  in.object.mass = simulation::prism_mass_properties(in.object.prism, mass_kg);
  in.world.gravity_W = gravity_W;
  in.world.contact.radius_m = kRadius;
  in.world.contact.k_e = kKe;
  in.world.contact.friction = 0.5;
  in.q0_rad.assign(fingers, 0.0);
  return in;
}

// The paper grasp (configs/paper_pentagon.yaml) in MuJoCo, with the short horizons of the sim
// tests; commands the IK targets and runs until done.
inline MujocoOptions short_mujoco_options() {
  MujocoOptions o;
  o.sim = simulation::testing::short_options();
  o.sim.scenario.dt_s = 1e-3;  // the plugin's default step
  return o;
}

inline MujocoSimulation run_paper_mujoco(const PlanResult& plan, const MujocoOptions& o) {
  const ActuatorSetup setup = actuator_setup(plan, {}, "test");
  MujocoSimulation sim = make_mujoco_simulation(setup, o);
  sim.command(setup.q_target_rad, 0.0);
  for (int i = 0; i < 100000 && sim.busy(); ++i) sim.advance(0.01);
  return sim;
}

}  // namespace graspkit::mujoco_sim::testing
