#include "graspkit/mechanics/random_grasp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graspkit/mechanics/force_closure.hpp"

namespace graspkit::mechanics {

RandomPlanarGrasp random_planar_grasp(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(4, 9);
  const int n = count(rng);
  const double ax = 0.015 + 0.025 * unit(rng), ay = 0.015 + 0.025 * unit(rng);
  std::vector<double> angles(n);
  for (double& a : angles) a = 2 * std::numbers::pi * unit(rng);
  std::sort(angles.begin(), angles.end());
  RandomPlanarGrasp grasp;
  for (double a : angles) grasp.polygon_O_m.emplace_back(ax * std::cos(a), ay * std::sin(a));
  const auto& v = grasp.polygon_O_m;
  // Three distinct edges, kept in counter-clockwise order.
  std::vector<int> edges(n);
  for (int i = 0; i < n; ++i) edges[i] = i;
  std::shuffle(edges.begin(), edges.end(), rng);
  edges.resize(3);
  std::sort(edges.begin(), edges.end());
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = v[edges[k]], b = v[(edges[k] + 1) % n];
    const double s = 0.1 + 0.8 * unit(rng);
    grasp.contacts.p_OC[k] = a + s * (b - a);
    const Eigen::Vector2d d = (b - a).normalized();
    grasp.contacts.n_hat[k] = Eigen::Vector2d(-d.y(), d.x());  // counter-clockwise: left is inside
  }
  return grasp;
}

std::vector<RandomPlanarGrasp> random_force_closure_grasps(std::size_t count, unsigned seed,
                                                           double mu) {
  std::mt19937 rng(seed);
  std::vector<RandomPlanarGrasp> grasps;
  while (grasps.size() < count) {
    RandomPlanarGrasp g = random_planar_grasp(rng);
    if (force_closure(g.contacts, mu)) grasps.push_back(std::move(g));
  }
  return grasps;
}

}  // namespace graspkit::mechanics
