// mechanics/spatial_closure.hpp: the point-contact prunes are necessary conditions of 3-D force
// closure (whenever they reject a tuple, the 6-D epsilon without torsion is 0), and the lift
// bound against a brute-force maximum over the cone.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../support/sanitizer.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/spatial_closure.hpp"

namespace graspkit::mechanics {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kMu = 0.5;

// Three contacts on a 30 mm cylinder about z at 120 deg, normals towards the axis, each tilted
// by `tilt` out of the horizontal plane.
void ring(double tilt, std::vector<V3>& p, std::vector<V3>& n) {
  p.clear();
  n.clear();
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    p.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a), 0.05);
    n.emplace_back(-std::cos(tilt) * std::cos(a), -std::cos(tilt) * std::sin(a), std::sin(tilt));
  }
}

TEST(SpatialClosure, ARingGraspPassesWithTheFullConeMargin) {
  std::vector<V3> p, n;
  ring(0.0, p, n);
  const TupleTest t = point_contact_closure_prune(p, n, kMu);
  EXPECT_EQ(t.verdict, TupleVerdict::kPasses);
  EXPECT_NEAR(t.cone_margin_rad, std::atan(kMu), 1e-12);
  ring(0.3, p, n);  // 0.3 rad out of the plane, alpha = 0.4636 rad
  const TupleTest tilted = point_contact_closure_prune(p, n, kMu);
  EXPECT_EQ(tilted.verdict, TupleVerdict::kPasses);
  EXPECT_NEAR(tilted.cone_margin_rad, std::atan(kMu) - 0.3, 1e-12);
}

TEST(SpatialClosure, ConesThatMissThePlaneAreRejected) {
  std::vector<V3> p, n;
  ring(std::atan(kMu) + 0.01, p, n);
  EXPECT_EQ(point_contact_closure_prune(p, n, kMu).verdict, TupleVerdict::kConeMissesPlane);
}

TEST(SpatialClosure, ContactsPushingOneWayHaveNoPlanarClosure) {
  // Three contacts on the x = 0 face of a box, all pushing +x: in-plane cones, no closure.
  const std::vector<V3> p = {{0, 0, 0}, {0, 0.02, 0}, {0, 0, 0.02}};
  const std::vector<V3> n = {V3::UnitX(), V3::UnitX(), V3::UnitX()};
  // The contacts' plane is x = 0 and the normals are perpendicular to it: the cones miss it.
  EXPECT_EQ(point_contact_closure_prune(p, n, kMu).verdict, TupleVerdict::kConeMissesPlane);
  // In the z = 0 plane, but every cone's force has a +x component (normals +x, +x and 60 deg
  // from +x, cones 26.6 deg wide): nothing can push the object towards -x.
  const std::vector<V3> q = {{0, 0, 0}, {0, 0.10, 0}, {0.02, 0.05, 0}};
  const std::vector<V3> m = {V3::UnitX(), V3::UnitX(), V3(0.5, -std::sqrt(0.75), 0)};
  EXPECT_EQ(point_contact_closure_prune(q, m, kMu).verdict, TupleVerdict::kNoPlanarClosure);
}

TEST(SpatialClosure, CollinearContactsAreRejected) {
  const std::vector<V3> p = {{0, 0, 0}, {0.01, 0, 0}, {0.02, 0, 0}};
  const std::vector<V3> n = {V3::UnitY(), -V3::UnitY(), V3::UnitY()};
  EXPECT_EQ(point_contact_closure_prune(p, n, kMu).verdict, TupleVerdict::kCollinear);
}

TEST(SpatialClosure, TwoContactsMustBeAntipodal) {
  const std::vector<V3> p = {{-0.02, 0, 0}, {0.02, 0, 0.005}};
  const std::vector<V3> n = {V3::UnitX(), -V3::UnitX()};
  const TupleTest t = point_contact_closure_prune(p, n, kMu);
  EXPECT_EQ(t.verdict, TupleVerdict::kPasses);
  // The segment is atan(5 / 40) off both normals.
  EXPECT_NEAR(t.cone_margin_rad, std::atan(kMu) - std::atan(0.125), 1e-12);
  const std::vector<V3> far = {{-0.02, 0, 0}, {0.02, 0, 0.03}};
  EXPECT_EQ(point_contact_closure_prune(far, n, kMu).verdict, TupleVerdict::kNotAntipodal);
}

// Necessity on random triples: contacts on a unit-ish sphere-like blob with random inward-ish
// normals. Every rejected tuple must have epsilon 0 (point contacts, exact cones approximated
// from inside by 16 edges: an inner polytope, so epsilon > 0 there implies closure).
TEST(SpatialClosure, EveryRejectedTripleHasNoForceClosure) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  SpatialEpsilonParams params;
  params.friction_coefficient = kMu;
  params.cone_edges = 16;
  params.torque_scale_m = 0.05;
  int rejected = 0, passed = 0, passed_closed = 0;
  const int trials = test::kSanitized ? 1000 : 3000;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<V3> p, n;
    for (int i = 0; i < 3; ++i) {
      const V3 d = V3(gauss(rng), gauss(rng), gauss(rng)).normalized();
      p.push_back(0.04 * d);
      // Inward normal, perturbed by up to ~0.6 rad.
      n.push_back((-d + 0.35 * V3(gauss(rng), gauss(rng), gauss(rng))).normalized());
    }
    const TupleTest t = point_contact_closure_prune(p, n, kMu);
    const SpatialEpsilonResult e = epsilon_l1_spatial(p, n, {}, params);
    ASSERT_TRUE(e.ok) << e.reason;
    if (t.verdict != TupleVerdict::kPasses) {
      ++rejected;
      EXPECT_EQ(e.epsilon, 0.0) << "trial " << trial << ": " << to_string(t.verdict);
    } else {
      ++passed;
      passed_closed += e.epsilon > 0.0;
    }
  }
  // Both outcomes occur, and most passing triples are force-closed (Li, Liu and Cai: all of
  // them with the exact cone; the 16-edge polytope loses those with the thinnest margins).
  EXPECT_GT(rejected, trials / 10);
  EXPECT_GT(passed, trials / 30);
  EXPECT_GT(passed_closed, 0.9 * passed);
}

TEST(SpatialClosure, LiftBoundIsTheConesHighestReach) {
  const V3 up = V3::UnitZ();
  EXPECT_NEAR(contact_lift_bound_n(V3::UnitX(), up, kMu, 5.0), 2.5, 1e-12);  // mu f_max
  EXPECT_NEAR(contact_lift_bound_n(up, up, kMu, 5.0), 5.0, 1e-12);           // from below
  EXPECT_EQ(contact_lift_bound_n(-up, up, kMu, 5.0), 0.0);                   // from above
  // Brute force: the most f.up over the cone's rim directions n + mu t, |t| = 1, at n = f_max.
  std::mt19937 rng(1);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < 200; ++k) {
    const V3 n = V3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const V3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    double best = 0.0;
    for (int a = 0; a < 4000; ++a) {
      const double th = 2.0 * std::numbers::pi * a / 4000;
      best = std::max(best, 5.0 * (n + kMu * (std::cos(th) * t1 + std::sin(th) * t2)).dot(up));
    }
    // The rim is sampled every 1.6e-3 rad: the maximum is missed by at most
    // f_max mu (dth)^2 / 2 = 3.1e-6 N.
    EXPECT_NEAR(contact_lift_bound_n(n, up, kMu, 5.0), best, 1e-5);
  }
}

}  // namespace
}  // namespace graspkit::mechanics
