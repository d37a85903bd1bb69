#include "graspkit/mechanics/soft_fingertip.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspkit::mechanics {

double force_from_depth(double stiffness_N_per_m2, double depth_m) noexcept {
  return depth_m > 0.0 ? stiffness_N_per_m2 * depth_m * depth_m : 0.0;
}

std::optional<double> depth_from_force(double stiffness_N_per_m2, double force_N) noexcept {
  if (!std::isfinite(stiffness_N_per_m2) || !std::isfinite(force_N) || stiffness_N_per_m2 <= 0.0 ||
      force_N < 0.0) {
    return std::nullopt;
  }
  return std::sqrt(force_N / stiffness_N_per_m2);
}

double contact_damping(double radius_m, double depth_m) noexcept {
  return depth_m > 0.0 ? std::numbers::pi * depth_m * (2.0 * radius_m - depth_m) : 0.0;
}

double damped_force(double stiffness_N_per_m2, double radius_m, double depth_m,
                    double depth_rate_m_per_s) noexcept {
  if (depth_m <= 0.0) return 0.0;
  const double f = force_from_depth(stiffness_N_per_m2, depth_m) +
                   contact_damping(radius_m, depth_m) * depth_rate_m_per_s;
  return std::max(f, 0.0);
}

}  // namespace graspkit::mechanics
