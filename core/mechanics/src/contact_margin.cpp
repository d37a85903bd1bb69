#include "graspkit/mechanics/contact_margin.hpp"

#include <cmath>

#include "graspkit/mechanics/equilibrium.hpp"

namespace graspkit::mechanics {

double depth_margin_at(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat, double radius_m,
                       double depth_m, double theta_rad) noexcept {
  const double pn = p_OC.dot(n_hat);
  const double d = pn + (radius_m - depth_m - pn) * std::cos(theta_rad) +
                   cross2(p_OC, n_hat) * std::sin(theta_rad);
  return radius_m - d;
}

double contact_margin_phi(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat,
                          double radius_m, double depth_m, double phi_rad) noexcept {
  const double s = std::sin(phi_rad);
  return 2.0 * s * depth_m + 2.0 * (phi_rad - s) * (radius_m - p_OC.dot(n_hat));
}

ContactMargins contact_margins(const PlanarContacts& contacts,
                               const std::array<double, kContactCount>& depth_m, double radius_m,
                               double phi_rad) noexcept {
  ContactMargins out;
  for (int i = 0; i < kContactCount; ++i) {
    out.phi_m_rad[i] =
        contact_margin_phi(contacts.p_OC[i], contacts.n_hat[i], radius_m, depth_m[i], phi_rad);
    if (out.phi_m_rad[i] < out.phi_m_rad[out.argmin]) out.argmin = i;
  }
  out.psi_m_rad = out.phi_m_rad[out.argmin];
  return out;
}

bool sample_depth_margin(const Eigen::Vector2d& p_OC, const Eigen::Vector2d& n_hat, double radius_m,
                         double depth_m, double phi_rad, std::span<double> dr_out,
                         std::span<double> theta_out) noexcept {
  if (!theta_out.empty() && theta_out.size() != dr_out.size()) return false;
  const std::size_t n = dr_out.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double theta =
        n == 1 ? 0.0
               : -phi_rad + 2.0 * phi_rad * static_cast<double>(k) / static_cast<double>(n - 1);
    dr_out[k] = depth_margin_at(p_OC, n_hat, radius_m, depth_m, theta);
    if (!theta_out.empty()) theta_out[k] = theta;
  }
  return true;
}

}  // namespace graspkit::mechanics
