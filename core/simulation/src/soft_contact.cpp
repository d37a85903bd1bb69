#include "graspkit/simulation/soft_contact.hpp"

#include <algorithm>
#include <numbers>

namespace graspkit::simulation {

ContactForce soft_contact_force(const SoftContactParams& p, const SurfaceContact& g,
                                const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& v_rel_W,
                                ContactMemory& memory) {
  ContactForce out;
  if (!g.touching) {
    memory.active = false;
    return out;
  }
  const double dr = g.depth_m;
  out.depth_m = dr;
  out.n_out_W = X_WO.linear() * g.n_out_O;
  out.p_WC = X_WO * g.p_OC;
  const Eigen::Vector3d& n = out.n_out_W;
  const double dr_dot = -v_rel_W.dot(n);  // the fingertip moving into the object deepens dr
  const double xi = p.c_xi * std::numbers::pi * dr * (2 * p.radius_m - dr);
  out.normal_n = std::max(0.0, p.k_e * dr * dr + xi * dr_dot);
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
  out.tangential_W = F_t;
  out.force_on_object_W = -out.normal_n * n + F_t;
  return out;
}

}  // namespace graspkit::simulation
