#include "graspkit/mechanics/fingertip_targets.hpp"

#include <cmath>
#include <cstdio>

#include "graspkit/mechanics/soft_fingertip.hpp"

namespace graspkit::mechanics {

FingertipTargets fingertip_targets(const PlanarContacts& contacts,
                                   const std::array<double, kContactCount>& n_N, double radius_m,
                                   double stiffness_N_per_m2) {
  FingertipTargets out;
  char buf[200];
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    std::snprintf(buf, sizeof buf, "fingertip radius must be finite and > 0 m, got %g", radius_m);
    out.reason = buf;
    return out;
  }
  for (int i = 0; i < kContactCount; ++i) {
    const std::optional<double> dr = depth_from_force(stiffness_N_per_m2, n_N[i]);
    if (!dr) {
      std::snprintf(buf, sizeof buf,
                    "finger %d: no depth for n = %g N with k_e = %g N/m^2 (need n >= 0, k_e > 0)",
                    i + 1, n_N[i], stiffness_N_per_m2);
      out.reason = buf;
      return out;
    }
    if (*dr > radius_m) {
      std::snprintf(buf, sizeof buf,
                    "finger %d: depth %g m exceeds the fingertip radius %g m (n = %g N)", i + 1,
                    *dr, radius_m, n_N[i]);
      out.reason = buf;
      return out;
    }
    out.depth_m[i] = *dr;
    out.p_OR[i] = fingertip_target(contacts.p_OC[i], contacts.n_hat[i], radius_m, *dr);
  }
  out.ok = true;
  return out;
}

std::array<double, kContactCount> forces_from_targets(
    const PlanarContacts& contacts, const std::array<Eigen::Vector2d, kContactCount>& p_OR,
    double radius_m, double stiffness_N_per_m2) noexcept {
  std::array<double, kContactCount> n{};
  for (int i = 0; i < kContactCount; ++i) {
    n[i] =
        force_from_depth(stiffness_N_per_m2,
                         depth_from_target(contacts.p_OC[i], contacts.n_hat[i], radius_m, p_OR[i]));
  }
  return n;
}

}  // namespace graspkit::mechanics
