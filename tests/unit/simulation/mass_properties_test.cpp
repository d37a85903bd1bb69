// Mass properties against closed forms: a box's inertia is m (b^2 + c^2) / 12 about its centre.
#include <gtest/gtest.h>

#include "graspkit/simulation/mass_properties.hpp"

namespace graspkit::simulation {
namespace {

PrismShape box_prism(double a, double b, double h, Eigen::Vector2d corner) {
  PrismShape p;
  p.polygon_O_m = {corner, corner + Eigen::Vector2d(a, 0), corner + Eigen::Vector2d(a, b),
                   corner + Eigen::Vector2d(0, b)};
  p.height_m = h;
  return p;
}

TEST(MassProperties, BoxPrismMatchesTheClosedForm) {
  const double m = 0.3, a = 0.02, b = 0.05, h = 0.1;
  const MassProperties mp = prism_mass_properties(box_prism(a, b, h, {0.01, -0.02}), m);
  EXPECT_NEAR(mp.p_OBcm.x(), 0.01 + a / 2, 1e-15);
  EXPECT_NEAR(mp.p_OBcm.y(), -0.02 + b / 2, 1e-15);
  EXPECT_NEAR(mp.p_OBcm.z(), h / 2, 1e-15);
  // Relative 1e-12: a handful of sums of products of numbers ~1e-2.
  EXPECT_NEAR(mp.I_Bcm_O(0, 0), m * (b * b + h * h) / 12, 1e-12 * m * h * h);
  EXPECT_NEAR(mp.I_Bcm_O(1, 1), m * (a * a + h * h) / 12, 1e-12 * m * h * h);
  EXPECT_NEAR(mp.I_Bcm_O(2, 2), m * (a * a + b * b) / 12, 1e-12 * m * h * h);
  EXPECT_NEAR(mp.I_Bcm_O(0, 1), 0.0, 1e-12 * m * h * h);
}

TEST(MassProperties, MeshOfTheSameBoxAgreesWithThePrism) {
  const double a = 0.03, b = 0.04, h = 0.06, m = 0.2;
  MeshShape mesh;
  for (int k = 0; k < 8; ++k)
    mesh.vertices_O_m.emplace_back(k & 1 ? a : 0, k & 2 ? b : 0, k & 4 ? h : 0);
  // Outward-facing triangles of the 6 faces.
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const MassProperties from_mesh = mesh_mass_properties(mesh, m);
  const MassProperties from_prism = prism_mass_properties(box_prism(a, b, h, {0, 0}), m);
  EXPECT_LT((from_mesh.p_OBcm - from_prism.p_OBcm).norm(), 1e-15);
  EXPECT_LT((from_mesh.I_Bcm_O - from_prism.I_Bcm_O).norm(), 1e-12 * from_prism.I_Bcm_O.norm());
}

TEST(MassProperties, RejectsDegenerateInput) {
  EXPECT_THROW((void)prism_mass_properties(box_prism(0.01, 0.01, 0.0, {0, 0}), 1.0),
               std::invalid_argument);
  EXPECT_THROW((void)prism_mass_properties(box_prism(0.01, 0.01, 0.1, {0, 0}), 0.0),
               std::invalid_argument);
  EXPECT_THROW((void)mesh_mass_properties(MeshShape{}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace graspkit::simulation
