#include "graspkit/mechanics/spatial_contacts.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

namespace graspkit::mechanics {

TangentFrame tangent_frame(const Eigen::Vector3d& n_hat) noexcept {
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitZ().cross(n_hat);
  const double norm = t1.norm();
  // Below 1e-9 the normal is z to within a nanoradian: e_x is then perpendicular to it to the
  // same precision, and a frame that jumps there is no worse than any other choice (a continuous
  // tangent field on the sphere does not exist).
  t1 = norm > 1e-9 ? Eigen::Vector3d(t1 / norm)
                   : Eigen::Vector3d(Eigen::Vector3d::UnitX() - n_hat.x() * n_hat).normalized();
  return {t1, n_hat.cross(t1)};
}

double torsion_lever_m(double radius_m, double depth_m) noexcept {
  if (!(depth_m > 0.0)) return 0.0;
  const double dr = std::min(depth_m, radius_m);
  return 3.0 * std::numbers::pi / 16.0 * std::sqrt(dr * (2.0 * radius_m - dr));
}

SpatialGraspResult make_spatial_grasp(std::span<const Eigen::Vector3d> p_OC,
                                      std::span<const Eigen::Vector3d> n_hat, bool torsion,
                                      double mass_kg, const Eigen::Vector3d& p_OBcm,
                                      const Eigen::Vector3d& gravity_O) {
  SpatialGraspResult out;
  const std::size_t k = p_OC.size();
  if (k != n_hat.size() || k < 2 || k > static_cast<std::size_t>(kMaxSpatialContacts)) {
    out.reason = "needs 2 to " + std::to_string(kMaxSpatialContacts) +
                 " contacts, each with a point and a normal";
    return out;
  }
  if (!std::isfinite(mass_kg) || mass_kg < 0.0 || !p_OBcm.allFinite() || !gravity_O.allFinite()) {
    out.reason = "mass, centre of mass and gravity must be finite (mass >= 0)";
    return out;
  }
  SpatialGrasp& g = out.grasp;
  g.contact_count = static_cast<int>(k);
  g.vars_per_contact = torsion ? 4 : 3;
  g.G.setZero(6, g.var_count());
  for (int i = 0; i < g.contact_count; ++i) {
    const Eigen::Vector3d& p = p_OC[i];
    const Eigen::Vector3d& n = n_hat[i];
    if (!p.allFinite() || !n.allFinite() || std::abs(n.norm() - 1.0) > 1e-9) {
      out.reason = "contact " + std::to_string(i + 1) + ": needs a finite point and a unit normal";
      return out;
    }
    const TangentFrame frame = tangent_frame(n);
    g.contacts[i] = {p, n, frame.t1_hat, frame.t2_hat};
    const Eigen::Vector3d dirs[3] = {n, frame.t1_hat, frame.t2_hat};
    for (int j = 0; j < 3; ++j) {
      g.G.block<3, 1>(0, g.normal_var(i) + j) = dirs[j];
      g.G.block<3, 1>(3, g.normal_var(i) + j) = p.cross(dirs[j]);
    }
    if (torsion) g.G.block<3, 1>(3, g.normal_var(i) + 3) = n;
  }
  const Eigen::Vector3d weight = mass_kg * gravity_O;
  g.w_ext << weight, p_OBcm.cross(weight);
  out.ok = true;
  return out;
}

Eigen::Vector3d contact_force(const SpatialGrasp& g, const SpatialForces& x, int i) noexcept {
  const SpatialContact& c = g.contacts[i];
  const int v = g.normal_var(i);
  return x(v) * c.n_hat + x(v + 1) * c.t1_hat + x(v + 2) * c.t2_hat;
}

double contact_torsion(const SpatialGrasp& g, const SpatialForces& x, int i) noexcept {
  return g.torsion() ? x(g.normal_var(i) + 3) : 0.0;
}

double spatial_equilibrium_residual(const SpatialGrasp& g, const SpatialForces& x) noexcept {
  const double scale = g.G.norm() * x.norm() + g.w_ext.norm();
  if (scale == 0.0) return 0.0;
  return (g.G * x + g.w_ext).norm() / scale;
}

double cone_violation_n(const SpatialGrasp& g, const SpatialForces& x, int i, double mu,
                        double stiffness_N_per_m2, double radius_m) noexcept {
  const int v = g.normal_var(i);
  const double n = x(v);
  double sq = x(v + 1) * x(v + 1) + x(v + 2) * x(v + 2);
  if (g.torsion()) {
    const double m = x(v + 3);
    const double e = torsion_lever_m(radius_m, std::sqrt(std::max(0.0, n) / stiffness_N_per_m2));
    if (m != 0.0 && e == 0.0) return std::numeric_limits<double>::infinity();
    if (m != 0.0) sq += (m / e) * (m / e);
  }
  return std::sqrt(sq) - mu * n;
}

}  // namespace graspkit::mechanics
