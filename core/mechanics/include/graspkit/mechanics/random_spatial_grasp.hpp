#pragma once
// Seeded random spatial grasps for property tests, benchmarks and `graspkit compare`'s
// `random_spatial` problems: a random convex prism (the cross-section of random_planar_grasp,
// 40-120 mm tall, 0.02-0.3 kg of uniform density) standing on z = 0, and three contacts on three
// distinct faces chosen among its sides and its top (points at 15-85 % along a side's edge and
// 20-80 % of the height; on the top, inside the polygon away from its edges), normals into the
// solid. The sequence for a seed is fixed by std::mt19937 and libstdc++'s distributions.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "graspkit/mechanics/spatial_forces.hpp"

namespace graspkit::mechanics {

struct RandomSpatialGrasp {
  std::vector<Eigen::Vector2d> polygon_O_m;  // counter-clockwise, convex
  double height_m = 0.0;
  double mass_kg = 0.0;
  Eigen::Vector3d p_OBcm_m = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> p_OC;   // 3 contacts
  std::vector<Eigen::Vector3d> n_hat;  // unit, into the solid
};

[[nodiscard]] RandomSpatialGrasp random_spatial_grasp(std::mt19937& rng);

// Draws until `count` grasps can hold the prism's weight under `gravity_O` with `limits` (a
// min-force solve is feasible): the same arguments give the same grasps. Gives up after
// 1000 draws per grasp asked for (limits nothing satisfies), returning fewer.
[[nodiscard]] std::vector<RandomSpatialGrasp> random_holdable_spatial_grasps(
    std::size_t count, unsigned seed, const SpatialForceLimits& limits,
    const Eigen::Vector3d& gravity_O, bool torsion);

}  // namespace graspkit::mechanics
