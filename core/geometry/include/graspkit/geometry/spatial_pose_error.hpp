#pragma once
// Does every fingertip still touch the object after a 6-D object pose error? The check behind
// IndexEvaluator `monte_carlo_contact` on spatial problems (docs/indices.md); the planar one is
// mechanics/pose_error_contact.hpp.
//
// The fingertip centres p_ri = p_i - (r - dr_i) n_hat_i stay where they are; the object moves by
// x -> R x + p_obj (O_obj is the centre of rotation). Fingertip i keeps contact when its sphere
// still overlaps the moved solid: dist(R^T (p_ri - p_obj), solid) < r (SphereReach, exact).
// Samples: p_obj uniform in the ball |p| <= max_translation and the rotation vector w (R = exp
// [w]x, about the axis w / |w| by |w|) uniform in the ball |w| <= phi; or each coordinate Gaussian
// with sigma = sigma_fraction x the bound, truncated to the same balls (the planar sampler's
// disc and interval become balls).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "graspkit/geometry/sphere_reach.hpp"

namespace graspkit::geometry {

enum class SpatialPoseDistribution : std::uint8_t { kUniform, kGaussian };

struct SpatialMonteCarloParams {
  double max_translation_m = 0.002;
  double phi_rad = 0.25;
  SpatialPoseDistribution distribution = SpatialPoseDistribution::kUniform;
  double sigma_fraction = 0.5;
  std::uint64_t samples = 100000;
  std::uint64_t seed = 1;
};

struct SpatialPoseError {
  Eigen::Vector3d p_obj = Eigen::Vector3d::Zero();            // m
  Eigen::Vector3d rotation_vector = Eigen::Vector3d::Zero();  // rad, axis x angle
};

struct SpatialMonteCarloResult {
  std::uint64_t samples = 0;
  std::uint64_t kept = 0;                  // every finger in contact
  std::vector<std::uint64_t> kept_finger;  // per finger
  [[nodiscard]] double fraction() const noexcept {
    return samples ? static_cast<double>(kept) / static_cast<double>(samples) : 0.0;
  }
  [[nodiscard]] double standard_error() const noexcept;  // sqrt(p (1 - p) / N)
};

// Bit i: finger i keeps contact under the error (at most 32 fingers).
[[nodiscard]] std::uint32_t spatial_fingers_in_contact(const SphereReach& solid,
                                                       std::span<const Eigen::Vector3d> p_OR,
                                                       double radius_m,
                                                       const SpatialPoseError& error) noexcept;

// The pose errors spatial_monte_carlo_contact draws for these parameters, in order (tests).
[[nodiscard]] std::vector<SpatialPoseError> spatial_pose_error_samples(
    const SpatialMonteCarloParams& params);

// Deterministic for a seed (splitmix64, the same numbers on every platform). At most 32 fingers.
// Per finger it remembers surface points found closer than r and centres whose side (inside or
// outside) a ray decided; both answer later samples exactly (see the .cpp), so the counts equal
// spatial_fingers_in_contact's on spatial_pose_error_samples.
[[nodiscard]] SpatialMonteCarloResult spatial_monte_carlo_contact(
    const SphereReach& solid, std::span<const Eigen::Vector3d> p_OR, double radius_m,
    const SpatialMonteCarloParams& params);

}  // namespace graspkit::geometry
