#pragma once
// The grasp world of the `mujoco` actuator: the model of mjcf_model.hpp stepped by MuJoCo, behind
// the same SimWorld interface as our own physics, so that the scenario, its record and its
// judgement (core/simulation/scenario.hpp) are shared with `sim`.
//
// One step (dt): the servos (the same kinematic ServoBank as `sim`) advance to t + dt; the hand's
// joints are set to their new positions and velocities (the lift's velocity is the finite
// difference of the commanded lift); then one mj_step: collision, the contact forces at the new
// fingertip positions, one semi-implicit Euler step of the object. Contacts are read after the
// step (the forces that moved the object in it), the object's state from qpos/qvel.
//
// Per fingertip: normal_n and tangential are the pair's contact force, depth = -dist, the
// contact point is MuJoCo's (midway between the surfaces, dr/2 from ours), slip is the tangential
// speed of the fingertip relative to the object at the contact point integrated over time, and
// the mode is slip (2) when the tangential force is within 1 % of mu f_n, else stick (1).
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "graspkit/hand.hpp"
#include "graspkit/simulation/sim_setup.hpp"
#include "graspkit/simulation/sim_world.hpp"
#include "mjcf_model.hpp"

namespace graspkit::mujoco_sim {

class MujocoWorld final : public simulation::SimWorld {
 public:
  // Throws MujocoError (the model did not compile) or std::invalid_argument (joint count).
  MujocoWorld(std::shared_ptr<const HandModel> hand, const Eigen::Isometry3d& X_WH,
              const simulation::SimInputs& inputs, const SolverOptions& solver);

  void command(const std::vector<double>& q_goal, double duration_s) override;
  void set_hand_lift(double z_m) override { lift_m_ = z_m; }
  void step(double dt) override;

  double time() const override { return t_; }
  const simulation::BodyState& body() const override { return body_; }
  Eigen::Isometry3d X_WO() const override;
  const simulation::ServoBank& servos() const override { return servos_; }
  const std::vector<simulation::ContactForce>& contacts() const override { return contacts_; }
  const std::vector<simulation::ContactMemory>& contact_memory() const override { return memory_; }
  double hand_lift() const override { return lift_m_; }
  double torque_ratio() const override;

  const mjModel& model() const { return *model_; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  void set_hand(double dt);
  void read_body();
  void read_contacts(double dt);

  std::shared_ptr<const HandModel> hand_;
  Eigen::Isometry3d X_WH0_;
  double stall_torque_nm_;
  Eigen::Vector3d p_OBcm_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  simulation::ServoBank servos_;
  std::vector<int> hinge_qpos_, hinge_dof_, tip_geom_;
  int lift_qpos_ = 0, lift_dof_ = 0, object_body_ = 0, object_geom_ = 0, object_qpos_ = 0,
      object_dof_ = 0;
  simulation::BodyState body_;
  std::vector<simulation::ContactForce> contacts_;
  std::vector<simulation::ContactMemory> memory_;
  double lift_m_ = 0.0, lift_set_m_ = 0.0;
  double t_ = 0.0, t0_ = 0.0, dt_ = 0.0;  // t_ = t0_ + steps_ dt_ while the step stays the same
  long steps_ = 0;
};

}  // namespace graspkit::mujoco_sim
