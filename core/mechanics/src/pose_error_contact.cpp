#include "graspkit/mechanics/pose_error_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspkit::mechanics {
namespace {

// splitmix64: tiny, fast, statistically good enough for Monte Carlo, and fully specified, so a
// seed gives the same samples with every standard library (std:: distributions do not).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double symmetric() noexcept { return 2.0 * uniform() - 1.0; }                        // [-1, 1)
  // Standard normal by Marsaglia's polar method (no trigonometry).
  double normal() noexcept {
    for (;;) {
      const double x = symmetric(), y = symmetric(), s = x * x + y * y;
      if (s > 0.0 && s < 1.0) return x * std::sqrt(-2.0 * std::log(s) / s);
    }
  }
};

PoseError draw(SplitMix64& rng, const MonteCarloParams& p) noexcept {
  PoseError e;
  const double R = p.max_translation_m;
  if (p.distribution == PoseDistribution::kUniform) {
    // Rejection from the square: uniform in the disc without sqrt or trigonometry.
    if (R > 0.0) {
      for (;;) {
        const double x = rng.symmetric(), y = rng.symmetric();
        if (x * x + y * y <= 1.0) {
          e.p_obj = {R * x, R * y};
          break;
        }
      }
    }
    e.theta_rad = p.phi_rad * rng.symmetric();
    return e;
  }
  if (R > 0.0) {
    const double sigma = p.sigma_fraction * R;
    for (;;) {
      const Eigen::Vector2d q(sigma * rng.normal(), sigma * rng.normal());
      if (q.squaredNorm() <= R * R) {
        e.p_obj = q;
        break;
      }
    }
  }
  if (p.phi_rad > 0.0) {
    for (;;) {
      const double t = p.sigma_fraction * p.phi_rad * rng.normal();
      if (std::abs(t) <= p.phi_rad) {
        e.theta_rad = t;
        break;
      }
    }
  }
  return e;
}

}  // namespace

ConvexOutline::ConvexOutline(std::span<const Eigen::Vector2d> polygon_O) {
  const std::size_t n = polygon_O.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = polygon_O[(i + 1) % n] - polygon_O[i];
    const double length = d.norm();
    if (!(length > 0.0)) continue;
    a_.push_back(polygon_O[i]);
    u_.push_back(d / length);
    length_.push_back(length);
  }
}

double ConvexOutline::squared_distance(const Eigen::Vector2d& y) const noexcept {
  // Counter-clockwise: the inside is left of every edge. Only edges that face y (y strictly
  // right of them) can hold the nearest point of a convex polygon; none facing y: inside.
  double best = -1.0;
  for (std::size_t e = 0; e < a_.size(); ++e) {
    const Eigen::Vector2d w = y - a_[e];
    const double side = u_[e].x() * w.y() - u_[e].y() * w.x();  // < 0: outside this edge
    if (side >= 0.0) continue;
    const double t = std::clamp(w.dot(u_[e]), 0.0, length_[e]);
    const double d2 = (w - t * u_[e]).squaredNorm();
    if (best < 0.0 || d2 < best) best = d2;
  }
  return best < 0.0 ? 0.0 : best;
}

std::uint32_t fingers_in_contact(const ConvexOutline& outline,
                                 std::span<const Eigen::Vector2d> p_OR, double radius_m,
                                 const PoseError& error) noexcept {
  const double c = std::cos(error.theta_rad), s = std::sin(error.theta_rad);
  const double r2 = radius_m * radius_m;
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < p_OR.size() && i < 32; ++i) {
    const Eigen::Vector2d q = p_OR[i] - error.p_obj;
    const Eigen::Vector2d y(c * q.x() + s * q.y(), -s * q.x() + c * q.y());  // R(theta)^T q
    if (outline.squared_distance(y) < r2) mask |= 1u << i;
  }
  return mask;
}

double MonteCarloResult::standard_error() const noexcept {
  if (samples == 0) return 0.0;
  const double p = fraction();
  return std::sqrt(p * (1.0 - p) / static_cast<double>(samples));
}

MonteCarloResult monte_carlo_contact(const ConvexOutline& outline,
                                     const std::array<Eigen::Vector2d, kContactCount>& p_OR,
                                     double radius_m, const MonteCarloParams& params) noexcept {
  MonteCarloResult out;
  SplitMix64 rng{params.seed};
  constexpr std::uint32_t kAll = (1u << kContactCount) - 1;
  for (std::uint64_t k = 0; k < params.samples; ++k) {
    const std::uint32_t mask = fingers_in_contact(outline, p_OR, radius_m, draw(rng, params));
    out.kept += mask == kAll;
    for (int i = 0; i < kContactCount; ++i) out.kept_finger[i] += (mask >> i) & 1u;
  }
  out.samples = params.samples;
  return out;
}

}  // namespace graspkit::mechanics
