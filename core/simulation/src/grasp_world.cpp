#include "graspkit/simulation/grasp_world.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "graspkit/geometry/slice.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/simulation/joint_torque.hpp"

namespace graspkit::simulation {
namespace {

// At most this many support points: each is a spring and damper to the plane, and the dampers in
// parallel must stay inside the explicit step's limit dt < 2 m / (n c) (n = 8, c = 20 N s/m,
// m = 0.05 kg: 6e-4 s against the 2e-4 s default step); a scan's flat base has hundreds of
// vertices.
constexpr std::size_t kMaxSupportPoints = 8;

// The base's convex hull (counter-clockwise) thinned to kMaxSupportPoints corners spread evenly
// along it, at height z.
std::vector<Eigen::Vector3d> support_corners(const std::vector<Eigen::Vector2d>& base, double z) {
  const std::vector<Eigen::Vector2d> hull = geometry::convex_hull(base);
  std::vector<Eigen::Vector3d> out;
  const std::size_t n = hull.size(), keep = std::min(n, kMaxSupportPoints);
  for (std::size_t k = 0; k < keep; ++k) {
    const Eigen::Vector2d& v = hull[k * n / keep];
    out.emplace_back(v.x(), v.y(), z);
  }
  return out;
}

// Where the object stands on the support, in O: the convex hull of the prism's polygon at z = 0,
// or of a mesh's vertices within 1 mm of its lowest one, at the lowest height (a flat base
// stands on its corners; a scan's base, uneven by its noise, on the hull of its lowest patch).
std::vector<Eigen::Vector3d> lowest_points(const ObjectModel& object) {
  std::vector<Eigen::Vector2d> base;
  if (!object.mesh.triangles.empty()) {
    const double z_min = lowest_vertex_z(object.mesh);
    for (const auto& v : object.mesh.vertices_O_m) {
      if (v.z() < z_min + 1e-3) base.emplace_back(v.x(), v.y());
    }
    return support_corners(base, z_min);
  }
  return support_corners(object.prism.polygon_O_m, 0.0);
}

}  // namespace

double lowest_vertex_z(const MeshShape& mesh) {
  if (mesh.vertices_O_m.empty()) return 0.0;
  double z_min = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices_O_m) z_min = std::min(z_min, v.z());
  return z_min;
}

GraspWorld::GraspWorld(std::shared_ptr<const HandModel> hand, ObjectModel object,
                       WorldParams params, const Eigen::Isometry3d& X_WH, std::vector<double> q0,
                       const Eigen::Isometry3d& X_WO)
    : hand_(std::move(hand)),
      object_(std::move(object)),
      params_(params),
      X_WH0_(X_WH),
      servos_(params.servo, std::move(q0)),
      body_(state_at(X_WO, object_.mass)) {
  if (!hand_) throw std::invalid_argument("simulation: no hand model");
  if (servos_.q().size() != kinematics::joint_count(*hand_)) {
    throw std::invalid_argument("simulation: " + std::to_string(servos_.q().size()) +
                                " joint values for a hand with " +
                                std::to_string(kinematics::joint_count(*hand_)) + " joints");
  }
  const std::size_t n = hand_->fingers.size();
  tips_W_.assign(n, Eigen::Vector3d::Zero());
  tips_v_W_.assign(n, Eigen::Vector3d::Zero());
  if (params_.contact.torsion) {
    tips_R_W_.assign(n, Eigen::Matrix3d::Identity());
    tips_w_W_.assign(n, Eigen::Vector3d::Zero());
  }
  forces_.assign(n, {});
  memory_.assign(n, {});
  support_points_O_ = lowest_points(object_);
  // Each support point's effective mass against a horizontal push, bounded below by the smallest
  // principal inertia: 1 / m_eff = 1 / m + |r|^2 / I_min.
  const double I_min =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(object_.mass.I_Bcm_O).eigenvalues().minCoeff();
  for (const Eigen::Vector3d& p : support_points_O_) {
    const double r2 = (p - object_.mass.p_OBcm).squaredNorm();
    support_mass_.push_back(1.0 / (1.0 / object_.mass.mass_kg + (I_min > 0 ? r2 / I_min : 0.0)));
  }
  // The support's normal dampers in parallel, per N s/m of each: the largest rate
  // lambda_max(M^-1 C) of the object's 6-D motion they damp (C = sum_i J_i^T J_i, J_i the
  // vertical velocity of point i from the twist at the centre of mass). A light object with a
  // small inertia tilts on a wide base fast: the 66 g banana scan's lambda dt is 1.94 at 20 N s/m
  // and dt = 2e-4 s, at the explicit step's limit of 2, and it rattles on the table at ~0.2 rad/s
  // in alternate steps; the paper prism's is 0.42, the rounded box's 0.64.
  {
    Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    M.topLeftCorner<3, 3>() = object_.mass.mass_kg * Eigen::Matrix3d::Identity();
    M.bottomRightCorner<3, 3>() = object_.mass.I_Bcm_O;
    for (const Eigen::Vector3d& p : support_points_O_) {
      Eigen::Matrix<double, 6, 1> J;
      J << 0.0, 0.0, 1.0, (p - object_.mass.p_OBcm).cross(Eigen::Vector3d::UnitZ());
      C += J * J.transpose();
    }
    if (!support_points_O_.empty() && object_.mass.mass_kg > 0 &&
        object_.mass.I_Bcm_O.determinant() > 0) {
      support_damping_rate_ = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(
                                  C, M, Eigen::EigenvaluesOnly)
                                  .eigenvalues()
                                  .maxCoeff();
    }
  }
  if (!object_.mesh.triangles.empty()) {
    mesh_tree_ =
        object_.mesh_tree ? object_.mesh_tree : std::make_shared<const MeshNearest>(object_.mesh);
    mesh_hints_.assign(n, -1);
  }
  update_fingertips(0.0);
}

void GraspWorld::command(const std::vector<double>& q_goal, double duration_s) {
  servos_.command(q_goal, duration_s, t_);
}

void GraspWorld::update_fingertips(double dt) {
  Eigen::Isometry3d X_WH = X_WH0_;
  X_WH.translation().z() += lift_m_;
  const std::vector<double>& q = servos_.q();
  std::size_t k = 0;
  for (std::size_t i = 0; i < hand_->fingers.size(); ++i) {
    const FingerModel& f = hand_->fingers[i];
    const std::span<const double> qf(q.data() + k, f.joints.size());
    k += f.joints.size();
    Eigen::Vector3d p;
    if (params_.contact.torsion) {
      // The fingertip centre and its last link's orientation in one walk down the chain; the
      // angular velocity from the rotation since the last step (the palm only translates).
      Eigen::Matrix3d R;
      p = X_WH * kinematics::fingertip_position(f, qf, R);
      R = X_WH.linear() * R;
      if (tips_valid_ && dt > 0) {
        // The step's rotation D = R R_prev^T is small (~1e-4 rad): its skew part
        // (D - D^T) / 2 is sin(angle) [axis]x, within angle^2 / 6 ~ 1e-9 of the exact log and
        // cheaper than a full angle-axis conversion per finger and step.
        const Eigen::Matrix3d D = R * tips_R_W_[i].transpose();
        tips_w_W_[i] =
            Eigen::Vector3d(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1)) / (2 * dt);
      } else {
        tips_w_W_[i].setZero();
      }
      tips_R_W_[i] = R;
    } else {
      p = X_WH * kinematics::fingertip_position(f, qf);
    }
    tips_v_W_[i] =
        tips_valid_ && dt > 0 ? Eigen::Vector3d((p - tips_W_[i]) / dt) : Eigen::Vector3d::Zero();
    tips_W_[i] = p;
  }
  tips_valid_ = true;
}

void GraspWorld::contact_forces(Eigen::Vector3d& F, Eigen::Vector3d& tau, double dt) {
  const Eigen::Isometry3d X_WO = this->X_WO();
  const Eigen::Isometry3d X_OW = X_WO.inverse();
  const SoftContactParams& cp = params_.contact;
  for (std::size_t i = 0; i < tips_W_.size(); ++i) {
    const Eigen::Vector3d p_OS = X_OW * tips_W_[i];
    const SurfaceContact g = mesh_tree_
                                 ? sphere_mesh(*mesh_tree_, p_OS, cp.radius_m, &mesh_hints_[i])
                                 : sphere_prism(object_.prism, p_OS, cp.radius_m);
    const Eigen::Vector3d v_obj = point_velocity(body_, X_WO * g.p_OC);
    if (cp.torsion) {
      forces_[i] = soft_contact_force(cp, g, X_WO, tips_v_W_[i] - v_obj, memory_[i],
                                      tips_w_W_[i] - body_.w_WB, dt);
      tau -= forces_[i].moment_nm * forces_[i].n_out_W;  // about n_hat = -n_out
    } else {
      forces_[i] = soft_contact_force(cp, g, X_WO, tips_v_W_[i] - v_obj, memory_[i]);
    }
    F += forces_[i].force_on_object_W;
    tau += (forces_[i].p_WC - body_.p_WBcm).cross(forces_[i].force_on_object_W);
  }
}

void GraspWorld::support_forces(Eigen::Vector3d& F, Eigen::Vector3d& tau, double dt) const {
  const SupportParams& s = params_.support;
  if (!s.enabled) return;
  const Eigen::Isometry3d X_WO = this->X_WO();
  const double n_points = static_cast<double>(support_points_O_.size());
  // The normal dampers together at most dead-beat (lambda dt <= 1, half the stability limit),
  // as the friction dampers below; no shipped planar case reaches the cap.
  const double c_n = dt > 0 && support_damping_rate_ * s.damping * dt > 1.0
                         ? 1.0 / (support_damping_rate_ * dt)
                         : s.damping;
  for (std::size_t i = 0; i < support_points_O_.size(); ++i) {
    const Eigen::Vector3d p = X_WO * support_points_O_[i];
    const double pen = s.height_m - p.z();
    if (pen <= 0) continue;
    const Eigen::Vector3d v = point_velocity(body_, p);
    const double fn = std::max(0.0, s.stiffness * pen - c_n * v.z());
    const Eigen::Vector3d vt(v.x(), v.y(), 0.0);
    // The regularised Coulomb law is a damper mu f_n / slip_speed below slip_speed, stiffer than
    // the explicit step allows for a light object (mu f_n / 1 mm/s = 245 N s/m for the 50 g box
    // against 2 m_eff / dt, m_eff ~ 5 g in yaw): the velocity then overshoots zero every step
    // and chatters at +-mu f_n dt / m. So the damper is capped at what stops the point in one
    // step, shared among the points (dead-beat, half the stability limit); above it the object
    // slides slowly under a sideways push instead of creeping more slowly.
    const double c_cap = dt > 0 ? support_mass_[i] / (n_points * dt) : 0.0;
    const double c = std::min(s.friction * fn / std::max(vt.norm(), s.slip_speed), c_cap);
    const Eigen::Vector3d ft = -c * vt;
    const Eigen::Vector3d f = ft + Eigen::Vector3d(0, 0, fn);
    F += f;
    tau += (p - body_.p_WBcm).cross(f);
  }
}

void GraspWorld::step(double dt) {
  servos_.step(t_, dt);
  update_fingertips(dt);
  Eigen::Vector3d F = object_.mass.mass_kg * params_.gravity_W;
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  contact_forces(F, tau, dt);
  support_forces(F, tau, dt);
  step_semi_implicit(body_, object_.mass, F, tau, dt);
  // Time from the step count: a running sum of dt drifts by ulps per step.
  ++steps_;
  t_ = dt == dt_ ? t0_ + steps_ * dt : t_ + dt;
  if (dt != dt_) {
    dt_ = dt;
    t0_ = t_;
    steps_ = 0;
  }
}

double GraspWorld::energy() const {
  double e = kinetic_energy(body_, object_.mass) -
             object_.mass.mass_kg * params_.gravity_W.dot(body_.p_WBcm);
  // Depths at the current pose (the stored forces are from before the last position update).
  const Eigen::Isometry3d X_OW = X_WO().inverse();
  for (const Eigen::Vector3d& tip : tips_W_) {
    const Eigen::Vector3d p_OS = X_OW * tip;
    const SurfaceContact g = mesh_tree_
                                 ? sphere_mesh(*mesh_tree_, p_OS, params_.contact.radius_m)
                                 : sphere_prism(object_.prism, p_OS, params_.contact.radius_m);
    e += elastic_energy(params_.contact, g.depth_m);
  }
  return e;
}

double GraspWorld::torque_ratio() const {
  Eigen::Isometry3d X_WH = X_WH0_;
  X_WH.translation().z() += lift_m_;
  return joint_torque_ratio(*hand_, X_WH, servos_.q(), forces_, params_.servo.stall_torque_nm);
}

}  // namespace graspkit::simulation
