#include "mujoco_world.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "fingertip_contact.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/simulation/joint_torque.hpp"
#include "mujoco_errors.hpp"

namespace graspkit::mujoco_sim {
namespace {

using simulation::ContactForce;
using simulation::ContactMode;

// MuJoCo 2.2.2 loads XML only from files or a virtual file system: the model text goes into a
// one-file VFS, deleted on every path out.
mjModel* load_from_text(const std::string& xml) {
  struct Vfs {
    std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
    Vfs() { mj_defaultVFS(vfs.get()); }
    ~Vfs() { mj_deleteVFS(vfs.get()); }
    Vfs(const Vfs&) = delete;
    Vfs& operator=(const Vfs&) = delete;
  } files;
  constexpr const char* kName = "graspkit_grasp.xml";
  if (mj_makeEmptyFileVFS(files.vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw MujocoError("MuJoCo: could not make the in-memory model file");
  }
  const int i = mj_findFileVFS(files.vfs.get(), kName);
  std::memcpy(files.vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kName, files.vfs.get(), error, sizeof error);
  if (!m) throw MujocoError(std::string("MuJoCo could not compile the grasp model: ") + error);
  return m;
}

int id_of(const mjModel& m, int type, const std::string& name) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) throw MujocoError("MuJoCo model: '" + name + "' is missing");
  return id;
}

Eigen::Vector3d at(const mjtNum* p) { return {p[0], p[1], p[2]}; }

// Velocity in W of the point p_W moving with MuJoCo object `id` (6-D velocity: rotation first).
Eigen::Vector3d point_velocity(const mjModel& m, const mjData& d, int type, int id,
                               const Eigen::Vector3d& origin_W, const Eigen::Vector3d& p_W) {
  mjtNum v[6];
  mj_objectVelocity(&m, &d, type, id, v, 0);
  return at(v + 3) + at(v).cross(p_W - origin_W);
}

}  // namespace

MujocoWorld::MujocoWorld(std::shared_ptr<const HandModel> hand, const Eigen::Isometry3d& X_WH,
                         const simulation::SimInputs& in, const SolverOptions& solver)
    : hand_(std::move(hand)),
      X_WH0_(X_WH),
      stall_torque_nm_(in.world.servo.stall_torque_nm),
      p_OBcm_(in.object.mass.p_OBcm),
      servos_(in.world.servo, in.q0_rad) {
  if (!hand_) throw std::invalid_argument("mujoco: no hand model");
  const std::size_t joints = kinematics::joint_count(*hand_);
  if (in.q0_rad.size() != joints) {
    throw std::invalid_argument("mujoco: " + std::to_string(in.q0_rad.size()) +
                                " joint values for a hand with " + std::to_string(joints) +
                                " joints");
  }
  install_mujoco_handlers();
  model_.reset(load_from_text(grasp_mjcf(*hand_, X_WH, in, solver)));
  mjModel& m = *model_;
  for (std::size_t i = 0; i < hand_->fingers.size(); ++i) {
    fit_fingertip_pair(m, tip_name(i).c_str(), in.world.contact.k_e);
    tip_geom_.push_back(id_of(m, mjOBJ_GEOM, tip_name(i)));
  }
  for (std::size_t k = 0; k < joints; ++k) {
    const int j = id_of(m, mjOBJ_JOINT, hinge_name(k));
    hinge_qpos_.push_back(m.jnt_qposadr[j]);
    hinge_dof_.push_back(m.jnt_dofadr[j]);
  }
  const int lift = id_of(m, mjOBJ_JOINT, kLiftJoint);
  lift_qpos_ = m.jnt_qposadr[lift];
  lift_dof_ = m.jnt_dofadr[lift];
  object_body_ = id_of(m, mjOBJ_BODY, kObjectBody);
  object_geom_ = id_of(m, mjOBJ_GEOM, kObjectGeom);
  object_qpos_ = m.jnt_qposadr[m.body_jntadr[object_body_]];
  object_dof_ = m.jnt_dofadr[m.body_jntadr[object_body_]];
  data_.reset(mj_makeData(&m));
  if (!data_) throw MujocoError("MuJoCo: could not allocate the simulation data");
  contacts_.assign(hand_->fingers.size(), {});
  memory_.assign(hand_->fingers.size(), {});
  set_hand(0.0);
  mj_forward(&m, data_.get());
  check_mujoco_warnings(*data_, 0.0);
  read_body();
  read_contacts(0.0);
}

void MujocoWorld::command(const std::vector<double>& q_goal, double duration_s) {
  servos_.command(q_goal, duration_s, t_);
}

void MujocoWorld::set_hand(double dt) {
  mjData& d = *data_;
  const std::vector<double>& q = servos_.q();
  const std::vector<double>& qdot = servos_.qdot();
  for (std::size_t k = 0; k < q.size(); ++k) {
    d.qpos[hinge_qpos_[k]] = q[k];
    d.qvel[hinge_dof_[k]] = dt > 0 ? qdot[k] : 0.0;
  }
  d.qpos[lift_qpos_] = lift_m_;
  d.qvel[lift_dof_] = dt > 0 ? (lift_m_ - lift_set_m_) / dt : 0.0;
  lift_set_m_ = lift_m_;
}

void MujocoWorld::step(double dt) {
  servos_.step(t_, dt);
  model_->opt.timestep = dt;
  set_hand(dt);
  mj_step(model_.get(), data_.get());
  // Time from the step count: a running sum of dt drifts by ulps per step.
  ++steps_;
  t_ = dt == dt_ ? t0_ + steps_ * dt : t_ + dt;
  if (dt != dt_) {
    dt_ = dt;
    t0_ = t_;
    steps_ = 0;
  }
  check_mujoco_warnings(*data_, t_);
  read_body();
  read_contacts(dt);
}

Eigen::Isometry3d MujocoWorld::X_WO() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = body_.q_WO.toRotationMatrix();
  X.translation() = body_.p_WBcm - X.linear() * p_OBcm_;
  return X;
}

void MujocoWorld::read_body() {
  const mjtNum* q = data_->qpos + object_qpos_;
  const mjtNum* v = data_->qvel + object_dof_;
  // A free joint: the body frame's origin and quaternion (w x y z); the origin's velocity in W
  // and the angular velocity in the body frame.
  body_.q_WO = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
  const Eigen::Matrix3d R = body_.q_WO.toRotationMatrix();
  const Eigen::Vector3d p_cm = R * p_OBcm_;
  body_.w_WB = R * at(v + 3);
  body_.p_WBcm = at(q) + p_cm;
  body_.v_WBcm = at(v) + body_.w_WB.cross(p_cm);
}

void MujocoWorld::read_contacts(double dt) {
  const mjModel& m = *model_;
  const mjData& d = *data_;
  for (ContactForce& c : contacts_) c = {};
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& con = d.contact[c];
    if (con.efc_address < 0) continue;
    const bool object_second = con.geom2 == object_geom_;
    const int tip = object_second ? con.geom1 : con.geom2;
    if (!object_second && con.geom1 != object_geom_) continue;
    std::size_t i = 0;
    while (i < tip_geom_.size() && tip_geom_[i] != tip) ++i;
    if (i == tip_geom_.size()) continue;  // the support plane
    mjtNum f[6];
    mj_contactForce(&m, &d, c, f);
    // The frame's first row is the normal from geom1 to geom2; the force is geom1's on geom2.
    const double sign = object_second ? 1.0 : -1.0;
    const Eigen::Vector3d n = at(con.frame), t1 = at(con.frame + 3), t2 = at(con.frame + 6);
    const Eigen::Vector3d tangential = sign * (f[1] * t1 + f[2] * t2);
    ContactForce& out = contacts_[i];
    out.normal_n += f[0];
    out.tangential_W += tangential;
    out.force_on_object_W += sign * f[0] * n + tangential;
    out.p_WC = at(con.pos);
    out.n_out_W = -sign * n;
    out.depth_m = std::max(out.depth_m, -con.dist);
    const double mu = con.friction[0];
    out.mode = out.tangential_W.norm() >= 0.99 * mu * out.normal_n ? ContactMode::kSlip
                                                                   : ContactMode::kStick;
    if (dt > 0) {
      const Eigen::Vector3d v_rel =
          point_velocity(m, d, mjOBJ_GEOM, tip, at(d.geom_xpos + 3 * tip), out.p_WC) -
          point_velocity(m, d, mjOBJ_BODY, object_body_, at(d.xipos + 3 * object_body_), out.p_WC);
      memory_[i].slip_m += (v_rel - v_rel.dot(n) * n).norm() * dt;
    }
  }
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    memory_[i].active = contacts_[i].mode != ContactMode::kNone;
  }
}

double MujocoWorld::torque_ratio() const {
  Eigen::Isometry3d X_WH = X_WH0_;
  X_WH.translation().z() += lift_m_;
  return simulation::joint_torque_ratio(*hand_, X_WH, servos_.q(), contacts_, stall_torque_nm_);
}

}  // namespace graspkit::mujoco_sim
