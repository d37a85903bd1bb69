#pragma once
// The MuJoCo model of a grasp, written as MJCF text from what the plan already has: the hand's
// finger chains as the core built them from the URDF (joint origins, axes and limits; the
// fingertip spheres of radius r), the palm pose, the object (its prism or mesh, with the mass
// properties core/simulation computes), the support plane and gravity.
//
// Why MJCF from the HandModel and not MuJoCo's own URDF import: 2.2.2 has no model-editing API,
// so a loaded URDF would have to be saved as MJCF and edited as text anyway (actuators, the
// object, contact pairs, excludes); the HandModel is that URDF's chains already, with the same
// joint limits, and the fingertip centres the IK aimed at. Only the fingertip spheres collide,
// as in `sim`: every geom has contype = conaffinity = 0 and the contacts are explicit <pair>s
// (fingertip-object, support-object).
//
// The hand moves kinematically, like `sim`'s servos: a slide joint (the lift) and the finger
// hinges are set to the servo trajectory before every step (MujocoWorld). Their armature is huge
// so that within a step the solver treats the hand as immovable, as a kinematic hand is.
#include <Eigen/Geometry>
#include <string>

#include "graspkit/hand.hpp"
#include "graspkit/simulation/sim_setup.hpp"

namespace graspkit::mujoco_sim {

struct SolverOptions {
  double timestep_s = 1e-3;
  double impratio = 100.0;    // friction-to-normal impedance ratio: less creep when larger
  int noslip_iterations = 0;  // MuJoCo's post-solver that removes the remaining creep
};

// Names in the generated model.
inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kObjectGeom = "object";
inline constexpr const char* kLiftJoint = "lift";
inline constexpr const char* kSupportPair = "support";
// Fingertip geom and pair of finger i: "tip<i>" (0-based, the hand's finger order).
std::string tip_name(std::size_t finger);
// Hinge k of the hand (all fingers' joints in order): "q<k>".
std::string hinge_name(std::size_t joint);

// The model; the fingertip pairs' solref is a placeholder that fingertip_contact.hpp sets after
// loading (it depends on the compiled inverse weights).
[[nodiscard]] std::string grasp_mjcf(const HandModel& hand, const Eigen::Isometry3d& X_WH,
                                     const simulation::SimInputs& in, const SolverOptions& solver);

}  // namespace graspkit::mujoco_sim
