#include "graspkit/geometry/spatial_pose_error.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace graspkit::geometry {
namespace {

// splitmix64, as in mechanics/pose_error_contact.cpp: fully specified, so a seed gives the same
// samples with every standard library.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double symmetric() noexcept { return 2.0 * uniform() - 1.0; }
  double normal() noexcept {  // Marsaglia's polar method
    for (;;) {
      const double x = symmetric(), y = symmetric(), s = x * x + y * y;
      if (s > 0.0 && s < 1.0) return x * std::sqrt(-2.0 * std::log(s) / s);
    }
  }
};

// A point of the ball |v| <= bound: uniform (rejection from the cube) or Gaussian per coordinate
// truncated to the ball.
Eigen::Vector3d draw_in_ball(SplitMix64& rng, double bound, const SpatialMonteCarloParams& p) {
  if (!(bound > 0.0)) return Eigen::Vector3d::Zero();
  const double sigma = p.sigma_fraction * bound;
  for (;;) {
    const Eigen::Vector3d v =
        p.distribution == SpatialPoseDistribution::kUniform
            ? Eigen::Vector3d(bound * rng.symmetric(), bound * rng.symmetric(),
                              bound * rng.symmetric())
            : Eigen::Vector3d(sigma * rng.normal(), sigma * rng.normal(), sigma * rng.normal());
    if (v.squaredNorm() <= bound * bound) return v;
  }
}

// R^T of R = exp([w]x), by Rodrigues: R^T = exp(-[w]x).
Eigen::Matrix3d rotation_transpose(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(-angle, w / angle).toRotationMatrix();
}

}  // namespace

double SpatialMonteCarloResult::standard_error() const noexcept {
  if (samples == 0) return 0.0;
  const double p = fraction();
  return std::sqrt(p * (1.0 - p) / static_cast<double>(samples));
}

std::uint32_t spatial_fingers_in_contact(const SphereReach& solid,
                                         std::span<const Eigen::Vector3d> p_OR, double radius_m,
                                         const SpatialPoseError& error) noexcept {
  const Eigen::Matrix3d Rt = rotation_transpose(error.rotation_vector);
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < p_OR.size() && i < 32; ++i) {
    if (solid.reaches(Rt * (p_OR[i] - error.p_obj), radius_m)) mask |= 1u << i;
  }
  return mask;
}

SpatialMonteCarloResult spatial_monte_carlo_contact(const SphereReach& solid,
                                                    std::span<const Eigen::Vector3d> p_OR,
                                                    double radius_m,
                                                    const SpatialMonteCarloParams& params) {
  SpatialMonteCarloResult out;
  const std::size_t fingers = std::min<std::size_t>(p_OR.size(), 32);
  out.kept_finger.assign(fingers, 0);
  const std::uint32_t all = fingers == 32 ? 0xFFFFFFFFu : (1u << fingers) - 1u;
  // Each finger remembers the last triangle that answered yes: consecutive samples put its centre
  // near the same patch, so the first test usually decides (the answer does not depend on it).
  std::vector<std::int32_t> hints(fingers, -1);
  SplitMix64 rng{params.seed};
  for (std::uint64_t k = 0; k < params.samples; ++k) {
    SpatialPoseError e;
    e.p_obj = draw_in_ball(rng, params.max_translation_m, params);
    e.rotation_vector = draw_in_ball(rng, params.phi_rad, params);
    const Eigen::Matrix3d Rt = rotation_transpose(e.rotation_vector);
    std::uint32_t mask = 0;
    for (std::size_t i = 0; i < fingers; ++i) {
      if (solid.reaches(Rt * (p_OR[i] - e.p_obj), radius_m, &hints[i])) {
        mask |= 1u << i;
        ++out.kept_finger[i];
      }
    }
    out.kept += mask == all;
  }
  out.samples = params.samples;
  return out;
}

}  // namespace graspkit::geometry
