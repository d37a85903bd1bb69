#include "graspkit/mechanics/edge_candidates.hpp"

#include <algorithm>
#include <cmath>

namespace graspkit::mechanics {

double contact_disc_half_width(double radius_m, double depth_m) noexcept {
  if (!(depth_m > 0.0)) return 0.0;
  if (depth_m >= radius_m) return radius_m;
  return std::sqrt(depth_m * (2.0 * radius_m - depth_m));
}

std::vector<EdgeCandidate> sample_edge_candidates(std::span<const Eigen::Vector2d> polygon_O,
                                                  const EdgeSampling& sampling,
                                                  std::string* reason) {
  std::vector<EdgeCandidate> out;
  const int n = static_cast<int>(polygon_O.size());
  auto fail = [&](const char* why) {
    if (reason) *reason = why;
    return std::vector<EdgeCandidate>{};
  };
  if (n < 3) return fail("the cross-section has fewer than 3 vertices");
  if (!(sampling.spacing_m > 0.0)) return fail("the spacing must be positive");
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& a = polygon_O[i];
    const auto& b = polygon_O[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (!(area2 > 0.0)) return fail("the cross-section is not counter-clockwise");
  // Turning angle at vertex i, between edge i-1 and edge i.
  auto turn_at = [&](int i) {
    const Eigen::Vector2d d0 = polygon_O[i] - polygon_O[(i + n - 1) % n];
    const Eigen::Vector2d d1 = polygon_O[(i + 1) % n] - polygon_O[i];
    return std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
  };
  for (int e = 0; e < n; ++e) {
    const Eigen::Vector2d a = polygon_O[e];
    const Eigen::Vector2d b = polygon_O[(e + 1) % n];
    const double length = (b - a).norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector2d u = (b - a) / length;
    const double m0 =
        sampling.edge_margin_m +
        (std::abs(turn_at(e)) > sampling.corner_angle_rad ? sampling.corner_clearance_m : 0.0);
    const double m1 =
        sampling.edge_margin_m + (std::abs(turn_at((e + 1) % n)) > sampling.corner_angle_rad
                                      ? sampling.corner_clearance_m
                                      : 0.0);
    const double usable = length - m0 - m1;
    if (usable < 0.0) continue;
    const int count = static_cast<int>(std::floor(usable / sampling.spacing_m + 1e-9)) + 1;
    const double start = m0 + 0.5 * (usable - (count - 1) * sampling.spacing_m);
    for (int k = 0; k < count; ++k) {
      EdgeCandidate c;
      c.edge = e;
      c.s_m = start + k * sampling.spacing_m;
      c.edge_length_m = length;
      c.p_OC = a + c.s_m * u;
      c.n_hat = Eigen::Vector2d(-u.y(), u.x());  // counter-clockwise: the inside is on the left
      out.push_back(c);
    }
  }
  if (out.empty() && reason) *reason = "no edge is long enough for the margins";
  return out;
}

}  // namespace graspkit::mechanics
