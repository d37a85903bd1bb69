#include "graspkit/mechanics/spatial_closure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "graspkit/mechanics/force_closure.hpp"

namespace graspkit::mechanics {
namespace {

// |(P2 - P1) x (P3 - P1)| below this fraction of the longest side squared: the plane is not
// defined well enough to reason about (a triangle 1e-6 as tall as it is long).
constexpr double kCollinearRel = 1e-6;

TupleTest three_contacts(std::span<const Eigen::Vector3d> p, std::span<const Eigen::Vector3d> n,
                         double mu) noexcept {
  TupleTest out;
  const Eigen::Vector3d e12 = p[1] - p[0], e13 = p[2] - p[0];
  const Eigen::Vector3d cross = e12.cross(e13);
  const double longest2 =
      std::max({e12.squaredNorm(), e13.squaredNorm(), (p[2] - p[1]).squaredNorm()});
  const double cross_norm = cross.norm();
  if (!(longest2 > 0.0) || !(cross_norm > kCollinearRel * longest2)) {
    out.verdict = TupleVerdict::kCollinear;
    return out;
  }
  const Eigen::Vector3d u = cross / cross_norm;
  const double alpha = std::atan(mu);
  const double cos_alpha = std::cos(alpha);
  // Planar coordinates: e1 along P1P2, e2 = u x e1; moments about the centroid, scaled by the
  // largest distance from it (the scale does not change closure, only the conditioning).
  const Eigen::Vector3d e1 = e12.normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  const Eigen::Vector3d centre = (p[0] + p[1] + p[2]) / 3.0;
  double rho = 0.0;
  for (int i = 0; i < 3; ++i) rho = std::max(rho, (p[i] - centre).norm());
  std::array<PlanarWrench, 6> w;
  double margin = alpha;
  const double sin_alpha = std::sin(alpha);
  std::array<double, 3> s;
  for (int i = 0; i < 3; ++i) {
    s[i] = std::clamp(n[i].dot(u), -1.0, 1.0);
    if (!(std::abs(s[i]) < sin_alpha)) {
      out.verdict = TupleVerdict::kConeMissesPlane;
      return out;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double cos_theta = std::sqrt(1.0 - s[i] * s[i]);
    const Eigen::Vector3d axis = (n[i] - s[i] * u) / cos_theta;  // in-plane, unit
    const Eigen::Vector3d side = u.cross(axis);
    const double tan_beta =
        std::sqrt(std::max(0.0, cos_theta * cos_theta - cos_alpha * cos_alpha)) / cos_alpha;
    const Eigen::Vector2d q((p[i] - centre).dot(e1), (p[i] - centre).dot(e2));
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d f3 = axis + (k == 0 ? tan_beta : -tan_beta) * side;
      const Eigen::Vector2d f(f3.dot(e1), f3.dot(e2));
      w[2 * i + k] = {f.x(), f.y(), (q.x() * f.y() - q.y() * f.x()) / rho};
    }
  }
  if (!positively_spanning(w)) {
    out.verdict = TupleVerdict::kNoPlanarClosure;
    return out;
  }
  for (int i = 0; i < 3; ++i) margin = std::min(margin, alpha - std::asin(std::abs(s[i])));
  out.cone_margin_rad = margin;
  return out;
}

TupleTest two_contacts(std::span<const Eigen::Vector3d> p, std::span<const Eigen::Vector3d> n,
                       double mu) noexcept {
  TupleTest out;
  const Eigen::Vector3d d = p[1] - p[0];
  const double length = d.norm();
  if (!(length > 0.0)) {
    out.verdict = TupleVerdict::kCollinear;
    return out;
  }
  const Eigen::Vector3d d_hat = d / length;
  const double alpha = std::atan(mu);
  // Finger 0 pushes along +d (towards P1), finger 1 along -d.
  const double a0 = std::acos(std::clamp(n[0].dot(d_hat), -1.0, 1.0));
  const double a1 = std::acos(std::clamp(-n[1].dot(d_hat), -1.0, 1.0));
  if (!(a0 < alpha && a1 < alpha)) {
    out.verdict = TupleVerdict::kNotAntipodal;
    return out;
  }
  out.cone_margin_rad = alpha - std::max(a0, a1);
  return out;
}

}  // namespace

const char* to_string(TupleVerdict verdict) noexcept {
  switch (verdict) {
    case TupleVerdict::kPasses:
      return "passes";
    case TupleVerdict::kCollinear:
      return "contacts collinear";
    case TupleVerdict::kConeMissesPlane:
      return "a friction cone misses the contacts' plane";
    case TupleVerdict::kNoPlanarClosure:
      return "no force closure in the contacts' plane";
    case TupleVerdict::kNotAntipodal:
      return "not antipodal";
  }
  return "?";
}

TupleTest point_contact_closure_prune(std::span<const Eigen::Vector3d> p_OC,
                                      std::span<const Eigen::Vector3d> n_hat, double mu) noexcept {
  if (p_OC.size() == 3 && n_hat.size() == 3) return three_contacts(p_OC, n_hat, mu);
  if (p_OC.size() == 2 && n_hat.size() == 2) return two_contacts(p_OC, n_hat, mu);
  return {TupleVerdict::kCollinear, 0.0};
}

double contact_lift_bound_n(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& up, double mu,
                            double f_max) noexcept {
  const double c = std::clamp(n_hat.dot(up), -1.0, 1.0);
  return f_max * std::max(0.0, c + mu * std::sqrt(std::max(0.0, 1.0 - c * c)));
}

}  // namespace graspkit::mechanics
