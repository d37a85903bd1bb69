#pragma once
// Position servos as the HerkuleX DRS-0101/0201 behave to a host: the servo interpolates from
// where it is to the goal over the commanded playtime, and its own position loop follows that
// reference as a first-order lag with a speed limit. The loop is stiff against the fingertip
// loads here (a few N at <= 0.12 m, i.e. <= 0.6 N m of a 2.35 N m stall torque), so the joints
// move kinematically; the torque the contacts demand is checked against the stall torque and
// reported, not fed back.
#include <memory>
#include <vector>

namespace graspkit::simulation {

// Joint postures, all joints each, from a start to a goal; the bank follows them (below).
using JointPath = std::vector<std::vector<double>>;

struct ServoParams {
  double time_constant_s = 0.02;     // position-loop lag; DRS-0201 settles in tens of ms
  double max_speed_rad_s = 6.0;      // DRS-0201 at 7.4 V: 0.147 s / 60 deg = 7.1 rad/s, URDF 6
  double stall_torque_nm = 2.35;     // DRS-0201 at 7.4 V (24 kgf cm)
  double goal_tolerance_rad = 1e-4;  // "arrived" for busy()
  // The closing of `start: approach` from a pre-grasp (sim_setup.hpp): when the bank is
  // commanded from path.front() to path.back(), its reference runs through every posture of the
  // path (evenly in time over the playtime, slower where a joint would pass max_speed_rad_s)
  // instead of interpolating the joints straight from start to goal. What a driver would do by
  // streaming the postures as successive goals. Null: always straight.
  std::shared_ptr<const JointPath> approach_path;
};

class ServoBank {
 public:
  ServoBank() = default;
  ServoBank(ServoParams params, std::vector<double> q0);

  // Goal and playtime from now (time t_s); 0 = as fast as the speed limit allows.
  void command(const std::vector<double>& q_goal, double duration_s, double t_s);
  void step(double t_s, double dt);  // advances to t_s + dt
  const std::vector<double>& q() const { return q_; }
  const std::vector<double>& qdot() const { return qdot_; }
  const std::vector<double>& goal() const { return goal_; }
  bool moving(double t_s) const;

 private:
  ServoParams p_;
  std::vector<double> q_, qdot_, start_, goal_;
  double t0_ = 0, duration_ = 0;
  // Following p_.approach_path: when each of its postures is reached, from t0_.
  bool on_path_ = false;
  std::vector<double> path_t_;
  std::size_t segment_ = 0;
};

}  // namespace graspkit::simulation
