// Actuator `sim`: the soft-fingertip grasp simulation (core/simulation, docs/simulation.md)
// behind the same lifecycle as a servo driver. configure() builds the world from the plan (the
// object where the plan assumed it, plus the configured pose error; the palm at X_OH; the joints
// at the targets or open), wait() integrates, read() returns the simulated servos, report()
// judges the grasp and writes the time series.
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "graspkit/core/atomic_file.hpp"
#include "graspkit/plugin.hpp"
#include "graspkit/simulation/sim_setup.hpp"

namespace graspkit::plugins {
namespace {

using simulation::GraspSimulation;

Eigen::Vector3d three(const Params& p, const char* key) {
  const std::vector<double>& v = p.get_vector(key);
  if (v.size() != 3) throw ParamError(key, "needs 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

class SimActuator final : public Actuator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "initial_offset",
       .type = ParamType::kVector,
       .default_yaml = "[0, 0, 0]",
       .unit = "m",
       .min = -0.1,
       .max = 0.1,
       .doc = "object position error [x, y, z]: O_obj starts here instead of at the plan's origin"},
      {.name = "initial_rotation",
       .type = ParamType::kVector,
       .default_yaml = "[0, 0, 0]",
       .unit = "rad",
       .min = -3.2,
       .max = 3.2,
       .doc = "object rotation error [roll, pitch, yaw] (R = Rz Ry Rx); the paper's theta is yaw"},
      {.name = "start",
       .type = ParamType::kString,
       .default_yaml = "targets",
       .choices = "targets|approach",
       .doc = "targets: the joints start at the IK targets (paper Sec. 6.2); approach: they start "
              "open and move to the targets over execution.duration"},
      {.name = "approach_open",
       .type = ParamType::kDouble,
       .default_yaml = "0.3",
       .unit = "rad",
       .min = 0.0,
       .max = 1.5,
       .doc = "open posture for start: approach: every joint but each finger's first (the "
              "flexions of the reference hand) this much less than its target"},
      {.name = "hold_time",
       .type = ParamType::kDouble,
       .default_yaml = "1.0",
       .unit = "s",
       .min = 0.0,
       .max = 600.0,
       .doc = "hold after the joints arrive, before the lift"},
      {.name = "lift_height",
       .type = ParamType::kDouble,
       .default_yaml = "0.0",
       .unit = "m",
       .min = 0.0,
       .max = 1.0,
       .doc = "raise the hand this much after the hold (0 = no lift)"},
      {.name = "lift_speed",
       .type = ParamType::kDouble,
       .default_yaml = "0.05",
       .unit = "m/s",
       .min = 1e-4,
       .max = 2.0,
       .doc = "mean lift speed (cosine profile, peak pi/2 times this)"},
      {.name = "lift_hold",
       .type = ParamType::kDouble,
       .default_yaml = "0.5",
       .unit = "s",
       .min = 0.0,
       .max = 600.0,
       .doc = "hold after the lift before judging held/dropped"},
      {.name = "step",
       .type = ParamType::kDouble,
       .default_yaml = "2e-4",
       .unit = "s",
       .min = 1e-6,
       .max = 1e-3,
       .doc = "fixed integration step (semi-implicit Euler); stable for the default contact "
              "parameters up to ~6e-4 s"},
      {.name = "record_period",
       .type = ParamType::kDouble,
       .default_yaml = "1e-3",
       .unit = "s",
       .min = 1e-6,
       .max = 1.0,
       .doc = "CSV sample period"},
      {.name = "gravity",
       .type = ParamType::kVector,
       .default_yaml = "[0, 0, -9.81]",
       .unit = "m/s^2",
       .doc = "gravity in the world frame W (the plan's object frame)"},
      {.name = "object_mass",
       .type = ParamType::kDouble,
       .default_yaml = "0.0",
       .unit = "kg",
       .min = 0.0,
       .max = 100.0,
       .doc = "0: use object.mass of the config"},
      {.name = "c_xi",
       .type = ParamType::kDouble,
       .default_yaml = "1.0",
       .unit = "N s/m^3",
       .min = 0.0,
       .max = 1e9,
       .doc = "xi = c_xi pi dr (2r - dr) in f = k_e dr^2 + xi d(dr)/dt"},
      {.name = "stick_stiffness",
       .type = ParamType::kDouble,
       .default_yaml = "2e5",
       .unit = "N/m",
       .min = 1.0,
       .max = 1e8,
       .doc = "tangential spring of a sticking contact (stick-slip friction)"},
      {.name = "stick_damping",
       .type = ParamType::kDouble,
       .default_yaml = "20.0",
       .unit = "N s/m",
       .min = 0.0,
       .max = 1e4,
       .doc = "tangential damping of a sticking contact"},
      {.name = "friction",
       .type = ParamType::kDouble,
       .default_yaml = "-1",
       .min = -1.0,
       .max = 10.0,
       .doc = "Coulomb mu at the fingertips; -1: grasp.friction of the config"},
      {.name = "support",
       .type = ParamType::kBool,
       .default_yaml = "false",
       .doc = "a support plane z = 0 (W) under the object, until it lifts off"},
      {.name = "support_stiffness",
       .type = ParamType::kDouble,
       .default_yaml = "1e4",
       .unit = "N/m",
       .min = 1.0,
       .max = 1e7,
       .doc = "per support point (the base's vertices)"},
      {.name = "support_damping",
       .type = ParamType::kDouble,
       .default_yaml = "20.0",
       .unit = "N s/m",
       .min = 0.0,
       .max = 1e4,
       .doc = "per support point"},
      {.name = "servo_time_constant",
       .type = ParamType::kDouble,
       .default_yaml = "0.02",
       .unit = "s",
       .min = 1e-4,
       .max = 10.0,
       .doc = "first-order lag of each joint servo"},
      {.name = "servo_max_speed",
       .type = ParamType::kDouble,
       .default_yaml = "6.0",
       .unit = "rad/s",
       .min = 1e-3,
       .max = 100.0,
       .doc = "joint speed limit (DRS-0201 at 7.4 V: 7.1 rad/s no load)"},
      {.name = "servo_stall_torque",
       .type = ParamType::kDouble,
       .default_yaml = "2.35",
       .unit = "N m",
       .min = 1e-3,
       .max = 100.0,
       .doc = "a fault is read when the contacts demand more (DRS-0201 at 7.4 V)"},
      {.name = "converged_speed",
       .type = ParamType::kDouble,
       .default_yaml = "1e-3",
       .unit = "m/s",
       .min = 0.0,
       .doc = "converged: object speed below this in the window"},
      {.name = "converged_angular_speed",
       .type = ParamType::kDouble,
       .default_yaml = "1e-2",
       .unit = "rad/s",
       .min = 0.0,
       .doc = "converged: angular speed below this in the window"},
      {.name = "settle_window",
       .type = ParamType::kDouble,
       .default_yaml = "0.1",
       .unit = "s",
       .min = 0.0,
       .doc = "the end of the hold over which convergence is judged"},
      {.name = "held_tolerance",
       .type = ParamType::kDouble,
       .default_yaml = "0.005",
       .unit = "m",
       .min = 0.0,
       .doc = "held: after the lift the object is this close to where the hand took it"},
      {.name = "lost_distance",
       .type = ParamType::kDouble,
       .default_yaml = "0.02",
       .unit = "m",
       .min = 0.0,
       .doc = "lost: farther than this from where the hand took it, or < 2 contacts"},
      {.name = "write_csv",
       .type = ParamType::kBool,
       .default_yaml = "true",
       .doc = "write <run>-sim.csv into the output folder"},
  };

  explicit SimActuator(const Params& p) {
    simulation::ScenarioParams& sc = o_.scenario;
    simulation::WorldParams& w = o_.world;
    o_.initial_offset_m = three(p, "initial_offset");
    o_.initial_rpy_rad = three(p, "initial_rotation");
    w.gravity_W = three(p, "gravity");
    o_.approach = p.get_string("start") == "approach";
    o_.approach_open_rad = p.get_double("approach_open");
    o_.object_mass_kg = p.get_double("object_mass");
    o_.friction = p.get_double("friction");
    write_csv_ = p.get_bool("write_csv");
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
    if (sc.record_period_s < sc.dt_s)
      throw ParamError("record_period", "must not be shorter than step");
    w.contact.c_xi = p.get_double("c_xi");
    w.contact.stick_stiffness = p.get_double("stick_stiffness");
    w.contact.stick_damping = p.get_double("stick_damping");
    w.support.enabled = p.get_bool("support");
    w.support.stiffness = p.get_double("support_stiffness");
    w.support.damping = p.get_double("support_damping");
    w.servo.time_constant_s = p.get_double("servo_time_constant");
    w.servo.max_speed_rad_s = p.get_double("servo_max_speed");
    w.servo.stall_torque_nm = p.get_double("servo_stall_torque");
  }

 protected:
  void on_configure(const ActuatorSetup& setup) override {
    sim_.emplace(simulation::make_grasp_simulation(setup, o_));
    output_dir_ = setup.output_dir;
    run_name_ = setup.run_name.empty() ? std::string("run") : setup.run_name;
    wall_s_ = 0.0;
  }
  void on_activate() override {}
  void on_command(const JointCommand& c) override { sim_->command(c.q_rad, c.duration_s); }
  JointState on_read() override {
    JointState s;
    s.q_rad = sim_->world().servos().q();
    s.qdot_rad_s = sim_->world().servos().qdot();
    s.stamp_s = sim_->world().time();
    s.busy = sim_->busy();
    if (sim_->world().torque_ratio() > 1.0) {
      s.faults.push_back("joint torque demanded by the contacts exceeds the servo stall torque");
    }
    return s;
  }
  void on_wait(double seconds) override {
    const auto t0 = std::chrono::steady_clock::now();
    sim_->advance(seconds);
    wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ExecutionReport on_report() override {
    const simulation::SimSummary s = sim_->summary();
    ExecutionReport r;
    r.status = s.reason.empty() ? StageStatus::kOk : StageStatus::kFailed;
    r.reason = s.reason;
    ReportValue csv;
    if (write_csv_ && !output_dir_.empty()) {
      const std::filesystem::path file = output_dir_ / (run_name_ + "-sim.csv");
      write_file_atomically(file, sim_->csv());
      csv = file.string();
    }
    ReportValue held;
    if (s.held) held = *s.held;
    r.fields = {{"converged", s.converged},
                {"held", held},
                {"final_position_error_m", s.final_position_error_m},
                {"final_rotation_error_rad", s.final_rotation_error_rad},
                {"max_slip_m", s.max_slip_m},
                {"csv", csv},
                {"lost", s.lost},
                {"settling_time_s", s.settling_time_s},
                {"final_x_m", s.final_position_m.x()},
                {"final_y_m", s.final_position_m.y()},
                {"final_z_m", s.final_position_m.z()},
                {"final_roll_rad", s.final_rpy_rad.x()},
                {"final_pitch_rad", s.final_rpy_rad.y()},
                {"final_yaw_rad", s.final_rpy_rad.z()},
                {"contacts_at_hold_end", static_cast<double>(s.contacts_at_hold_end)},
                {"contacts_at_end", static_cast<double>(s.contacts_at_end)},
                {"max_speed_in_window_m_s", s.max_speed_in_window_m_s},
                {"max_torque_ratio", s.max_torque_ratio},
                {"simulated_s", s.simulated_s},
                {"steps", static_cast<double>(s.steps)},
                {"step_s", o_.scenario.dt_s},
                {"real_time_factor", wall_s_ > 0 ? s.simulated_s / wall_s_ : 0.0}};
    if (s.held) r.fields.emplace_back("lift_error_m", s.lift_error_m);
    return r;
  }
  void on_deactivate() noexcept override {}

 private:
  simulation::SimOptions o_;
  bool write_csv_ = true;
  std::optional<GraspSimulation> sim_;
  std::filesystem::path output_dir_;
  std::string run_name_;
  double wall_s_ = 0.0;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(graspkit::plugins::SimActuator, graspkit::Actuator, "sim",
                                       "Simulated hand and object: soft-fingertip grasp dynamics "
                                       "(Arimoto contact, stick-slip friction, hold and lift)"))
