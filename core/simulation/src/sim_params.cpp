#include "graspkit/simulation/sim_params.hpp"

#include <string>

namespace graspkit::simulation {
namespace {

Eigen::Vector3d three(const Params& p, const char* key) {
  const std::vector<double>& v = p.get_vector(key);
  if (v.size() != 3) throw ParamError(key, "needs 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

}  // namespace

void read_shared_sim_params(const Params& p, SimOptions& o) {
  ScenarioParams& sc = o.scenario;
  WorldParams& w = o.world;
  o.initial_offset_m = three(p, "initial_offset");
  o.initial_rpy_rad = three(p, "initial_rotation");
  w.gravity_W = three(p, "gravity");
  o.approach = p.get_string("start") == "approach";
  sc.report_closing = o.approach;
  const std::string posture = p.get_string("approach_posture");
  o.approach_posture = posture == "open"       ? ApproachPosture::kOpen
                       : posture == "pregrasp" ? ApproachPosture::kPregrasp
                                               : ApproachPosture::kAuto;
  o.approach_open_rad = p.get_double("approach_open");
  o.approach_standoff_m = p.get_double("approach_standoff");
  o.object_mass_kg = p.get_double("object_mass");
  o.friction = p.get_double("friction");
  sc.dt_s = p.get_double("step");
  sc.record_period_s = p.get_double("record_period");
  sc.hold_s = p.get_double("hold_time");
  sc.lift_height_m = p.get_double("lift_height");
  sc.lift_speed_m_s = p.get_double("lift_speed");
  sc.lift_hold_s = p.get_double("lift_hold");
  sc.converged_speed_m_s = p.get_double("converged_speed");
  sc.converged_angular_speed_rad_s = p.get_double("converged_angular_speed");
  sc.settle_window_s = p.get_double("settle_window");
  sc.held_tolerance_m = p.get_double("held_tolerance");
  sc.lost_distance_m = p.get_double("lost_distance");
  if (sc.record_period_s < sc.dt_s) {
    throw ParamError("record_period", "must not be shorter than step");
  }
  w.support.enabled = p.get_bool("support");
  w.servo.time_constant_s = p.get_double("servo_time_constant");
  w.servo.max_speed_rad_s = p.get_double("servo_max_speed");
  w.servo.stall_torque_nm = p.get_double("servo_stall_torque");
}

}  // namespace graspkit::simulation
