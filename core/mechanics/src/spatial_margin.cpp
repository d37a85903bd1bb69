#include "graspkit/mechanics/spatial_margin.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace graspkit::mechanics {

SpatialMarginTerms spatial_margin_terms(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                                        double r, double phi,
                                        std::span<const Eigen::Vector3d> axes) noexcept {
  SpatialMarginTerms out;
  if (axes.empty()) return out;
  const double S = 2.0 * std::sin(phi);
  const double T = 2.0 * (phi - std::sin(phi));
  const double pn = p.dot(n);
  for (const Eigen::Vector3d& a : axes) {
    const double c = a.dot(n);
    out.gain += S + T * c * c;
    out.offset += T * (r * (1.0 - c * c) - pn + a.dot(p) * c);
  }
  const double count = static_cast<double>(axes.size());
  out.gain /= count;
  out.offset /= count;
  return out;
}

double spatial_depth_margin_at(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double r,
                               double dr, const Eigen::Vector3d& a, double theta) noexcept {
  const Eigen::Vector3d Rn = Eigen::AngleAxisd(theta, a) * n;
  const double d = p.dot(n) - p.dot(Rn) + (r - dr) * n.dot(Rn);
  return r - d;
}

}  // namespace graspkit::mechanics
