#pragma once
// A grasp scenario on a SimWorld (GraspWorld or MuJoCo), driven by an actuator's host: command()
// starts the motion; advance() integrates at the fixed step. Phases after a command: moving (until
// the servos reach the goal) -> hold (hold_s) -> lift (the hand rises lift_height_m at
// lift_speed_m_s on a cosine profile, so the hand's acceleration is finite) -> lift hold
// (lift_hold_s) -> done. busy() is true from the command until done.
//
// The summary judges the grasp against the pose the plan assumed (O at the origin of W, no
// rotation): converged when, over the last settle_window_s of the hold, the object's speed and
// angular speed stay below their thresholds and every finger touches; lost when at the end fewer
// than two fingers touch or the object is lost_distance_m from where the hand carried it; held
// (with a lift only) when not lost and the object rose within held_tolerance_m of the hand.
#include <optional>
#include <string>

#include "graspkit/simulation/sim_record.hpp"
#include "graspkit/simulation/sim_world.hpp"

namespace graspkit::simulation {

struct ScenarioParams {
  double dt_s = 2e-4;
  double record_period_s = 1e-3;
  double hold_s = 1.0;
  double lift_height_m = 0.0;
  double lift_speed_m_s = 0.05;
  double lift_hold_s = 0.5;
  double settle_window_s = 0.1;
  double converged_speed_m_s = 1e-3;
  double converged_angular_speed_rad_s = 1e-2;
  double held_tolerance_m = 0.005;
  double lost_distance_m = 0.02;
  double settle_band_m = 5e-5;    // settling time: last entry into this band around the final
  double settle_band_rad = 5e-4;  // position and rotation of the hold
  bool report_closing = false;    // the summary's closing fields are reported (start: approach)
};

struct SimSummary {
  bool converged = false;
  std::optional<bool> held;  // only with a lift
  bool lost = false;
  double final_position_error_m = 0.0;  // at the end of the hold
  double final_rotation_error_rad = 0.0;
  Eigen::Vector3d final_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_rpy_rad = Eigen::Vector3d::Zero();
  double settling_time_s = 0.0;  // from the command
  double max_speed_in_window_m_s = 0.0;
  double max_angular_speed_in_window_rad_s = 0.0;
  int contacts_at_hold_end = 0;
  int contacts_at_end = 0;
  double max_slip_m = 0.0;
  double max_torque_ratio = 0.0;  // largest joint torque / stall torque demanded
  double lift_error_m = 0.0;      // |object rise - hand rise| at the end (with a lift)
  double simulated_s = 0.0;
  long steps = 0;
  // The closing, from the command to the moment every finger has touched once ("closed"),
  // within the moving and hold phases: when each finger first touched (from the command; < 0:
  // not by the end of the hold), and how far the object moved and turned from its pose at the
  // command until closed (until the end of the hold when it never closed). A first finger that
  // shoves a light object before the others arrive shows here.
  bool report_closing = false;  // ScenarioParams::report_closing
  std::vector<double> first_touch_s;
  bool closed = false;
  double touch_spread_s = 0.0;  // last first touch - first first touch (when closed)
  double closing_slide_m = 0.0;
  double closing_rotation_rad = 0.0;
  // Torsional friction (SimWorld::torsional_friction) only, per finger, over the lift and the
  // lift hold (over the hold without a lift): the largest |M| about the normal, the largest
  // |M| / (mu f_n e) (the share of the pure-torsion limit), and the largest friction use
  // ||(|F_t|, |M| / e)|| / (mu f_n) (1: on the limit surface, sliding).
  bool torsion = false;
  std::vector<double> max_moment_nm, max_torsion_use, max_friction_use;
  std::string approach;  // the start posture (GraspSimulation's, "" when not reported)
  std::string reason;    // why not converged / lost / dropped; "" when all is well
};

// The phases, the record and the judgement; the world is passed to each call (the owner keeps
// both, so that moving the owner moves neither out from under the other).
class Scenario {
 public:
  enum class Phase { kIdle, kMoving, kHold, kLift, kLiftHold, kDone };

  Scenario(ScenarioParams scenario, const SimWorld& world);  // records the first sample

  void command(SimWorld& world, const std::vector<double>& q_goal, double duration_s);
  void advance(SimWorld& world, double seconds);
  bool busy() const { return phase_ != Phase::kIdle && phase_ != Phase::kDone; }
  Phase phase() const { return phase_; }
  const ScenarioParams& params() const { return p_; }
  const std::vector<Sample>& samples() const { return samples_; }
  SimSummary summary(const SimWorld& world) const;
  std::string csv(const SimWorld& world) const {
    return samples_csv(samples_, world.contacts().size(), world.torsional_friction());
  }

 private:
  void step_once(SimWorld& world);
  void track_closing(const SimWorld& world);
  void record(const SimWorld& world);

  ScenarioParams p_;
  Phase phase_ = Phase::kIdle;
  double t_goal_ = 0.0;  // advance() target time
  double phase_start_ = 0.0;
  double next_record_ = 0.0;
  long steps_ = 0;
  double max_torque_ratio_ = 0.0;
  // At the end of the hold: the grasp's result.
  bool hold_done_ = false;
  Eigen::Isometry3d X_WO_hold_ = Eigen::Isometry3d::Identity();
  int contacts_hold_ = 0;
  double window_speed_ = 0.0, window_angular_ = 0.0;
  double hold_start_ = 0.0;
  double command_time_ = 0.0;
  // The closing (SimSummary): first touches since the command, the pose at the command and
  // when every finger had touched.
  std::vector<double> first_touch_;
  bool closed_ = false;
  Eigen::Isometry3d X_WO_command_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WO_closed_ = Eigen::Isometry3d::Identity();
  std::vector<Sample> samples_;
  std::vector<double> max_moment_, max_torsion_use_, max_friction_use_;  // SimSummary's
};

// Fingers touching now.
[[nodiscard]] int touching(const SimWorld& world);

}  // namespace graspkit::simulation
