#include "graspkit/mechanics/edge_candidates.hpp"

#include <cstdio>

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
  auto fail = [&](const std::string& why) {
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
  // What an edge keeps free at vertex i: the margin, plus the disc's half-width at a corner.
  auto margin_at = [&](int i) {
    return sampling.edge_margin_m +
           (std::abs(turn_at(i)) > sampling.corner_angle_rad ? sampling.corner_clearance_m : 0.0);
  };
  // How many samples each edge gets, in double first: a huge edge must not overflow an int.
  std::vector<double> counts(static_cast<std::size_t>(n), 0.0);
  double total = 0.0, perimeter = 0.0;
  for (int e = 0; e < n; ++e) {
    const double length = (polygon_O[(e + 1) % n] - polygon_O[e]).norm();
    perimeter += length;
    if (!(length > 0.0)) continue;
    const double m0 = margin_at(e), m1 = margin_at((e + 1) % n);
    const double usable = length - m0 - m1;
    if (!(usable >= 0.0)) continue;
    counts[static_cast<std::size_t>(e)] = std::floor(usable / sampling.spacing_m + 1e-9) + 1;
    total += counts[static_cast<std::size_t>(e)];
  }
  if (!std::isfinite(total) ||
      (sampling.max_candidates > 0 && total > static_cast<double>(sampling.max_candidates))) {
    // printf-style: the mechanics objects are linked into tests without fmt.
    char why[320];
    std::snprintf(why, sizeof why,
                  "spacing %g m along a perimeter of %.4g m gives %.3g candidate contacts, more "
                  "than max_candidates = %lld (is the polygon in metres? else raise spacing or "
                  "max_candidates)",
                  sampling.spacing_m, perimeter, total,
                  static_cast<long long>(sampling.max_candidates));
    return fail(why);
  }
  out.reserve(static_cast<std::size_t>(total));
  for (int e = 0; e < n; ++e) {
    const int count = static_cast<int>(counts[static_cast<std::size_t>(e)]);
    if (count == 0) continue;
    const Eigen::Vector2d a = polygon_O[e];
    const Eigen::Vector2d b = polygon_O[(e + 1) % n];
    const double length = (b - a).norm();
    const Eigen::Vector2d u = (b - a) / length;
    const double m0 = margin_at(e), m1 = margin_at((e + 1) % n);
    const double usable = length - m0 - m1;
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
