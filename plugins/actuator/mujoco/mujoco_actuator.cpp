// Actuator `mujoco`: the grasp of the plan executed in MuJoCo 2.2.2 (docs/simulation.md). The
// same parameters, scenario, report fields and CSV columns as `sim` wherever they mean the same
// thing, so `--set stages.actuator.plugin=mujoco` is the only change a user makes; what differs
// is the physics: MuJoCo's soft contact fitted to f = k_e dr^2 and its elliptic friction cone
// instead of our Arimoto contact with stick-slip friction.
#include <chrono>
#include <optional>
#include <string_view>

#include "graspkit/util/atomic_file.hpp"
#include "graspkit/plugin.hpp"
#include "graspkit/simulation/sim_params.hpp"
#include "graspkit/simulation/sim_report.hpp"
#include "mujoco_errors.hpp"
#include "mujoco_simulation.hpp"

namespace graspkit::plugins {
namespace {

using mujoco_sim::MujocoSimulation;

// kSimPoseAndPhaseParams with MuJoCo's own default step and its explanation.
constexpr auto mujoco_pose_and_phase_params() {
  auto table = with_doc(concat_params(simulation::kSimPoseAndPhaseParams), "step",
                        "fixed time step of mj_step (Euler); 1e-3 s gives the results of 2e-4 s "
                        "within 3 um and 1e-4 rad on Fig. 6 (b), ~30x real time "
                        "(docs/simulation.md)");
  for (ParamDecl& d : table) {
    if (std::string_view(d.name) == "step") d.default_yaml = "1e-3";
  }
  return table;
}

class MujocoActuator final : public Actuator {
 public:
  static constexpr ParamDecl kOwnSolverParams[] = {
      {.name = "impratio",
       .type = ParamType::kDouble,
       .default_yaml = "100",
       .min = 1.0,
       .max = 1e4,
       .doc = "MuJoCo's friction-to-normal impedance ratio: a soft friction constraint creeps, "
              "less the larger this is (1: ~7 mm/s in a hold; 100: ~0.1 mm/s)"},
      {.name = "noslip_iterations",
       .type = ParamType::kInt,
       .default_yaml = "0",
       .min = 0.0,
       .max = 1000.0,
       .doc = "MuJoCo's no-slip post-solver iterations (removes most creep, ~35 % slower)"},
  };
  static constexpr auto kParams = concat_params(
      mujoco_pose_and_phase_params(), simulation::kSimFrictionParams, kOwnSolverParams,
      with_doc(concat_params(simulation::kSimServoAndJudgeParams), "write_csv",
               "write <run>-mujoco.csv into the output folder (the columns of sim's CSV)"));

  explicit MujocoActuator(const Params& p) {
    simulation::read_shared_sim_params(p, o_.sim);
    o_.solver.impratio = p.get_double("impratio");
    o_.solver.noslip_iterations = static_cast<int>(p.get_int("noslip_iterations"));
    write_csv_ = p.get_bool("write_csv");
  }

 protected:
  void on_configure(const ActuatorSetup& setup) override {
    sim_.emplace(mujoco_sim::make_mujoco_simulation(setup, o_));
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
      const std::filesystem::path file = output_dir_ / (run_name_ + "-mujoco.csv");
      write_file_atomically(file, sim_->csv());
      csv = file.string();
    }
    r.fields = simulation::summary_fields(s, o_.sim.scenario.dt_s, wall_s_, csv);
    return r;
  }
  void on_deactivate() noexcept override {}

 private:
  mujoco_sim::MujocoOptions o_;
  bool write_csv_ = true;
  std::optional<MujocoSimulation> sim_;
  std::filesystem::path output_dir_;
  std::string run_name_;
  double wall_s_ = 0.0;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(graspkit::plugins::MujocoActuator, graspkit::Actuator,
                                       "mujoco",
                                       "The same grasp in MuJoCo 2.2.2: soft contact fitted to "
                                       "k_e dr^2, elliptic friction cone, hold and lift"))
