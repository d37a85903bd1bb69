#include "graspkit/simulation/soft_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graspkit/mechanics/spatial_contacts.hpp"

namespace graspkit::simulation {
namespace {

// The normal law both contact models share: f_n = k_e dr^2 + xi d(dr)/dt, clamped at 0, and where
// it acts (the contact point, the outward normal, in W).
ContactForce normal_force(const SoftContactParams& p, const SurfaceContact& g,
                          const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& v_rel_W) {
  ContactForce out;
  const double dr = g.depth_m;
  out.depth_m = dr;
  out.n_out_W = X_WO.linear() * g.n_out_O;
  out.p_WC = X_WO * g.p_OC;
  const double dr_dot = -v_rel_W.dot(out.n_out_W);  // the fingertip moving in deepens dr
  const double xi = p.c_xi * std::numbers::pi * dr * (2 * p.radius_m - dr);
  out.normal_n = std::max(0.0, p.k_e * dr * dr + xi * dr_dot);
  return out;
}

// The contact with torsional friction (soft_contact.hpp): the point contact's normal force and
// tangential spring, a twist spring beside it, both limited by one elliptic limit surface.
ContactForce soft_contact_force_twist(const SoftContactParams& p, const SurfaceContact& g,
                                      const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& v_rel_W,
                                      const Eigen::Vector3d& w_rel_W, double dt,
                                      ContactMemory& memory) {
  ContactForce out = normal_force(p, g, X_WO, v_rel_W);
  const double dr = g.depth_m;
  const Eigen::Vector3d& n = out.n_out_W;
  // The tangential anchor is the fingertip centre's place in O when it stuck, not the surface
  // point: on a faceted concave scan (the mug's inner wall) the nearest surface point jumps
  // between two facets (0.19 mm, 1.4 deg) as the centre crosses their bisector, and a spring on
  // the surface point then slides the contact every other step (the anchor moved 0.5 m in the
  // mug's 1.5 s lift, a chatter at the cone's edge). The centre moves smoothly; on a flat face
  // its tangential motion is the contact point's.
  const Eigen::Vector3d p_OS = g.p_OC + (p.radius_m - dr) * g.n_out_O;
  const Eigen::Vector3d p_WS = X_WO * p_OS;
  if (!memory.active) {
    memory.active = true;
    memory.anchor_O = p_OS;
    memory.twist_rad = 0.0;
  }
  const Eigen::Vector3d anchor_W = X_WO * memory.anchor_O;
  Eigen::Vector3d s = p_WS - anchor_W;
  s -= s.dot(n) * n;
  const Eigen::Vector3d v_t = v_rel_W - v_rel_W.dot(n) * n;
  Eigen::Vector3d F_t = p.stick_stiffness * s + p.stick_damping * v_t;
  // The twist: the fingertip turning about n relative to the object winds the anchor up.
  const double w_n = w_rel_W.dot(n);
  memory.twist_rad += w_n * dt;
  const double k_th = twist_stiffness(p, dr);
  const double c_th = p.stick_stiffness > 0 ? p.stick_damping * k_th / p.stick_stiffness : 0.0;
  double M = k_th * memory.twist_rad + c_th * w_n;
  const double e = mechanics::torsion_lever_m(p.radius_m, dr);
  out.lever_m = e;
  const double cap = p.friction * out.normal_n;
  const double t_mag = F_t.norm();
  // Without a lever (dr -> 0) the disc has no area to twist on: no moment, anchor reset.
  const double m_scaled = e > 0 ? M / e : 0.0;
  if (!(e > 0)) M = memory.twist_rad = 0.0;
  const double use = std::sqrt(t_mag * t_mag + m_scaled * m_scaled);
  out.mode = ContactMode::kStick;
  if (use > cap) {
    out.mode = ContactMode::kSlip;
    const double scale = use > 0 ? cap / use : 0.0;
    F_t *= scale;
    M *= scale;
    // Moved in the tangent plane only (the centre's normal offset from it is the squeeze, not
    // slip), so that the spring alone carries the sliding force.
    const Eigen::Vector3d move =
        p.stick_stiffness > 0 ? Eigen::Vector3d(s - F_t / p.stick_stiffness) : s;
    const Eigen::Vector3d new_anchor_W = anchor_W + move;
    memory.slip_m += move.norm();
    memory.anchor_O = X_WO.inverse() * new_anchor_W;
    // The twist anchor follows so that the twist spring alone carries the capped moment.
    const double new_twist = k_th > 0 ? M / k_th : 0.0;
    memory.twist_slip_rad += std::abs(new_twist - memory.twist_rad);
    memory.twist_rad = new_twist;
  }
  out.friction_use = cap > 0 ? std::min(use, cap) / cap : (use > 0 ? 1.0 : 0.0);
  out.moment_nm = -M;  // reported about the inward normal, as the plan's torsion_nm
  out.torsion_use = cap > 0 && e > 0 ? std::abs(M) / (cap * e) : 0.0;
  out.tangential_W = F_t;
  out.force_on_object_W = -out.normal_n * n + F_t;
  return out;
}

}  // namespace

double twist_stiffness(const SoftContactParams& p, double dr) {
  if (!(dr > 0)) return 0.0;
  const double d = std::min(dr, p.radius_m);
  return p.twist_ratio * p.stick_stiffness * d * (2 * p.radius_m - d);
}

ContactForce soft_contact_force(const SoftContactParams& p, const SurfaceContact& g,
                                const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& v_rel_W,
                                ContactMemory& memory, const Eigen::Vector3d& w_rel_W, double dt) {
  if (!g.touching) {
    memory.active = false;
    return {};
  }
  if (p.torsion) return soft_contact_force_twist(p, g, X_WO, v_rel_W, w_rel_W, dt, memory);
  ContactForce out = normal_force(p, g, X_WO, v_rel_W);
  const Eigen::Vector3d& n = out.n_out_W;
  if (!memory.active) {
    memory.active = true;
    memory.anchor_O = g.p_OC;
  }
  const Eigen::Vector3d anchor_W = X_WO * memory.anchor_O;
  Eigen::Vector3d s = out.p_WC - anchor_W;
  s -= s.dot(n) * n;
  const Eigen::Vector3d v_t = v_rel_W - v_rel_W.dot(n) * n;
  Eigen::Vector3d F_t = p.stick_stiffness * s + p.stick_damping * v_t;
  const double cap = p.friction * out.normal_n;
  const double mag = F_t.norm();
  out.mode = ContactMode::kStick;
  if (mag > cap) {
    out.mode = ContactMode::kSlip;
    F_t = mag > 0 ? Eigen::Vector3d(F_t * (cap / mag)) : Eigen::Vector3d::Zero();
    // The anchor follows so that the spring alone carries the sliding force.
    const Eigen::Vector3d new_anchor_W =
        p.stick_stiffness > 0 ? Eigen::Vector3d(out.p_WC - F_t / p.stick_stiffness) : out.p_WC;
    memory.slip_m += (new_anchor_W - anchor_W).norm();
    memory.anchor_O = X_WO.inverse() * new_anchor_W;
  }
  out.friction_use = cap > 0 ? std::min(mag, cap) / cap : 0.0;
  out.tangential_W = F_t;
  out.force_on_object_W = -out.normal_n * n + F_t;
  return out;
}

}  // namespace graspkit::simulation
