#include "graspkit/geometry/spatial_pose_error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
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
Eigen::Vector3d draw_in_ball(SplitMix64& state, double bound, const SpatialMonteCarloParams& p) {
  if (!(bound > 0.0)) return Eigen::Vector3d::Zero();
  SplitMix64 rng = state;  // a local copy stays in a register through the rejection loop
  Eigen::Vector3d v;
  if (p.distribution == SpatialPoseDistribution::kUniform) {
    do {
      v = {rng.symmetric(), rng.symmetric(), rng.symmetric()};
    } while (v.squaredNorm() > 1.0);
    v *= bound;
  } else {
    const double sigma = p.sigma_fraction * bound;
    do {
      v = {sigma * rng.normal(), sigma * rng.normal(), sigma * rng.normal()};
    } while (v.squaredNorm() > bound * bound);
  }
  state = rng;
  return v;
}

// R^T of R = exp([w]x), by Rodrigues: R^T = exp(-[w]x).
Eigen::Matrix3d rotation_transpose(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(-angle, w / angle).toRotationMatrix();
}

// Surface points closer than r to earlier centres of a finger: a later centre within r of one of
// them keeps contact without a search (the distance to the surface is at most that to the point).
class WitnessCache {
 public:
  bool near(const Eigen::Vector3d& y, double radius_m) const {
    const double r2 = radius_m * radius_m;
    for (int k = 0; k < count_; ++k) {
      if ((points_[k] - y).squaredNorm() < r2) return true;
    }
    return false;
  }
  void add(const Eigen::Vector3d& q) {
    points_[next_] = q;
    next_ = (next_ + 1) % kSize;
    count_ = std::min(count_ + 1, kSize);
  }

 private:
  static constexpr int kSize = 8;
  std::array<Eigen::Vector3d, kSize> points_;
  int count_ = 0;
  int next_ = 0;
};

// Inside or outside, for centres with no surface within r. Such a centre's open r-ball holds no
// surface point, so every point in it is on the centre's side (the segment between them stays in
// the ball and crosses nothing): a later centre within r of a remembered one takes its side
// without a ray. A finger's centres stay in a ball a few r across, so a few remembered centres
// answer most of them. Exact, and the same answers as SphereReach::inside alone.
class SideCache {
 public:
  bool inside(const SphereReach& solid, const Eigen::Vector3d& y, double radius_m) {
    const double r2 = radius_m * radius_m;
    for (int k = 0; k < count_; ++k) {
      if ((centres_[k] - y).squaredNorm() < r2) return inside_[k];
    }
    const bool in = solid.inside(y);
    centres_[next_] = y;
    inside_[next_] = in;
    next_ = (next_ + 1) % kSize;
    count_ = std::min(count_ + 1, kSize);
    return in;
  }

 private:
  static constexpr int kSize = 16;
  std::array<Eigen::Vector3d, kSize> centres_;
  std::array<bool, kSize> inside_{};
  int count_ = 0;
  int next_ = 0;
};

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

std::vector<SpatialPoseError> spatial_pose_error_samples(const SpatialMonteCarloParams& params) {
  std::vector<SpatialPoseError> out;
  SplitMix64 rng{params.seed};
  for (std::uint64_t k = 0; k < params.samples; ++k) {
    SpatialPoseError e;
    e.p_obj = draw_in_ball(rng, params.max_translation_m, params);
    e.rotation_vector = draw_in_ball(rng, params.phi_rad, params);
    out.push_back(e);
  }
  return out;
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
  std::vector<SideCache> sides(fingers);
  std::vector<WitnessCache> witnesses(fingers);
  Eigen::Vector3d found;
  SplitMix64 rng{params.seed};
  for (std::uint64_t k = 0; k < params.samples; ++k) {
    SpatialPoseError e;
    e.p_obj = draw_in_ball(rng, params.max_translation_m, params);
    e.rotation_vector = draw_in_ball(rng, params.phi_rad, params);
    const Eigen::Matrix3d Rt = rotation_transpose(e.rotation_vector);
    std::uint32_t mask = 0;
    for (std::size_t i = 0; i < fingers; ++i) {
      const Eigen::Vector3d y = Rt * (p_OR[i] - e.p_obj);
      bool kept = witnesses[i].near(y, radius_m);
      if (!kept && solid.surface_within(y, radius_m, &hints[i], &found)) {
        witnesses[i].add(found);
        kept = true;
      }
      if (!kept) kept = sides[i].inside(solid, y, radius_m);
      if (kept) {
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
