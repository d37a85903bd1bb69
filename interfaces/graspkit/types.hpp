#pragma once
// Value types that cross the plugin boundary. Plain structs of Eigen fixed-size types and std
// containers. Frames follow docs/notation.md: O is the object frame (origin O_obj), so p_OC is
// a contact point C measured in O. Units are SI: m, N, rad, s.
#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graspkit/export.hpp"
#include "graspkit/hand.hpp"

namespace graspkit {

// Why a stage produced what it did. `kInfeasible` is a result (no grasp exists under the
// constraints, with a reason), `kFailed` means the stage could not decide (solver gave up).
enum class StageStatus { kOk, kInfeasible, kFailed };
GRASPKIT_EXPORT const char* to_string(StageStatus status);

struct FingertipModel {
  double radius_m = 0.012;
  double stiffness_n_per_m2 = 4.2e5;  // k_e of f_n = k_e dr^2 (paper Eq. 1)
};

// The object's cross-section for planar methods: a convex polygon (counter-clockwise, object
// frame) and the height it is extruded to from z = 0. For `object.prism` it is the prism itself;
// for `object.mesh` it is the convex outline of the mesh's slice at grasp.contact_height.
struct PrismShape {
  std::vector<Eigen::Vector2d> polygon_O_m;
  double height_m = 0.0;
};

// The object's surface when it was given as a mesh (empty for a prism), object frame, m.
struct MeshShape {
  std::vector<Eigen::Vector3d> vertices_O_m;
  std::vector<std::array<int, 3>> triangles;
};

// Which mechanics a problem uses (grasp.model): the paper's planar problem (a cross-section,
// rotations about z, no gravity: the paper plans internal forces only) or the spatial one
// (contacts in 3-D, soft-finger contacts, gravity, rotations about several axes; docs/spatial.md).
enum class GraspModel { kPlanar, kSpatial };
GRASPKIT_EXPORT const char* to_string(GraspModel model);

// The moment a soft fingertip resists about its contact normal (grasp.torsion): none (point
// contact with friction) or soft (|m_i| limited by the pressed disc, docs/spatial.md).
enum class TorsionModel { kNone, kSoft };
GRASPKIT_EXPORT const char* to_string(TorsionModel torsion);

// Everything a planner needs to know about one grasping problem.
struct GraspProblem {
  FingertipModel fingertip;
  double friction = 0.5;          // mu_0, Coulomb coefficient at the fingertips
  double f_max_n = 5.0;           // largest normal force one fingertip may apply
  double phi_rad = 0.25;          // half-range of object rotation error the index integrates over
  double contact_height_m = 0.0;  // z of the contacts in O for planar methods
  double object_mass_kg = 0.0;
  PrismShape prism;
  MeshShape mesh;
  std::size_t finger_count = 3;
  // Appended for spatial problems (docs/spatial.md); planar problems leave the defaults, which
  // planar methods ignore.
  GraspModel model = GraspModel::kPlanar;
  Eigen::Vector3d gravity_O_m_s2{0.0, 0.0, -9.81};  // acceleration of gravity in O
  // Axes (unit, in O) of the rotation errors the spatial index averages over (grasp.rotation_axes).
  std::vector<Eigen::Vector3d> rotation_axes_O{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                               Eigen::Vector3d::UnitZ()};
  TorsionModel torsion = TorsionModel::kSoft;
  // Uniform-density mass properties of the closed solid (spatial problems with a mass).
  Eigen::Vector3d p_OBcm_m = Eigen::Vector3d::Zero();       // centre of mass in O
  Eigen::Matrix3d I_Bcm_O_kg_m2 = Eigen::Matrix3d::Zero();  // inertia about it, O's axes
};

struct Contact {
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();      // contact point in O, m
  Eigen::Vector3d n_hat_O = Eigen::Vector3d::UnitX();  // unit normal, fingertip -> into object
};

struct ContactSet {
  std::vector<Contact> contacts;  // contact i is for finger i
  double score = 0.0;             // selector-specific quality, larger is better
  // Named scores behind `score` (e.g. "psi", "kept_fraction", "epsilon_l1"), and where each
  // contact came from (e.g. "edge 2 at 13.0 mm"), for reports. Appended in ContactSelector 2.0.
  std::map<std::string, double> scores;
  std::vector<std::string> labels;
};

struct ContactSelection {
  StageStatus status = StageStatus::kOk;
  std::string reason;
  std::vector<ContactSet> candidates;  // best first
  // Candidates the selector considered and dropped, counted per reason ("not force closure",
  // "unreachable", ...). Appended in ContactSelector 2.0.
  std::map<std::string, std::size_t> dropped;
  std::size_t considered = 0;  // candidates (e.g. triples) the selector looked at
  std::string score_name;      // what `score` is, e.g. "psi (pinv_polygon + contact_margin)"
};

// Forces the fingertips apply to the object. For planar methods the tangential component is
// along t_hat = z x n_hat (n_hat rotated +pi/2 in the contact plane). Spatial methods also fill
// the appended fields: the tangential force as a 2-vector in the contact's tangent frame
// (t1_hat, t2_hat; mechanics/spatial_contacts.hpp gives the convention), and the torsional moment
// about n_hat_i; tangential_n then holds t1 (the planar tangent's component for a horizontal
// normal).
struct ForcePlan {
  StageStatus status = StageStatus::kOk;
  std::string reason;
  std::string method_used;
  std::vector<double> normal_n;
  std::vector<double> tangential_n;
  std::vector<Eigen::Vector3d> force_O_n;  // full force vector per contact, in O
  std::string solver_status;
  int iterations = 0;
  std::map<std::string, double> diagnostics;  // e.g. "equilibrium_residual_rel"
  // Appended in ForceDistributor 2.0 (spatial methods; empty for planar ones).
  std::vector<Eigen::Vector2d> tangential_2d_n;                 // (t1, t2) per contact, N
  std::vector<std::array<Eigen::Vector3d, 2>> tangent_frame_O;  // (t1_hat, t2_hat) per contact
  std::vector<double> torsion_nm;                               // m_i about n_hat_i, N m
};

// A sampled curve family, e.g. dr_i(theta) for each finger.
struct Curve {
  std::string name;
  std::string x_name;
  std::vector<double> x;
  std::vector<std::vector<double>> y;  // one row per series (per contact)
};

struct IndexReport {
  StageStatus status = StageStatus::kOk;
  std::string reason;
  std::string primary;  // name of the scalar that ranks grasps, e.g. "psi"
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> per_contact;
  std::vector<Curve> curves;
};

// Inverse kinematics: fingertip centre targets -> joint angles.
struct IkRequest {
  std::shared_ptr<const HandModel> hand;
  std::vector<Eigen::Vector3d> p_HF_targets;  // fingertip centres in the palm frame H, m
  std::vector<double> q_seed_rad;             // all fingers' joints in order; empty: preferred
  // Feasibility only (a search over palm poses): stop at the first finger that cannot reach
  // and skip the distance-to-workspace computation. That finger's residual is +inf (or the
  // solver's residual, when it has one anyway); the
  // fingers after it are not solved (reachable false, residual NaN, q meaningless). Added in
  // IkSolver 1.1; a 1.0 plugin ignores it and answers in full, which is also correct.
  bool stop_at_unreachable = false;
};

struct IkResult {
  StageStatus status = StageStatus::kOk;  // kInfeasible when some finger cannot reach
  std::string reason;
  std::vector<double> q_rad;       // all fingers' joints in order, within the joint limits
  std::vector<bool> reachable;     // per finger
  std::vector<double> residual_m;  // per finger, |FK(q) - target|: the distance to the workspace
                                   // (within limits) when unreachable
};

struct JointCommand {
  std::vector<double> q_rad;
  double duration_s = 0.0;  // time to reach q; 0 = as fast as allowed
};

struct JointState {
  std::vector<double> q_rad;
  std::vector<double> qdot_rad_s;
  double stamp_s = 0.0;             // actuator time: wall clock for hardware, simulated for sim
  bool busy = false;                // still executing (moving, settling, a scripted phase)
  std::vector<std::string> faults;  // empty when healthy
};

}  // namespace graspkit
