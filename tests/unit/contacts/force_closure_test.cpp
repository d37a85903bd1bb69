// Planar frictional force closure (mechanics/force_closure.hpp) against hand-worked cases, and
// against the epsilon metric on random triples (epsilon > 0 exactly when force closure).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../support/paper_example.hpp"
#include "../../support/random_grasps.hpp"
#include "graspkit/mechanics/epsilon_quality.hpp"
#include "graspkit/mechanics/force_closure.hpp"

namespace graspkit::mechanics {
namespace {

using V = Eigen::Vector2d;

bool closure(std::vector<V> p, std::vector<V> n, double mu) {
  for (auto& v : n) v.normalize();
  return force_closure(std::span<const V>(p), std::span<const V>(n), mu);
}

// Hand-worked: two antipodal contacts on a 20 mm wide part, normals along the line joining them.
// The cones (half-angle atan mu) contain the joining line, so with any mu > 0 the pair squeezes
// and twists (Nguyen 1988); with mu = 0 the two normal wrenches are opposite and nothing resists
// a tangential push or a torque.
TEST(ForceClosure, AntipodalPair) {
  const std::vector<V> p = {{0.01, 0}, {-0.01, 0}};
  const std::vector<V> n = {{-1, 0}, {1, 0}};
  EXPECT_TRUE(closure(p, n, 0.5));
  EXPECT_TRUE(closure(p, n, 0.05));
  EXPECT_FALSE(closure(p, n, 0.0));
}

// Not antipodal: the joining line makes 45 deg with the normals (contacts offset by 20 mm along
// y). Closure needs the line inside both cones: tan(45 deg) = 1 < mu.
TEST(ForceClosure, PairOffTheLineNeedsFrictionAboveTheAngle) {
  const std::vector<V> p = {{0.01, 0.01}, {-0.01, -0.01}};
  const std::vector<V> n = {{-1, 0}, {1, 0}};
  EXPECT_FALSE(closure(p, n, 0.9));
  EXPECT_TRUE(closure(p, n, 1.1));
}

// Three contacts at the edge midpoints of an equilateral triangle, normals to the centre: the
// normal wrenches positively span only the force plane (their torques are 0), so friction must
// provide torque in both senses; any mu > 0 does (each cone edge has torque +- mu r). mu = 0:
// three wrenches cannot span R^3.
TEST(ForceClosure, ThreeContactsOnATriangle) {
  std::vector<V> p, n;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * std::numbers::pi * k / 3;
    p.emplace_back(0.015 * std::cos(a), 0.015 * std::sin(a));
    n.emplace_back(-std::cos(a), -std::sin(a));
  }
  EXPECT_TRUE(closure(p, n, 0.3));
  EXPECT_TRUE(closure(p, n, 0.01));
  EXPECT_FALSE(closure(p, n, 0.0));
}

// Parallel normals, all pushing +x: no contact pulls back, whatever the friction.
TEST(ForceClosure, ParallelNormalsNeverClose) {
  const std::vector<V> p = {{0, 0.01}, {0, -0.01}, {0.005, 0}};
  const std::vector<V> n = {{1, 0}, {1, 0}, {1, 0}};
  EXPECT_FALSE(closure(p, n, 0.5));
  EXPECT_FALSE(closure(p, n, 5.0));
}

// Friction 0: four frictionless contacts on a square's sides, two on each of two opposite sides
// offset from the centre line, do close (the offsets give torque of both signs); three never do.
TEST(ForceClosure, FrictionlessNeedsFourContacts) {
  const std::vector<V> p4 = {{0.02, 0.005}, {-0.02, -0.005}, {0.005, 0.02}, {-0.005, -0.02}};
  const std::vector<V> n4 = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  EXPECT_TRUE(closure(p4, n4, 0.0));
  EXPECT_FALSE(closure({p4[0], p4[1], p4[2]}, {n4[0], n4[1], n4[2]}, 0.0));
  // The same four with the offsets removed: every normal through the centre, no torque at all.
  EXPECT_FALSE(closure({{0.02, 0}, {-0.02, 0}, {0, 0.02}, {0, -0.02}}, n4, 0.0));
}

// The paper's printed contacts have force closure with the paper's mu = 0.5 (the paper plans
// forces on them), and lose it without friction.
TEST(ForceClosure, PaperContacts) {
  EXPECT_TRUE(force_closure(test::paper_contacts(), 0.5));
  EXPECT_FALSE(force_closure(test::paper_contacts(), 0.0));
}

// The same predicate two ways: the exact test, and epsilon > 0 from cddlib's hull. Random
// triples anywhere with any normals, so both outcomes occur; cases within 1e-9 of the boundary
// (epsilon that small) are skipped since there the two tolerances differ.
TEST(ForceClosure, AgreesWithEpsilonOnRandomTriples) {
  std::mt19937 rng(6);
  int closed = 0, open = 0;
  for (int k = 0; k < 600; ++k) {
    const PlanarContacts c = k % 2 ? test::random_contact_triple(rng) : test::random_grasp(rng);
    const double mu = 0.1 + 0.8 * (k % 7) / 6.0;
    EpsilonParams params;
    params.friction_coefficient = mu;
    params.torque_scale_m = 0.05;
    const EpsilonResult eps = epsilon_l1(c.p_OC, c.n_hat, params);
    ASSERT_TRUE(eps.ok) << eps.reason;
    if (eps.epsilon > 0 && eps.epsilon < 1e-9) continue;
    const bool fc = force_closure(c, mu);
    EXPECT_EQ(fc, eps.epsilon > 0) << "case " << k << " epsilon " << eps.epsilon;
    (fc ? closed : open)++;
  }
  EXPECT_GT(closed, 100);  // both outcomes are exercised
  EXPECT_GT(open, 100);
}

}  // namespace
}  // namespace graspkit::mechanics
