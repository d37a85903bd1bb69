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
#include "graspkit/simulation/grasp_simulation.hpp"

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
      {.name = "initial_offset", .type = ParamType::kVector, .default_yaml = "[0, 0, 0]",
       .unit = "m", .min = -0.1, .max = 0.1,
       .doc = "object position error [x, y, z]: O_obj starts here instead of at the plan's origin"},
      {.name = "initial_rotation", .type = ParamType::kVector, .default_yaml = "[0, 0, 0]",
       .unit = "rad", .min = -3.2, .max = 3.2,
       .doc = "object rotation error [roll, pitch, yaw] (R = Rz Ry Rx); the paper's theta is yaw"},
      {.name = "start", .type = ParamType::kString, .default_yaml = "targets",
       .choices = "targets|approach",
       .doc = "targets: the joints start at the IK targets (paper Sec. 6.2); approach: they start "
              "open and move to the targets over execution.duration"},
      {.name = "approach_open", .type = ParamType::kDouble, .default_yaml = "0.3", .unit = "rad",
       .min = 0.0, .max = 1.5,
       .doc = "open posture for start: approach: every joint but each finger's first (the "
              "flexions of the reference hand) this much less than its target"},
      {.name = "hold_time", .type = ParamType::kDouble, .default_yaml = "1.0", .unit = "s",
       .min = 0.0, .max = 600.0, .doc = "hold after the joints arrive, before the lift"},
      {.name = "lift_height", .type = ParamType::kDouble, .default_yaml = "0.0", .unit = "m",
       .min = 0.0, .max = 1.0, .doc = "raise the hand this much after the hold (0 = no lift)"},
      {.name = "lift_speed", .type = ParamType::kDouble, .default_yaml = "0.05", .unit = "m/s",
       .min = 1e-4, .max = 2.0, .doc = "mean lift speed (cosine profile, peak pi/2 times this)"},
      {.name = "lift_hold", .type = ParamType::kDouble, .default_yaml = "0.5", .unit = "s",
       .min = 0.0, .max = 600.0, .doc = "hold after the lift before judging held/dropped"},
      {.name = "step", .type = ParamType::kDouble, .default_yaml = "2e-4", .unit = "s",
       .min = 1e-6, .max = 1e-3,
       .doc = "fixed integration step (semi-implicit Euler); stable for the default contact "
              "parameters up to ~6e-4 s"},
      {.name = "record_period", .type = ParamType::kDouble, .default_yaml = "1e-3", .unit = "s",
       .min = 1e-6, .max = 1.0, .doc = "CSV sample period"},
      {.name = "gravity", .type = ParamType::kVector, .default_yaml = "[0, 0, -9.81]",
       .unit = "m/s^2", .doc = "gravity in the world frame W (the plan's object frame)"},
      {.name = "object_mass", .type = ParamType::kDouble, .default_yaml = "0.0", .unit = "kg",
       .min = 0.0, .max = 100.0, .doc = "0: use object.mass of the config"},
      {.name = "c_xi", .type = ParamType::kDouble, .default_yaml = "1.0", .unit = "N s/m^3",
       .min = 0.0, .max = 1e9, .doc = "xi = c_xi pi dr (2r - dr) in f = k_e dr^2 + xi d(dr)/dt"},
      {.name = "stick_stiffness", .type = ParamType::kDouble, .default_yaml = "2e5",
       .unit = "N/m", .min = 1.0, .max = 1e8,
       .doc = "tangential spring of a sticking contact (stick-slip friction)"},
      {.name = "stick_damping", .type = ParamType::kDouble, .default_yaml = "20.0",
       .unit = "N s/m", .min = 0.0, .max = 1e4, .doc = "tangential damping of a sticking contact"},
      {.name = "friction", .type = ParamType::kDouble, .default_yaml = "-1", .min = -1.0,
       .max = 10.0, .doc = "Coulomb mu at the fingertips; -1: grasp.friction of the config"},
      {.name = "support", .type = ParamType::kBool, .default_yaml = "false",
       .doc = "a support plane z = 0 (W) under the object, until it lifts off"},
      {.name = "support_stiffness", .type = ParamType::kDouble, .default_yaml = "1e4",
       .unit = "N/m", .min = 1.0, .max = 1e7, .doc = "per support point (the base's vertices)"},
      {.name = "support_damping", .type = ParamType::kDouble, .default_yaml = "20.0",
       .unit = "N s/m", .min = 0.0, .max = 1e4, .doc = "per support point"},
      {.name = "servo_time_constant", .type = ParamType::kDouble, .default_yaml = "0.02",
       .unit = "s", .min = 1e-4, .max = 10.0, .doc = "first-order lag of each joint servo"},
      {.name = "servo_max_speed", .type = ParamType::kDouble, .default_yaml = "6.0",
       .unit = "rad/s", .min = 1e-3, .max = 100.0,
       .doc = "joint speed limit (DRS-0201 at 7.4 V: 7.1 rad/s no load)"},
      {.name = "servo_stall_torque", .type = ParamType::kDouble, .default_yaml = "2.35",
       .unit = "N m", .min = 1e-3, .max = 100.0,
       .doc = "a fault is read when the contacts demand more (DRS-0201 at 7.4 V)"},
      {.name = "converged_speed", .type = ParamType::kDouble, .default_yaml = "1e-3",
       .unit = "m/s", .min = 0.0, .doc = "converged: object speed below this in the window"},
      {.name = "converged_angular_speed", .type = ParamType::kDouble, .default_yaml = "1e-2",
       .unit = "rad/s", .min = 0.0, .doc = "converged: angular speed below this in the window"},
      {.name = "settle_window", .type = ParamType::kDouble, .default_yaml = "0.1", .unit = "s",
       .min = 0.0, .doc = "the end of the hold over which convergence is judged"},
      {.name = "held_tolerance", .type = ParamType::kDouble, .default_yaml = "0.005", .unit = "m",
       .min = 0.0, .doc = "held: after the lift the object is this close to where the hand took it"},
      {.name = "lost_distance", .type = ParamType::kDouble, .default_yaml = "0.02", .unit = "m",
       .min = 0.0, .doc = "lost: farther than this from where the hand took it, or < 2 contacts"},
      {.name = "write_csv", .type = ParamType::kBool, .default_yaml = "true",
       .doc = "write <run>-sim.csv into the output folder"},
  };

  explicit SimActuator(const Params& p)
      : offset_(three(p, "initial_offset")),
        rotation_(three(p, "initial_rotation")),
        gravity_(three(p, "gravity")),
        approach_(p.get_string("start") == "approach"),
        approach_open_(p.get_double("approach_open")),
        object_mass_(p.get_double("object_mass")),
        friction_(p.get_double("friction")),
        write_csv_(p.get_bool("write_csv")) {
    scenario_.dt_s = p.get_double("step");
    scenario_.record_period_s = p.get_double("record_period");
    scenario_.hold_s = p.get_double("hold_time");
    scenario_.lift_height_m = p.get_double("lift_height");
    scenario_.lift_speed_m_s = p.get_double("lift_speed");
    scenario_.lift_hold_s = p.get_double("lift_hold");
    scenario_.converged_speed_m_s = p.get_double("converged_speed");
    scenario_.converged_angular_speed_rad_s = p.get_double("converged_angular_speed");
    scenario_.settle_window_s = p.get_double("settle_window");
    scenario_.held_tolerance_m = p.get_double("held_tolerance");
    scenario_.lost_distance_m = p.get_double("lost_distance");
    if (scenario_.record_period_s < scenario_.dt_s) {
      throw ParamError("record_period", "must not be shorter than step");
    }
    world_.contact.c_xi = p.get_double("c_xi");
    world_.contact.stick_stiffness = p.get_double("stick_stiffness");
    world_.contact.stick_damping = p.get_double("stick_damping");
    world_.support.enabled = p.get_bool("support");
    world_.support.stiffness = p.get_double("support_stiffness");
    world_.support.damping = p.get_double("support_damping");
    world_.servo.time_constant_s = p.get_double("servo_time_constant");
    world_.servo.max_speed_rad_s = p.get_double("servo_max_speed");
    world_.servo.stall_torque_nm = p.get_double("servo_stall_torque");
  }

 protected:
  void on_configure(const ActuatorSetup& setup) override {
    if (!setup.hand) throw std::invalid_argument("sim: the setup has no hand");
    simulation::ObjectModel object;
    object.prism = setup.problem.prism;
    object.mesh = setup.problem.mesh;
    const double mass = object_mass_ > 0 ? object_mass_ : setup.problem.object_mass_kg;
    if (!(mass > 0)) {
      throw std::invalid_argument(
          "sim: the object has no mass: set object.mass or stages.actuator.with.object_mass");
    }
    object.mass = object.mesh.triangles.empty()
                      ? simulation::prism_mass_properties(object.prism, mass)
                      : simulation::mesh_mass_properties(object.mesh, mass);
    simulation::WorldParams world = world_;
    world.gravity_W = gravity_;
    world.contact.radius_m = setup.problem.fingertip.radius_m;
    world.contact.k_e = setup.problem.fingertip.stiffness_n_per_m2;
    world.contact.friction = friction_ >= 0 ? friction_ : setup.problem.friction;
    world.support.friction = world.contact.friction;
    std::vector<double> q0 = setup.q_target_rad;
    if (approach_) {
      std::size_t k = 0;
      for (const FingerModel& f : setup.hand->fingers) {
        for (std::size_t j = 0; j < f.joints.size(); ++j, ++k) {
          if (j > 0 && k < q0.size()) {
            q0[k] = std::max(f.joints[j].lower_rad, q0[k] - approach_open_);
          }
        }
      }
    }
    // W is the object frame the plan assumed; the object starts off it by the pose error.
    const Eigen::Isometry3d X_WO =
        Eigen::Translation3d(offset_) * Eigen::AngleAxisd(rotation_.z(), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(rotation_.y(), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(rotation_.x(), Eigen::Vector3d::UnitX());
    sim_.emplace(simulation::GraspWorld(setup.hand, std::move(object), world, setup.X_OH,
                                        std::move(q0), X_WO),
                 scenario_);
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
                {"step_s", scenario_.dt_s},
                {"real_time_factor", wall_s_ > 0 ? s.simulated_s / wall_s_ : 0.0}};
    if (s.held) r.fields.emplace_back("lift_error_m", s.lift_error_m);
    return r;
  }
  void on_deactivate() noexcept override {}

 private:
  Eigen::Vector3d offset_, rotation_, gravity_;
  bool approach_;
  double approach_open_, object_mass_, friction_;
  bool write_csv_;
  simulation::ScenarioParams scenario_;
  simulation::WorldParams world_;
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
