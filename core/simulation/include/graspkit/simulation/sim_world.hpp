#pragma once
// What a grasp scenario (scenario.hpp) needs from a simulated world, so that the same phases,
// record and judgement run on our own physics (GraspWorld, the `sim` actuator) and on MuJoCo
// (the `mujoco` actuator). Frames as in grasp_world.hpp: W is the object frame the plan assumed,
// gravity along -z of W. Contacts are indexed by finger, in the hand's finger order.
#include <Eigen/Geometry>
#include <vector>

#include "graspkit/simulation/rigid_body.hpp"
#include "graspkit/simulation/servo.hpp"
#include "graspkit/simulation/soft_contact.hpp"

namespace graspkit::simulation {

class SimWorld {
 public:
  virtual ~SimWorld() = default;

  virtual void command(const std::vector<double>& q_goal, double duration_s) = 0;
  virtual void set_hand_lift(double z_m) = 0;  // takes effect at the next step
  virtual void step(double dt) = 0;

  virtual double time() const = 0;
  virtual const BodyState& body() const = 0;  // the object, at its centre of mass
  virtual Eigen::Isometry3d X_WO() const = 0;
  virtual const ServoBank& servos() const = 0;
  virtual const std::vector<ContactForce>& contacts() const = 0;         // one per finger
  virtual const std::vector<ContactMemory>& contact_memory() const = 0;  // slip per finger
  virtual double hand_lift() const = 0;
  // Largest |joint torque| / stall torque the current contact forces demand (J^T f).
  virtual double torque_ratio() const = 0;
  // True when the contacts carry torsional friction (ContactForce::moment_nm is then reported).
  virtual bool torsional_friction() const { return false; }

 protected:
  SimWorld() = default;
  SimWorld(const SimWorld&) = default;
  SimWorld(SimWorld&&) = default;
  SimWorld& operator=(const SimWorld&) = default;
  SimWorld& operator=(SimWorld&&) = default;
};

}  // namespace graspkit::simulation
