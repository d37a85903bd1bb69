#pragma once
// The simulated world: the hand (fixed palm pose, optionally raised along +z of W), its joint
// servos, the fingertip spheres at the fingers' forward kinematics, the object as a free rigid
// body, gravity along -z of W and an optional support plane z = height under the object.
//
// One step (dt): servos advance to t + dt; fingertip centres from forward kinematics (their
// velocity is the finite difference of the last two steps); contact forces from the current
// object state; then one semi-implicit Euler step of the object. With the default contact
// parameters the stiffest mode (stick springs, ~3e3 rad/s) gives omega dt ~ 0.6 at dt = 2e-4 s,
// inside the method's stability limit omega dt < 2. With torsion (spatial grasps) the twist springs
// add a mode sqrt(sum k_theta / I_n) about the normals: k_theta = (2/3) k_t a^2 ~ 9.6 N m/rad at
// dr = 3.5 mm; against the smallest principal inertia of the shipped objects (the rounded box's
// 1.2e-5 kg m^2) with all three contacts on that axis, ~1.5e3 rad/s, omega dt ~ 0.31 (0.44 at the
// largest disc, dr = r); the twist dampers' rate is 240 /s (docs/simulation.md, "Torsion").
#include <memory>
#include <vector>

#include "graspkit/hand.hpp"
#include "graspkit/simulation/mesh_nearest.hpp"
#include "graspkit/simulation/sim_world.hpp"

namespace graspkit::simulation {

// The lowest vertex's z (0 for no vertices).
[[nodiscard]] double lowest_vertex_z(const MeshShape& mesh);

struct ObjectModel {
  PrismShape prism;
  MeshShape mesh;  // when it has triangles, contacts use it instead of the prism
  // The mesh's contact queries (built by GraspWorld when null; sim_inputs builds it once).
  std::shared_ptr<const MeshNearest> mesh_tree;
  MassProperties mass;
};

struct SupportParams {
  bool enabled = false;
  double height_m = 0.0;   // z of the plane in W (sim_inputs: the object's lowest point)
  double stiffness = 1e4;  // N/m per support point (the object's lowest vertices)
  double damping = 20.0;   // N s/m per support point
  double friction = 0.5;
  double slip_speed = 1e-3;  // m/s: below it friction is viscous (regularised: it creeps)
};

struct WorldParams {
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};
  SoftContactParams contact;
  ServoParams servo;
  SupportParams support;
};

class GraspWorld final : public SimWorld {
 public:
  GraspWorld(std::shared_ptr<const HandModel> hand, ObjectModel object, WorldParams params,
             const Eigen::Isometry3d& X_WH, std::vector<double> q0, const Eigen::Isometry3d& X_WO);

  void command(const std::vector<double>& q_goal, double duration_s) override;
  void set_hand_lift(double z_m) override { lift_m_ = z_m; }
  void step(double dt) override;

  double time() const override { return t_; }
  const BodyState& body() const override { return body_; }
  Eigen::Isometry3d X_WO() const override { return object_pose(body_, object_.mass); }
  const ObjectModel& object() const { return object_; }
  const WorldParams& params() const { return params_; }
  const ServoBank& servos() const override { return servos_; }
  const std::vector<ContactForce>& contacts() const override { return forces_; }
  const std::vector<ContactMemory>& contact_memory() const override { return memory_; }
  const std::vector<Eigen::Vector3d>& fingertips_W() const { return tips_W_; }
  // In O: where the object stands on the support (the base's hull corners).
  const std::vector<Eigen::Vector3d>& support_points_O() const { return support_points_O_; }
  double hand_lift() const override { return lift_m_; }
  // Kinetic + gravitational + elastic (fingertips, k_e dr^3 / 3) energy: conserved when the
  // damping and friction are zero and the fingers still.
  double energy() const;
  double torque_ratio() const override;
  bool torsional_friction() const override { return params_.contact.torsion; }

 private:
  void update_fingertips(double dt);
  void contact_forces(Eigen::Vector3d& F, Eigen::Vector3d& tau, double dt);
  void support_forces(Eigen::Vector3d& F, Eigen::Vector3d& tau, double dt) const;

  std::shared_ptr<const HandModel> hand_;
  ObjectModel object_;
  WorldParams params_;
  Eigen::Isometry3d X_WH0_;
  ServoBank servos_;
  BodyState body_;
  std::vector<Eigen::Vector3d> support_points_O_;
  std::vector<double> support_mass_;   // per support point: effective mass for its friction cap
  double support_damping_rate_ = 0.0;  // lambda_max(M^-1 C) per N s/m of normal support damping
  std::shared_ptr<const MeshNearest>
      mesh_tree_;                         // a mesh object's contact queries; shared by copies
  std::vector<std::int32_t> mesh_hints_;  // per finger: the last nearest triangle
  std::vector<Eigen::Vector3d> tips_W_, tips_v_W_;
  // Torsion only: each fingertip's orientation (its last link's) and angular velocity, in W.
  std::vector<Eigen::Matrix3d> tips_R_W_;
  std::vector<Eigen::Vector3d> tips_w_W_;
  std::vector<ContactForce> forces_;
  std::vector<ContactMemory> memory_;
  double t_ = 0.0;
  double t0_ = 0.0, dt_ = 0.0;  // t_ = t0_ + steps_ dt_ while the step stays the same
  long steps_ = 0;
  double lift_m_ = 0.0;
  bool tips_valid_ = false;
};

}  // namespace graspkit::simulation
