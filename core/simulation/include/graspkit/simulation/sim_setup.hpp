#pragma once
// Building a grasp simulation from what an actuator is configured with (ActuatorSetup): the
// world frame W is the object frame O the plan assumed; the palm is at the plan's X_OH; the
// object starts at the configured pose error; the joints start at the IK targets or open.
#include "graspkit/actuator.hpp"
#include "graspkit/simulation/grasp_simulation.hpp"

namespace graspkit::simulation {

struct SimOptions {
  Eigen::Vector3d initial_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_rpy_rad = Eigen::Vector3d::Zero();  // R = Rz(yaw) Ry(pitch) Rx(roll)
  bool approach = false;           // start open instead of at the targets
  double approach_open_rad = 0.3;  // every joint but each finger's first opened by this much,
                                   // in the sense that moves the fingertip away from the object
  double object_mass_kg = 0.0;     // 0: the problem's
  double friction = -1.0;          // < 0: the problem's mu_0
  WorldParams world;               // contact radius and k_e are taken from the problem
  ScenarioParams scenario;
};

// What any simulator builds its world from: the object with its mass properties, the contact,
// servo and support parameters with the problem's radius, k_e and friction filled in, the
// joints' start and the object's start pose X_WO. The palm is at setup.X_OH (W = O).
struct SimInputs {
  ObjectModel object;
  WorldParams world;
  std::vector<double> q0_rad;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

// Throws std::invalid_argument naming what is missing (no hand, no mass, bad shape); `who`
// starts the message ("sim", "mujoco").
[[nodiscard]] SimInputs sim_inputs(const ActuatorSetup& setup, const SimOptions& options,
                                   const char* who);

// Throws as sim_inputs.
[[nodiscard]] GraspSimulation make_grasp_simulation(const ActuatorSetup& setup,
                                                    const SimOptions& options);

}  // namespace graspkit::simulation
