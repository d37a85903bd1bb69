#pragma once
// Building a grasp simulation from what an actuator is configured with (ActuatorSetup): the
// world frame W is the object frame O the plan assumed; the palm is at the plan's X_OH; the
// object starts at the configured pose error; the joints start at the IK targets, open, or at a
// pre-grasp from which they close along the contact normals.
#include <optional>
#include <string>
#include <vector>

#include "graspkit/actuator.hpp"
#include "graspkit/simulation/grasp_simulation.hpp"

namespace graspkit::simulation {

// Where `start: approach` starts the joints.
enum class ApproachPosture {
  kAuto,      // pre-grasp for spatial problems, open for planar ones
  kOpen,      // every joint but each finger's first opened by approach_open_rad
  kPregrasp,  // each fingertip backed off its contact along the normal (pregrasp_posture)
};

struct SimOptions {
  Eigen::Vector3d initial_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_rpy_rad = Eigen::Vector3d::Zero();  // R = Rz(yaw) Ry(pitch) Rx(roll)
  bool approach = false;  // start clear of the object instead of at the targets
  ApproachPosture approach_posture = ApproachPosture::kAuto;
  double approach_open_rad = 0.3;      // kOpen: every joint but each finger's first opened by this
                                       // much, in the sense that moves the fingertip away from the
                                       // object
  double approach_standoff_m = 0.005;  // kPregrasp: the deepest-pressing fingertip's gap
  double object_mass_kg = 0.0;         // 0: the problem's
  double friction = -1.0;              // < 0: the problem's mu_0
  // Twist friction at the contacts (SoftContactParams::torsion) where the plan counted on it:
  // a spatial problem with grasp.torsion soft. False: point contacts for every plan.
  bool torsional_friction = true;
  WorldParams world;  // contact radius and k_e are taken from the problem
  ScenarioParams scenario;
};

// What any simulator builds its world from: the object with its mass properties, the contact,
// servo and support parameters with the problem's radius, k_e, friction and torsion filled in, the
// joints' start and the object's start pose X_WO. The palm is at setup.X_OH (W = O).
struct SimInputs {
  ObjectModel object;
  WorldParams world;
  std::vector<double> q0_rad;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  // With `start: approach`: the start posture for the report ("pre-grasp, stand-off 5 mm", or
  // why it fell back to a smaller stand-off or to open). world.servo.approach_path: the closing.
  std::string approach_note;
};

// The closing from q_start (a pre-grasp) to the targets with every fingertip centre on the
// straight line between its two positions (along its contact normal, for a pre-grasp), at
// postures at most max_step_m apart on the longest line, evenly spaced in the line parameter:
// ServoParams::approach_path. Each posture is the nearest one (a descent from the last) within
// the joint limits; nullopt (with `why`) when a finger leaves them.
[[nodiscard]] std::optional<JointPath> closing_path(const ActuatorSetup& setup,
                                                    const std::vector<double>& q_start,
                                                    double max_step_m, std::string* why = nullptr);

// The pre-grasp of `start: approach` on a spatial grasp: every fingertip centre backed off its
// target along its contact's normal, so the sphere is clear of the surface by
//   gap_i = standoff_m * dr_i / max_j dr_j        (dr_i: the target's depth into the object),
// and reached by the nearest joint posture (a descent from the target within the joint limits).
// Closing then moves every fingertip from gap_i out to depth dr_i in along its normal on the same
// clock (closing_path), so each touches when its clearance gap_i - s (gap_i + dr_i) reaches 0, at
// the same s = k / (k + 1) (k = standoff_m / max dr) for all: the fingers arrive together
// instead of the first one shoving a light object before the others touch. Returns nullopt (with
// `why`) when a finger cannot reach its pre-grasp within its limits or the sphere there is not
// clear of the object.
[[nodiscard]] std::optional<std::vector<double>> pregrasp_posture(const ActuatorSetup& setup,
                                                                  const ObjectModel& object,
                                                                  double standoff_m,
                                                                  std::string* why = nullptr);

// Throws std::invalid_argument naming what is missing (no hand, no mass, bad shape); `who`
// starts the message ("sim", "mujoco").
[[nodiscard]] SimInputs sim_inputs(const ActuatorSetup& setup, const SimOptions& options,
                                   const char* who);

// Throws as sim_inputs.
[[nodiscard]] GraspSimulation make_grasp_simulation(const ActuatorSetup& setup,
                                                    const SimOptions& options);

}  // namespace graspkit::simulation
