#pragma once
// Seeded random planar three-finger grasps for property tests and benchmarks: a random convex
// polygon (vertices at sorted random angles on an ellipse of 15-40 mm half-axes), three distinct
// edges, one contact on each at 10-90 % of its length, normals pointing into the polygon.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::test {

inline mechanics::PlanarContacts random_grasp(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(4, 9);
  const int n = count(rng);
  const double ax = 0.015 + 0.025 * unit(rng), ay = 0.015 + 0.025 * unit(rng);
  std::vector<double> angles(n);
  for (double& a : angles) a = 2 * std::numbers::pi * unit(rng);
  std::sort(angles.begin(), angles.end());
  std::vector<Eigen::Vector2d> v;
  for (double a : angles) v.emplace_back(ax * std::cos(a), ay * std::sin(a));
  // Three distinct edges, kept in counter-clockwise order.
  std::vector<int> edges(n);
  for (int i = 0; i < n; ++i) edges[i] = i;
  std::shuffle(edges.begin(), edges.end(), rng);
  edges.resize(3);
  std::sort(edges.begin(), edges.end());
  mechanics::PlanarContacts c;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = v[edges[k]], b = v[(edges[k] + 1) % n];
    const double s = 0.1 + 0.8 * unit(rng);
    c.p_OC[k] = a + s * (b - a);
    const Eigen::Vector2d d = (b - a).normalized();
    c.n_hat[k] = Eigen::Vector2d(-d.y(), d.x());  // counter-clockwise polygon: left is inside
  }
  return c;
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
