#pragma once
// Seeded random planar three-finger grasps for property tests and benchmarks: the contacts of
// mechanics::random_planar_grasp (graspkit/mechanics/random_grasp.hpp), and contact triples that
// need not be grasps.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspkit/mechanics/planar_contacts.hpp"
#include "graspkit/mechanics/random_grasp.hpp"

namespace graspkit::test {

inline mechanics::PlanarContacts random_grasp(std::mt19937& rng) {
  return mechanics::random_planar_grasp(rng).contacts;
}

// Three contacts anywhere in a 10 cm square with any normal direction: not necessarily a grasp,
// for tests of the algebra.
inline mechanics::PlanarContacts random_contact_triple(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-0.05, 0.05);
  std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi);
  mechanics::PlanarContacts c;
  for (int i = 0; i < mechanics::kContactCount; ++i) {
    c.p_OC[i] = {pos(rng), pos(rng)};
    const double a = ang(rng);
    c.n_hat[i] = {std::cos(a), std::sin(a)};
  }
  return c;
}

inline std::vector<mechanics::PlanarContacts> random_grasps(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<mechanics::PlanarContacts> grasps;
  while (grasps.size() < count) grasps.push_back(random_grasp(rng));
  return grasps;
}

}  // namespace graspkit::test
