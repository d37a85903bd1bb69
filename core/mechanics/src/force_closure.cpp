#include "graspkit/mechanics/force_closure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "graspkit/mechanics/equilibrium.hpp"

namespace graspkit::mechanics {
namespace {

constexpr double kParallelWrenches =
    1e-12;                            // |w_i x w_j| of unit wrenches below this: one plane only
constexpr double kSeparates = 1e-12;  // a unit wrench this close to a plane counts as on it

PlanarWrench edge_wrench(const Eigen::Vector2d& p, const Eigen::Vector2d& f, double rho) noexcept {
  return {f.x(), f.y(), cross2(p, f) / rho};
}

double torque_scale(std::span<const Eigen::Vector2d> p_OC) noexcept {
  double rho = 0.0;
  for (const auto& p : p_OC) rho = std::max(rho, p.norm());
  return rho > 0.0 ? rho : 1.0;
}

}  // namespace

bool positively_spanning(std::span<const PlanarWrench> wrenches) noexcept {
  const int m = static_cast<int>(wrenches.size());
  if (m < 4 || m > kMaxClosureWrenches) return false;  // R^3 needs at least 4 generators
  std::array<PlanarWrench, kMaxClosureWrenches> w;
  int count = 0;
  for (const auto& v : wrenches) {
    const double norm = v.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      if (norm == 0.0) continue;  // a zero wrench generates nothing
      return false;
    }
    w[count++] = v / norm;
  }
  bool spans_plane = false;
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      Eigen::Vector3d c = w[i].cross(w[j]);
      const double cn = c.norm();
      if (cn < kParallelWrenches) continue;
      spans_plane = true;
      c /= cn;
      bool all_above = true, all_below = true;
      for (int k = 0; k < count && (all_above || all_below); ++k) {
        const double d = w[k].dot(c);
        all_above = all_above && d >= -kSeparates;
        all_below = all_below && d <= kSeparates;
      }
      if (all_above || all_below) return false;  // c (or -c) is in the dual cone
    }
  }
  return spans_plane;  // rank 1 (all parallel) never spans
}

void friction_edge_wrenches(const PlanarContacts& contacts, double mu, double rho_m,
                            std::array<PlanarWrench, 2 * kContactCount>& out) noexcept {
  for (int i = 0; i < kContactCount; ++i) {
    const Eigen::Vector2d& n = contacts.n_hat[i];
    const Eigen::Vector2d t = tangent_of(n);
    out[2 * i] = edge_wrench(contacts.p_OC[i], n + mu * t, rho_m);
    out[2 * i + 1] = edge_wrench(contacts.p_OC[i], n - mu * t, rho_m);
  }
}

bool force_closure(const PlanarContacts& contacts, double mu) noexcept {
  std::array<PlanarWrench, 2 * kContactCount> w;
  friction_edge_wrenches(contacts, mu, torque_scale(contacts.p_OC), w);
  return positively_spanning(w);
}

bool force_closure(std::span<const Eigen::Vector2d> p_OC, std::span<const Eigen::Vector2d> n_hat,
                   double mu) noexcept {
  if (p_OC.size() != n_hat.size() || 2 * p_OC.size() > kMaxClosureWrenches) return false;
  std::array<PlanarWrench, kMaxClosureWrenches> w;
  const double rho = torque_scale(p_OC);
  for (std::size_t i = 0; i < p_OC.size(); ++i) {
    const Eigen::Vector2d t = tangent_of(n_hat[i]);
    w[2 * i] = edge_wrench(p_OC[i], n_hat[i] + mu * t, rho);
    w[2 * i + 1] = edge_wrench(p_OC[i], n_hat[i] - mu * t, rho);
  }
  return positively_spanning(std::span<const PlanarWrench>(w.data(), 2 * p_OC.size()));
}

}  // namespace graspkit::mechanics
