// The 6-D L1 epsilon quality (mechanics/epsilon_spatial.hpp) against values computed
// independently by tests/reference/spatial_epsilon_reference.py (numpy wrenches, scipy's
// ConvexHull), both force normalizations, with and without soft-finger torsion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../support/sanitizer.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"

namespace graspkit::mechanics {
namespace {

using V = Eigen::Vector3d;

struct Grasp {
  std::vector<V> p, n;
};

// The reference script's grasps, built the same way.
Grasp triangle() {
  Grasp g;
  const double z[3] = {0.01, 0.03, 0.02};
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    g.p.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a), z[k]);
    g.n.emplace_back(-std::cos(a), -std::sin(a), 0.0);
  }
  return g;
}

Grasp tetrahedron() {
  Grasp g;
  for (const V& d : {V(1, 1, 1), V(1, -1, -1), V(-1, 1, -1), V(-1, -1, 1)}) {
    g.p.push_back(0.04 * d / std::sqrt(3.0));
    g.n.push_back(-d / std::sqrt(3.0));
  }
  return g;
}

Grasp pair() { return {{V(0.02, 0.005, 0.01), V(-0.02, 0.005, 0.01)}, {V(-1, 0, 0), V(1, 0, 0)}}; }

Grasp one_side() {
  return {{V(-0.02, 0, 0), V(-0.02, 0.01, 0.01), V(-0.02, -0.01, 0.02)},
          {V(1, 0, 0), V(1, 0, 0), V(1, 0, 0)}};
}

SpatialEpsilonResult run(const Grasp& g, const std::vector<double>& levers, double mu, int edges,
                         double rho, ForceNormalization norm) {
  SpatialEpsilonParams params{mu, edges, rho, norm};
  return epsilon_l1_spatial(g.p, g.n, levers, params);
}

struct Case {
  const char* name;
  Grasp grasp;
  std::vector<double> levers;
  double mu;
  int edges;
  double rho;
  ForceNormalization norm;
  double expected;  // /usr/bin/python3 tests/reference/spatial_epsilon_reference.py
};

constexpr auto kForce = ForceNormalization::kUnitForce;
constexpr auto kNormal = ForceNormalization::kUnitNormal;

std::vector<Case> cases() {
  const std::vector<double> soft3 = {0.004, 0.005, 0.006}, soft2 = {0.005, 0.005};
  return {
      {"tri_mu05_e8_unit_force", triangle(), {}, 0.5, 8, 0.04, kForce, 0.0492413951719},
      {"tri_mu05_e8_unit_normal", triangle(), {}, 0.5, 8, 0.04, kNormal, 0.0550535534557},
      {"tri_soft_mu05_e8_unit_force", triangle(), soft3, 0.5, 8, 0.04, kForce, 0.0597111961439},
      {"tri_soft_mu05_e8_unit_normal", triangle(), soft3, 0.5, 8, 0.04, kNormal, 0.0667591467978},
      {"tet_mu03_e6_unit_force", tetrahedron(), {}, 0.3, 6, 0.05, kForce, 0.160257187677},
      {"tet_mu03_e6_unit_normal", tetrahedron(), {}, 0.3, 6, 0.05, kNormal, 0.16731341596},
      {"pair_soft_mu06_e8_unit_force", pair(), soft2, 0.6, 8, 0.03, kForce, 0.0750469189911},
      {"pair_soft_mu06_e8_unit_normal", pair(), soft2, 0.6, 8, 0.03, kNormal, 0.0875189948987},
      {"pair_hard_mu06_e8_unit_force", pair(), {}, 0.6, 8, 0.03, kForce, 0.0},
      {"one_side_mu05_e8_unit_force", one_side(), {}, 0.5, 8, 0.03, kForce, 0.0},
  };
}

TEST(EpsilonSpatial, MatchesTheIndependentReference) {
  for (const Case& c : cases()) {
    const SpatialEpsilonResult r = run(c.grasp, c.levers, c.mu, c.edges, c.rho, c.norm);
    ASSERT_TRUE(r.ok) << c.name << ": " << r.reason;
    // 12 significant digits printed; two hull codes on the same points agree to rounding.
    EXPECT_NEAR(r.epsilon, c.expected, 1e-9) << c.name;
    const int per_contact = c.edges + (c.levers.empty() ? 0 : 2);
    EXPECT_EQ(r.wrenches, per_contact * static_cast<int>(c.grasp.p.size())) << c.name;
    if (c.expected > 0.0) {
      EXPECT_GT(r.facets, 6) << c.name;
    }
  }
}

// Every wrench point of unit_normal is sqrt(1 + mu^2) times that of unit_force: the hull and its
// inner ball scale by the same factor.
TEST(EpsilonSpatial, UnitNormalIsUnitForceScaled) {
  const double mu = 0.4;
  const SpatialEpsilonResult f = run(triangle(), {0.003, 0.003, 0.003}, mu, 8, 0.04, kForce);
  const SpatialEpsilonResult n = run(triangle(), {0.003, 0.003, 0.003}, mu, 8, 0.04, kNormal);
  ASSERT_TRUE(f.ok && n.ok);
  ASSERT_GT(f.epsilon, 0.0);
  EXPECT_NEAR(n.epsilon / f.epsilon, std::sqrt(1.0 + mu * mu), 1e-12);
}

// More points can only grow the hull: 16 edges include the 8 (every other one), torsion adds
// points, and a larger mu moves every edge outward along the cone.
TEST(EpsilonSpatial, GrowsWithEdgesTorsionAndFriction) {
  const double e8 = run(triangle(), {}, 0.5, 8, 0.04, kNormal).epsilon;
  EXPECT_GE(run(triangle(), {}, 0.5, 16, 0.04, kNormal).epsilon, e8 - 1e-15);
  EXPECT_GT(run(triangle(), {0.004, 0.004, 0.004}, 0.5, 8, 0.04, kNormal).epsilon, e8);
  EXPECT_GT(run(triangle(), {}, 0.7, 8, 0.04, kNormal).epsilon, e8);
}

// No force closure, epsilon 0: without friction (every wrench a pure normal force, rank < 6),
// two point contacts (they cannot resist a moment about their common axis), all contacts
// pushing one way (the origin is outside).
TEST(EpsilonSpatial, ZeroWithoutForceClosure) {
  for (const auto& [name, r] :
       {std::pair{"frictionless", run(tetrahedron(), {}, 0.0, 8, 0.05, kForce)},
        std::pair{"two hard contacts", run(pair(), {}, 0.6, 8, 0.03, kNormal)},
        std::pair{"one side", run(one_side(), {}, 0.8, 8, 0.03, kNormal)},
        std::pair{"one side, soft", run(one_side(), {0.01, 0.01, 0.01}, 0.8, 8, 0.03, kNormal)}}) {
    ASSERT_TRUE(r.ok) << name << ": " << r.reason;
    EXPECT_EQ(r.epsilon, 0.0) << name;
  }
}

// The two methods (expanding polytope, qhull's full hull) on seeded random grasps: 2 to 5
// contacts roughly around a 30 mm sphere, normals tilted up to ~17 deg off the centre, random
// friction, levers and normalization; about half are force closure.
TEST(EpsilonSpatial, ExpandingPolytopeAgreesWithTheFullHull) {
  const int cases = test::kSanitized ? 60 : 240;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int closed = 0, fell_back = 0;
  for (int c = 0; c < cases; ++c) {
    Grasp g;
    std::vector<double> levers;
    for (int i = 0; i < 2 + c % 4; ++i) {
      const V d = V(u(rng), u(rng), u(rng)).normalized();
      g.p.push_back(0.03 * d + 0.005 * V(u(rng), u(rng), u(rng)));
      g.n.push_back((-d + 0.3 * V(u(rng), u(rng), u(rng))).normalized());
      levers.push_back(0.005 * (1 + u(rng)));
    }
    if (c % 3 == 0) levers.clear();
    SpatialEpsilonParams params{0.2 + 0.4 * (1 + u(rng)), 8, 0.04, c % 2 ? kForce : kNormal};
    const SpatialEpsilonResult fast = epsilon_l1_spatial(g.p, g.n, levers, params);
    params.method = EpsilonMethod::kFullHull;
    const SpatialEpsilonResult hull = epsilon_l1_spatial(g.p, g.n, levers, params);
    ASSERT_TRUE(fast.ok && hull.ok) << c << ": " << fast.reason << hull.reason;
    EXPECT_EQ(hull.method_used, EpsilonMethod::kFullHull);
    EXPECT_NEAR(fast.epsilon, hull.epsilon, 1e-10) << c;
    closed += hull.epsilon > 0.0;
    fell_back += fast.method_used == EpsilonMethod::kFullHull;
  }
  EXPECT_GT(closed, cases / 4);
  EXPECT_LT(closed, 3 * cases / 4);
  EXPECT_LT(fell_back, cases / 20);  // the fallback is for rare degeneracies
}

TEST(EpsilonSpatial, RejectsBadInput) {
  const Grasp g = triangle();
  EXPECT_FALSE(run(g, {}, 0.5, 2, 0.04, kForce).ok);          // too few edges for a 3-D cone
  EXPECT_FALSE(run(g, {}, 0.5, 8, 0.0, kForce).ok);           // no torque scale
  EXPECT_FALSE(run(g, {}, -0.1, 8, 0.04, kForce).ok);         // negative friction
  EXPECT_FALSE(run(g, {0.1, 0.1}, 0.5, 8, 0.04, kForce).ok);  // a lever missing
  Grasp bad = g;
  bad.n[1] = V::Zero();
  const SpatialEpsilonResult r = run(bad, {}, 0.5, 8, 0.04, kForce);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("contact 2"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace graspkit::mechanics
