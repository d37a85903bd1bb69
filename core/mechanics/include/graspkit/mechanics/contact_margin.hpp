#pragma once
// The robustness index of the paper (Sec. 5.1, Eqs. 10-11).
//
// For an object rotated by theta about O_obj (theta counter-clockwise, p_obj = 0) the distance from
// the fingertip centre P_ri to the surface is (Eq. 10)
//   d_i(theta) = p_i.n_i + (r - dr_i - p_i.n_i) cos theta + (p_i x n_i) sin theta,
// and the tip still penetrates by r - d_i(theta); contact survives a translation p_obj while
// |p_obj| < r - d_i. Phi(i) = integral over [-phi, phi] of (r - d_i) d theta, closed form (Eq. 11)
//   Phi(i) = 2 sin(phi) dr_i + 2 (phi - sin phi) (r - p_i.n_i),   in m rad;
// Psi = min_i Phi(i). All functions are allocation-free.

#include <Eigen/Core>
#include <array>
#include <span>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

// r - d_i(theta), m (Eq. 10).
[[nodiscard]] double depth_margin_at(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat,
                                     double radius_m, double depth_m, double theta_rad) noexcept;

// Phi(i), m rad (Eq. 11).
[[nodiscard]] double contact_margin_phi(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat,
                                        double radius_m, double depth_m, double phi_rad) noexcept;

struct ContactMargins {
  std::array<double, kContactCount> phi_m_rad{};
  double psi_m_rad = 0.0;
  int argmin = 0;  // 0-based finger attaining Psi (lowest index on a tie)
};

[[nodiscard]] ContactMargins contact_margins(const PlanarContacts& contacts,
                                             const std::array<double, kContactCount>& depth_m,
                                             double radius_m, double phi_rad) noexcept;

// Samples r - d_i(theta) at dr_out.size() evenly spaced theta over [-phi, phi] (both ends
// included; one sample is taken at theta = 0). theta_out is either empty or the same size and then
// receives the angles. Returns false (writing nothing) when the sizes disagree.
bool sample_depth_margin(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat, double radius_m,
                         double depth_m, double phi_rad, std::span<double> dr_out,
                         std::span<double> theta_out = {}) noexcept;

}  // namespace graspkit::mechanics
