#include "graspkit/mechanics/random_spatial_grasp.hpp"

#include <algorithm>
#include <numeric>

#include "graspkit/mechanics/random_grasp.hpp"

namespace graspkit::mechanics {
namespace {

// Area centroid of a convex counter-clockwise polygon.
Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& poly) {
  double area = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double w = a.x() * b.y() - a.y() * b.x();
    area += w;
    c += w * (a + b);
  }
  return c / (3.0 * area);
}

}  // namespace

RandomSpatialGrasp random_spatial_grasp(std::mt19937& rng) {
  RandomSpatialGrasp g;
  g.polygon_O_m = random_planar_grasp(rng).polygon_O_m;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  g.height_m = 0.04 + 0.08 * unit(rng);
  g.mass_kg = 0.02 + 0.28 * unit(rng);
  const Eigen::Vector2d c = centroid(g.polygon_O_m);
  g.p_OBcm_m = {c.x(), c.y(), 0.5 * g.height_m};
  // Faces 0..E-1 are the sides (edge i from vertex i to i + 1), face E the top.
  const int sides = static_cast<int>(g.polygon_O_m.size());
  std::vector<int> faces(static_cast<std::size_t>(sides + 1));
  std::iota(faces.begin(), faces.end(), 0);
  std::shuffle(faces.begin(), faces.end(), rng);
  std::sort(faces.begin(), faces.begin() + 3);
  for (int k = 0; k < 3; ++k) {
    const int f = faces[static_cast<std::size_t>(k)];
    if (f == sides) {
      // Inside the top, towards a random vertex from the centroid but away from the edges.
      const Eigen::Vector2d& v = g.polygon_O_m[static_cast<std::size_t>(rng() % sides)];
      const Eigen::Vector2d q = c + (0.2 + 0.5 * unit(rng)) * (v - c);
      g.p_OC.emplace_back(q.x(), q.y(), g.height_m);
      g.n_hat.emplace_back(0.0, 0.0, -1.0);
      continue;
    }
    const Eigen::Vector2d& a = g.polygon_O_m[static_cast<std::size_t>(f)];
    const Eigen::Vector2d& b = g.polygon_O_m[static_cast<std::size_t>((f + 1) % sides)];
    const Eigen::Vector2d q = a + (0.15 + 0.7 * unit(rng)) * (b - a);
    const Eigen::Vector2d edge = (b - a).normalized();
    g.p_OC.emplace_back(q.x(), q.y(), (0.2 + 0.6 * unit(rng)) * g.height_m);
    g.n_hat.emplace_back(-edge.y(), edge.x(), 0.0);  // the inward normal of a CCW polygon
  }
  return g;
}

std::vector<RandomSpatialGrasp> random_holdable_spatial_grasps(std::size_t count, unsigned seed,
                                                               const SpatialForceLimits& limits,
                                                               const Eigen::Vector3d& gravity_O,
                                                               bool torsion) {
  std::mt19937 rng(seed);
  std::vector<RandomSpatialGrasp> out;
  const std::vector<Eigen::Vector3d> z_axis = {Eigen::Vector3d::UnitZ()};
  // A bound on the draws, so that limits nothing can satisfy (mu near 0) end with fewer grasps.
  for (std::size_t draws = 0; out.size() < count && draws < 1000 * count + 1000; ++draws) {
    RandomSpatialGrasp g = random_spatial_grasp(rng);
    const SpatialGraspResult grasp =
        make_spatial_grasp(g.p_OC, g.n_hat, torsion, g.mass_kg, g.p_OBcm_m, gravity_O);
    if (!grasp.ok) continue;
    const SpatialForceProblemResult p =
        make_spatial_force_problem(grasp.grasp, limits, 0.25, z_axis);
    if (!p.ok) continue;
    if (solve_spatial_barrier(p.problem, SpatialObjective::kMinForce).feasible) {
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace graspkit::mechanics
