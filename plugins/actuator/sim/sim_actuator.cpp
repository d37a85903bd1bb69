// Actuator `sim`: the soft-fingertip grasp simulation (core/simulation, docs/simulation.md)
// behind the same lifecycle as a servo driver. configure() builds the world from the plan (the
// object where the plan assumed it, plus the configured pose error; the palm at X_OH; the joints
// at the targets or open), wait() integrates, read() returns the simulated servos, report()
// judges the grasp and writes the time series.
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "graspkit/util/atomic_file.hpp"
#include "graspkit/plugin.hpp"
#include "graspkit/simulation/sim_params.hpp"
#include "graspkit/simulation/sim_report.hpp"
#include "graspkit/simulation/sim_setup.hpp"

namespace graspkit::plugins {
namespace {

using simulation::GraspSimulation;

class SimActuator final : public Actuator {
 public:
  static constexpr ParamDecl kOwnContactParams[] = {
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
  };
  static constexpr ParamDecl kOwnSupportParams[] = {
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
  };
  static constexpr auto kParams = concat_params(
      simulation::kSimPoseAndPhaseParams, kOwnContactParams, simulation::kSimFrictionParams,
      kOwnSupportParams, simulation::kSimServoAndJudgeParams);

  explicit SimActuator(const Params& p) {
    simulation::read_shared_sim_params(p, o_);
    simulation::WorldParams& w = o_.world;
    write_csv_ = p.get_bool("write_csv");
    w.contact.c_xi = p.get_double("c_xi");
    w.contact.stick_stiffness = p.get_double("stick_stiffness");
    w.contact.stick_damping = p.get_double("stick_damping");
    w.support.stiffness = p.get_double("support_stiffness");
    w.support.damping = p.get_double("support_damping");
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
    r.fields = simulation::summary_fields(s, o_.scenario.dt_s, wall_s_, csv);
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
