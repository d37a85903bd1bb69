#pragma once
// Spatial soft-finger contacts (docs/spatial.md): the contact frame, the grasp map with gravity,
// and the soft fingertip's torsion limit.
//
// Frame of contact i (object frame O): n_hat_i points from the fingertip into the object;
// t1_hat_i = normalize(z x n_hat_i) (e_x when n_hat_i is parallel to z) and
// t2_hat_i = n_hat_i x t1_hat_i. For a horizontal normal t1_hat is the paper's planar tangent
// (n_hat rotated +pi/2 about z) and t2_hat = +z, so a planar problem's forces read the same.
//
// Contact force vector per contact: (n_i, t1_i, t2_i) or, with soft torsion, (n_i, t1_i, t2_i,
// m_i), m_i the moment about n_hat_i (N m). The fingertip applies f_i = n_i n_hat + t1_i t1_hat +
// t2_i t2_hat at P_i and the couple m_i n_hat_i. Equilibrium: G x + w_ext = 0, with w_ext the
// external wrench about O_obj (gravity m g at the centre of mass).
//
// Soft torsion: a fingertip pressed dr deep touches a disc of radius a = sqrt(dr (2r - dr)).
// With Hertz's pressure p(rho) ~ sqrt(1 - rho^2 / a^2) the largest friction moment is
// (3 pi / 16) mu n a (uniform pressure would give 2/3 mu n a); the limit surface is the ellipse
// (|t| / mu n)^2 + (|m| / (e mu n))^2 <= 1 with e = (3 pi / 16) a, i.e. the second-order cone
// ||(t1, t2, m / e)|| <= mu n.
#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

namespace graspkit::mechanics {

inline constexpr int kMaxSpatialContacts = 8;
inline constexpr int kMaxSpatialForceVars = 4 * kMaxSpatialContacts;

using Wrench = Eigen::Matrix<double, 6, 1>;  // [force (N); moment about O_obj (N m)]
using GraspMap = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxSpatialForceVars>;
using SpatialForces = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSpatialForceVars, 1>;

struct TangentFrame {
  Eigen::Vector3d t1_hat;
  Eigen::Vector3d t2_hat;
};

// The convention above. n_hat must be unit.
[[nodiscard]] TangentFrame tangent_frame(const Eigen::Vector3d& n_hat) noexcept;

// e(dr) = (3 pi / 16) sqrt(dr (2r - dr)) in m: the torsion lever of the soft fingertip pressed dr
// deep (0 for dr <= 0; the disc stops growing at dr = r).
[[nodiscard]] double torsion_lever_m(double radius_m, double depth_m) noexcept;

struct SpatialContact {
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_hat = Eigen::Vector3d::UnitX();
  Eigen::Vector3d t1_hat = Eigen::Vector3d::UnitY();
  Eigen::Vector3d t2_hat = Eigen::Vector3d::UnitZ();
};

// The grasp: contacts, how many force variables each has (3, or 4 with torsion), the grasp map
// and the external wrench. Built by make_spatial_grasp.
struct SpatialGrasp {
  int contact_count = 0;
  int vars_per_contact = 3;
  std::array<SpatialContact, kMaxSpatialContacts> contacts{};
  GraspMap G;  // 6 x (vars_per_contact * contact_count)
  Wrench w_ext = Wrench::Zero();

  [[nodiscard]] int var_count() const noexcept { return vars_per_contact * contact_count; }
  [[nodiscard]] int normal_var(int i) const noexcept { return vars_per_contact * i; }
  [[nodiscard]] bool torsion() const noexcept { return vars_per_contact == 4; }
};

struct SpatialGraspResult {
  bool ok = false;
  SpatialGrasp grasp;
  std::string reason;  // which contact is bad and why
};

// Checks the inputs (2..kMaxSpatialContacts contacts, finite values, unit normals within 1e-9)
// and builds the grasp map. gravity_O (m/s^2) acts on mass_kg at p_OBcm.
[[nodiscard]] SpatialGraspResult make_spatial_grasp(std::span<const Eigen::Vector3d> p_OC,
                                                    std::span<const Eigen::Vector3d> n_hat,
                                                    bool torsion, double mass_kg,
                                                    const Eigen::Vector3d& p_OBcm,
                                                    const Eigen::Vector3d& gravity_O);

// The force the fingertip applies (N, in O) and its couple about n_hat (N m) from x.
[[nodiscard]] Eigen::Vector3d contact_force(const SpatialGrasp& g, const SpatialForces& x,
                                            int contact) noexcept;
[[nodiscard]] double contact_torsion(const SpatialGrasp& g, const SpatialForces& x,
                                     int contact) noexcept;

// |G x + w_ext| / (|G|_F |x| + |w_ext|): dimensionless, 0 for exact equilibrium.
[[nodiscard]] double spatial_equilibrium_residual(const SpatialGrasp& g,
                                                  const SpatialForces& x) noexcept;

// How far contact i is outside its cone, N (<= 0 inside): ||(t1, t2, m / e)|| - mu n, with
// e = torsion_lever_m at the depth its own normal force gives (sqrt(n / k_e)). Without torsion
// the m term is absent.
[[nodiscard]] double cone_violation_n(const SpatialGrasp& g, const SpatialForces& x, int contact,
                                      double mu, double stiffness_N_per_m2,
                                      double radius_m) noexcept;

}  // namespace graspkit::mechanics
