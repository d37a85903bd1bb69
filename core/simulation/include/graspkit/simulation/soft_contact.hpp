#pragma once
// The fingertip contact law (paper Eq. 1, Arimoto et al.) with stick-slip Coulomb friction.
//
// Normal: f_n = k_e dr^2 + xi d(dr)/dt, xi = c_xi pi dr (2r - dr) (the contact disc's area, the
// paper's choice in Sec. 6.2, c_xi = 1 in N s/m^3), clamped at 0 (a fingertip cannot pull).
// Note how small that damping is: xi ~ 2.2e-4 N s/m at dr = 3.4 mm, a damping ratio ~1e-5 of
// the normal mode; what settles the object is the friction model below.
//
// Tangential (stick-slip, a spring-damper to an anchor): when a contact starts, the contact point
// is anchored on the object's surface. While sticking, the fingertip drags the object with
// F_t = k_t s + c_t v_t, s = the contact point's tangential offset from the anchor, v_t the
// tangential slip velocity (fingertip minus object at the contact). When |F_t| would exceed
// mu f_n it slides: F_t is capped at mu f_n and the anchor is moved so that k_t |s| = mu f_n; the
// distance the anchor moves is the slip. A sticking contact holds a static load without creep
// (s is constant), unlike a velocity-regularised friction law.
//
// Torsion (SoftContactParams::torsion, on for spatial problems with grasp.torsion: soft): the
// contact disc (radius a, a^2 = dr (2r - dr)) also resists twisting about the normal, with the
// planner's limit surface (mechanics/spatial_contacts.hpp)
//   ||(F_t, M / e)|| <= mu f_n,   e = torsion_lever_m(r, dr) = (3 pi / 16) a  (Hertz pressure).
// A twist anchor beside the tangential one: theta, the fingertip's rotation relative to the
// object about n since the contact started (integrated from the relative angular velocity).
// While sticking M = k_theta theta + c_theta w_n with Mindlin's ratio for a Hertz contact,
// k_theta / k_t = (16 G a^3 / 3) / (8 G a) = 2 a^2 / 3 (the same contact the lever e comes
// from; a uniform spread of k_t over the disc would give a^2 / 2), and c_theta = c_t 2 a^2 / 3
// (so the twist mode has the tangential one's damping per unit stiffness). When the trial
// (F_t, M / e) leaves the ellipse both are scaled back onto it by the same factor (the
// tangential and the torsional slip are one sliding of the disc) and both anchors follow.
// Off, the law is the point contact above, bit for bit.
#include <Eigen/Geometry>

#include "graspkit/simulation/contact_geometry.hpp"

namespace graspkit::simulation {

struct SoftContactParams {
  double radius_m = 0.012;
  double k_e = 4.2e5;              // N/m^2
  double c_xi = 1.0;               // scale of xi = c_xi pi dr (2r - dr)
  double friction = 0.5;           // mu_0
  double stick_stiffness = 2e5;    // k_t, N/m: stiff, so that sticking is nearly rigid
  double stick_damping = 20.0;     // c_t, N s/m
  bool torsion = false;            // torsional friction (above); off for planar problems
  double twist_ratio = 2.0 / 3.0;  // k_theta = twist_ratio k_t a^2, c_theta alike (Mindlin)
};

// a^2 = dr (2r - dr) (the disc stops growing at dr = r) and k_theta = twist_ratio k_t a^2.
[[nodiscard]] double twist_stiffness(const SoftContactParams& p, double dr);

enum class ContactMode { kNone = 0, kStick = 1, kSlip = 2 };

struct ContactMemory {
  bool active = false;
  // On the object surface, in O; with torsion the fingertip centre's place in O instead (a
  // faceted surface's nearest point jumps between facets, the centre does not; soft_contact.cpp).
  Eigen::Vector3d anchor_O = Eigen::Vector3d::Zero();
  double slip_m = 0.0;          // total slip so far
  double twist_rad = 0.0;       // torsion: relative rotation about n since the twist anchor
  double twist_slip_rad = 0.0;  // torsion: total twist slip so far
};

struct ContactForce {
  ContactMode mode = ContactMode::kNone;
  double normal_n = 0.0;  // f_n >= 0
  Eigen::Vector3d tangential_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_on_object_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();  // where it acts
  Eigen::Vector3d n_out_W = Eigen::Vector3d::UnitX();
  double depth_m = 0.0;
  // Torsion only (zero without): the moment on the object about the inward normal -n_out_W
  // (N m, signed; the plan's n_hat_i and PlanResult::torsion_nm's convention), the
  // lever e (m), and the friction use ||(|F_t|, |M| / e)|| / (mu f_n) (without torsion
  // |F_t| / (mu f_n)).
  double moment_nm = 0.0;
  double lever_m = 0.0;
  double friction_use = 0.0;
  double torsion_use = 0.0;  // |M| / (mu f_n e): the share of the pure-torsion limit
};

// `geometry` in O; X_WO the object's pose; v_rel_W = fingertip velocity minus the object's
// velocity at the contact point. Updates `memory` (anchor, slip). With p.torsion: w_rel_W =
// fingertip angular velocity minus the object's, and dt the step over which the twist anchor
// integrates it (ignored without torsion).
[[nodiscard]] ContactForce soft_contact_force(
    const SoftContactParams& p, const SurfaceContact& geometry, const Eigen::Isometry3d& X_WO,
    const Eigen::Vector3d& v_rel_W, ContactMemory& memory,
    const Eigen::Vector3d& w_rel_W = Eigen::Vector3d::Zero(), double dt = 0.0);

// The elastic energy stored at depth dr: integral of k_e x^2 dx = k_e dr^3 / 3.
[[nodiscard]] inline double elastic_energy(const SoftContactParams& p, double dr) {
  return dr > 0 ? p.k_e * dr * dr * dr / 3.0 : 0.0;
}

}  // namespace graspkit::simulation
