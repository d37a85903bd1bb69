#pragma once
// The spatial robustness index (docs/spatial.md), the paper's Sec. 5 carried to 3-D.
//
// The object rotates by theta about a unit axis a through O_obj (the translation error is what
// the index measures: contact survives a translation shorter than the margin). The fingertip
// centre p_ri = p_i - (r - dr_i) n_hat_i stays where it was; its distance to the rotated tangent
// plane (through R p_i, normal R n_hat_i) is
//   d_i(theta) = p.n - p.(R n) + (r - dr) n.(R n),
//   R n = n cos + (a x n) sin + a (a.n)(1 - cos)                       (Rodrigues),
// and Phi_{i,a} = integral over [-phi, phi] of (r - d_i) dtheta has the closed form
//   Phi_{i,a} = dr (S + T c^2) + T (r (1 - c^2) - p.n + (a.p) c),
//   S = 2 sin phi, T = 2 (phi - sin phi), c = a.n.
// For a = z and a horizontal normal (c = 0) this is the paper's Eq. 11. Phi_i is the mean over
// the axes A, so Phi_i = gain_i dr_i + offset_i: affine in dr_i = sqrt(n_i / k_e), concave in n_i.
// Psi = min_i Phi_i.
#include <Eigen/Core>
#include <span>

namespace graspkit::mechanics {

struct SpatialMarginTerms {
  double gain = 0.0;    // rad: dPhi_i / d dr_i
  double offset = 0.0;  // m rad: Phi_i at dr_i = 0
};

// Gain and offset of Phi_i over the axes (each unit). An empty axis list gives zeros.
[[nodiscard]] SpatialMarginTerms spatial_margin_terms(
    const Eigen::Vector3d& p_OC, const Eigen::Vector3d& n_hat, double radius_m, double phi_rad,
    std::span<const Eigen::Vector3d> axes) noexcept;

// r - d_i(theta) about one axis, m.
[[nodiscard]] double spatial_depth_margin_at(const Eigen::Vector3d& p_OC,
                                             const Eigen::Vector3d& n_hat, double radius_m,
                                             double depth_m, const Eigen::Vector3d& axis,
                                             double theta_rad) noexcept;

}  // namespace graspkit::mechanics
