#pragma once
// Arimoto's lumped soft-fingertip model (paper Eq. 1): f_n = k_e dr^2 + xi(dr) d(dr)/dt.
//
// Units: stiffness k_e in N/m^2 (the paper measured 4.20e5), depth dr in m, force in N, radius in
// m. dr is the deformation depth of the hemispherical tip along the contact normal; dr <= 0 means
// the tip does not touch, so the force is 0. The model is only meaningful for 0 <= dr <= r.

#include <optional>

namespace graspkit::mechanics {

// k_e dr^2 for dr > 0, else 0. No validation: callers on hot paths pass checked k_e.
[[nodiscard]] double force_from_depth(double stiffness_N_per_m2, double depth_m) noexcept;

// Inverse of the static part: sqrt(f / k_e). Empty when f < 0, f or k_e is not finite, or k_e <= 0.
[[nodiscard]] std::optional<double> depth_from_force(double stiffness_N_per_m2,
                                                     double force_N) noexcept;

// xi(dr) = pi dr (2r - dr): the area of the flattened contact disc, used by the paper (Sec. 6.2) as
// the damping coefficient, in m^2 (so xi d(dr)/dt is read in N with an implied unit coefficient).
// 0 for dr <= 0.
[[nodiscard]] double contact_damping(double radius_m, double depth_m) noexcept;

// The full Eq. 1 with xi as above. Clamped at 0: a fingertip cannot pull on the object, and the
// damping term alone would go negative while the tip springs back quickly.
[[nodiscard]] double damped_force(double stiffness_N_per_m2, double radius_m, double depth_m,
                                  double depth_rate_m_per_s) noexcept;

}  // namespace graspkit::mechanics
