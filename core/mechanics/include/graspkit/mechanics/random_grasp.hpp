#pragma once
// Seeded random planar three-finger grasps: a random convex polygon (vertices at sorted random
// angles on an ellipse of 15-40 mm half-axes, 4-9 of them), three distinct edges, one contact on
// each at 10-90 % of its length, normals pointing into the polygon. Used by `graspkit compare`'s
// `random_planar` problems and by property tests and benchmarks; the sequence for a seed is
// fixed by std::mt19937 and libstdc++'s distributions.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

struct RandomPlanarGrasp {
  std::vector<Eigen::Vector2d> polygon_O_m;  // counter-clockwise, convex
  PlanarContacts contacts;
};

// Draws one grasp (not necessarily force closure).
[[nodiscard]] RandomPlanarGrasp random_planar_grasp(std::mt19937& rng);

// Draws until `count` grasps are in force closure under friction `mu`; the same (count, seed, mu)
// gives the same grasps.
[[nodiscard]] std::vector<RandomPlanarGrasp> random_force_closure_grasps(std::size_t count,
                                                                         unsigned seed, double mu);

}  // namespace graspkit::mechanics
