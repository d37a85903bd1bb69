#pragma once
// Does every fingertip still touch the object after an object pose error? Exact planar geometry
// (the check behind IndexEvaluator `monte_carlo_contact`).
//
// The fingertip centres P_ri stay at their targets; the object (the convex cross-section,
// counter-clockwise, object frame) is rotated by theta counter-clockwise about O_obj and then
// translated by p_obj, the motion of the paper's Sec. 5.1. Fingertip i keeps contact when its
// sphere of radius r still penetrates the moved prism: dist(P_ri, moved polygon) < r, i.e.
// dist(R(theta)^T (P_ri - p_obj), polygon) < r (a centre inside the polygon has distance 0).
// Touching exactly (distance == r) is lost: no penetration, no force. With the nearest point on
// the contact edge's interior and p_obj = 0 this distance is Eq. 10's d_i(theta); off the edge
// (the contact slid past a corner) the true distance is larger, which Eq. 10 does not see.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

// The polygon with per-edge data precomputed for the hot loop.
class ConvexOutline {
 public:
  explicit ConvexOutline(std::span<const Eigen::Vector2d> polygon_O);
  // Squared distance from y to the polygon (0 inside); O(edges), no allocation.
  [[nodiscard]] double squared_distance(const Eigen::Vector2d& y) const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return a_.size(); }

 private:
  std::vector<Eigen::Vector2d> a_;  // edge start
  std::vector<Eigen::Vector2d> u_;  // unit direction
  std::vector<double> length_;
};

struct PoseError {
  Eigen::Vector2d p_obj = Eigen::Vector2d::Zero();  // m
  double theta_rad = 0.0;
};

// Per finger: does it keep contact under the pose error? Returns the bit mask (bit i = finger i).
[[nodiscard]] std::uint32_t fingers_in_contact(const ConvexOutline& outline,
                                               std::span<const Eigen::Vector2d> p_OR,
                                               double radius_m, const PoseError& error) noexcept;

enum class PoseDistribution : std::uint8_t {
  kUniform,   // p_obj uniform in the disc |p| <= max_translation, theta uniform in [-phi, phi]
  kGaussian,  // each coordinate N(0, (sigma_fraction * bound)^2), truncated to the same ranges
};

struct MonteCarloParams {
  double max_translation_m = 0.002;
  double phi_rad = 0.25;
  PoseDistribution distribution = PoseDistribution::kUniform;
  double sigma_fraction = 0.5;
  std::uint64_t samples = 100000;
  std::uint64_t seed = 1;
};

struct MonteCarloResult {
  std::uint64_t samples = 0;
  std::uint64_t kept = 0;  // every finger in contact
  std::array<std::uint64_t, kContactCount> kept_finger{};
  [[nodiscard]] double fraction() const noexcept {
    return samples ? static_cast<double>(kept) / static_cast<double>(samples) : 0.0;
  }
  // Standard error of the fraction: sqrt(p (1 - p) / N) (Bernoulli samples).
  [[nodiscard]] double standard_error() const noexcept;
};

// Deterministic for a seed (its own counter-based generator, the same on every platform).
[[nodiscard]] MonteCarloResult monte_carlo_contact(
    const ConvexOutline& outline, const std::array<Eigen::Vector2d, kContactCount>& p_OR,
    double radius_m, const MonteCarloParams& params) noexcept;

}  // namespace graspkit::mechanics
