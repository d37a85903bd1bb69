#pragma once
// Fingertip targets from planned normal forces (paper Eq. 9) and back.
//
// p_ri = p_i - (r - dr_i) n_hat_i with dr_i = sqrt(n_i / k_e) (Eq. 1 inverted): the hemisphere's
// centre sits r - dr_i behind the contact point along the inward normal. Object frame, m, N.

#include <Eigen/Core>
#include <array>
#include <string>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

[[nodiscard]] inline Eigen::Vector2d fingertip_target(const Eigen::Vector2d& p_OC,
                                                      const Eigen::Vector2d& n_hat, double radius_m,
                                                      double depth_m) noexcept {
  return p_OC - (radius_m - depth_m) * n_hat;
}

// The inverse of fingertip_target: the depth the target commands, r - (p_i - p_ri).n_hat_i.
[[nodiscard]] inline double depth_from_target(const Eigen::Vector2d& p_OC,
                                              const Eigen::Vector2d& n_hat, double radius_m,
                                              const Eigen::Vector2d& p_OR) noexcept {
  return radius_m - (p_OC - p_OR).dot(n_hat);
}

struct FingertipTargets {
  bool ok = false;
  std::array<Eigen::Vector2d, kContactCount> p_OR{};  // m, object frame
  std::array<double, kContactCount> depth_m{};
  std::string reason;  // empty when ok
};

// Fails when r or k_e is not positive, a force is negative or not finite, or a depth exceeds r
// (the hemisphere model of Eq. 1 ends there).
[[nodiscard]] FingertipTargets fingertip_targets(const PlanarContacts& contacts,
                                                 const std::array<double, kContactCount>& n_N,
                                                 double radius_m, double stiffness_N_per_m2);

// Target -> depth -> force (Eq. 9 then Eq. 1): the normal forces the targets would produce.
[[nodiscard]] std::array<double, kContactCount> forces_from_targets(
    const PlanarContacts& contacts, const std::array<Eigen::Vector2d, kContactCount>& p_OR,
    double radius_m, double stiffness_N_per_m2) noexcept;

}  // namespace graspkit::mechanics
