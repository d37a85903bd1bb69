// CollisionObject: sphere and capsule against a cube whose answers are computed by hand, in the
// object frame and after moving the object (the frames are what FCL gets wrong most easily).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "graspkit/geometry/collision.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"

// The public headers must not pull in FCL or assimp (pimpl): their include guards are unset.
#if defined(FCL_FCL_H_) || defined(AI_ASSIMP_HPP_INC) || defined(AI_SCENE_H_INC)
#error "a graspkit/geometry header includes FCL or assimp"
#endif

namespace graspkit::geometry {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

constexpr double kA = 0.04;  // cube [0, a]^3, m

TriangleMesh cube() {
  const std::vector<V2> sq = {V2(0, 0), V2(kA, 0), V2(kA, kA), V2(0, kA)};
  return prism_mesh(sq, kA);
}

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.5236, V3::UnitZ()) * Eigen::AngleAxisd(-0.349, V3::UnitX()) *
                Eigen::AngleAxisd(1.1, V3::UnitY()))
                   .toRotationMatrix();
  X.translation() = V3(0.3, -0.2, 0.1);
  return X;
}

// Exact up to the rounding of a few products of centimetre numbers: 1e-15 m. The brief asks for
// 1e-9; the computation is exact, so the tighter bound is the honest one (1e-12 after a pose).
constexpr double kExact = 1e-15;
constexpr double kPosed = 1e-12;

void expect_vec(const V3& got, const V3& want, double tol) {
  EXPECT_NEAR((got - want).norm(), 0.0, tol)
      << "got " << got.transpose() << " want " << want.transpose();
}

TEST(Collision, SphereBesideAFace) {
  const CollisionObject obj(cube());
  ASSERT_TRUE(obj.closed());
  // Centre 5 mm + r beyond the face x = a, at (y, z) = (0.02, 0.013): gap 5 mm.
  const double r = 0.012;
  const V3 c(kA + 0.005 + r, 0.02, 0.013);
  const ShapeDistance d = obj.distance_sphere(c, r);
  ASSERT_TRUE(d.ok);
  EXPECT_FALSE(d.penetrating);
  EXPECT_NEAR(d.distance_m, 0.005, kExact);
  EXPECT_NEAR(d.signed_distance_m, 0.005, kExact);
  expect_vec(d.p_OA, V3(kA, 0.02, 0.013), kExact);
  expect_vec(d.p_OB, V3(kA + 0.005, 0.02, 0.013), kExact);
  expect_vec(d.p_WA, d.p_OA, 0.0);  // identity pose: W = O
  expect_vec(d.n_W, V3::UnitX(), 1e-15);
}

TEST(Collision, SphereBesideACorner) {
  const CollisionObject obj(cube());
  // Offsets (3, 4, 12) mm from the corner (a, a, a): |.| = 13 mm; r = 5 mm -> gap 8 mm.
  const V3 c = V3::Constant(kA) + V3(0.003, 0.004, 0.012);
  const ShapeDistance d = obj.distance_sphere(c, 0.005);
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.distance_m, 0.008, kExact);
  expect_vec(d.p_OA, V3::Constant(kA), kExact);
  expect_vec(d.p_OB, V3::Constant(kA) + (8.0 / 13.0) * V3(0.003, 0.004, 0.012), kExact);
  // The angle-weighted pseudo-normal at a cube corner is (1,1,1)/sqrt3.
  expect_vec(d.n_W, V3::Ones().normalized(), 1e-15);
}

TEST(Collision, SameAnswersAfterMovingAndRotatingTheCube) {
  const Eigen::Isometry3d X_WO = some_pose();
  const double r = 0.012;
  const V3 c_O(kA + 0.005 + r, 0.02, 0.013);
  const V3 c_W = X_WO * c_O;
  // Moved by set_pose: results in W are the O answers mapped by X_WO, and in O unchanged.
  CollisionObject posed(cube());
  posed.set_pose(X_WO);
  const ShapeDistance d = posed.distance_sphere(c_W, r);
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.distance_m, 0.005, kPosed);
  expect_vec(d.p_OA, V3(kA, 0.02, 0.013), kPosed);
  expect_vec(d.p_WA, X_WO * V3(kA, 0.02, 0.013), kPosed);
  expect_vec(d.p_WB, X_WO * V3(kA + 0.005, 0.02, 0.013), kPosed);
  expect_vec(d.n_W, X_WO.linear() * V3::UnitX(), 1e-15);
  // Moved by transforming the vertices instead (pose identity): the same points in W.
  TriangleMesh moved = cube();
  transform_mesh(moved, X_WO);
  const CollisionObject baked(moved);
  const ShapeDistance e = baked.distance_sphere(c_W, r);
  EXPECT_NEAR(e.distance_m, 0.005, kPosed);
  expect_vec(e.p_WA, d.p_WA, kPosed);
  expect_vec(e.p_WB, d.p_WB, kPosed);
}

TEST(Collision, SpherePenetrationIsReported) {
  CollisionObject obj(cube());
  obj.set_pose(some_pose());
  const Eigen::Isometry3d X = some_pose();
  // Crossing the face x = a: centre 5 mm outside, r = 12 mm -> 7 mm deep.
  const ShapeDistance d = obj.distance_sphere(X * V3(kA + 0.005, 0.02, 0.02), 0.012);
  ASSERT_TRUE(d.ok);
  EXPECT_TRUE(d.penetrating);
  EXPECT_EQ(d.distance_m, 0.0);
  EXPECT_NEAR(d.depth_m, 0.007, kPosed);
  EXPECT_NEAR(d.signed_distance_m, -0.007, kPosed);
  // Entirely inside: centre 10 mm from the nearest face x = a, r = 5 mm -> 15 mm deep, even
  // though the sphere does not touch the surface.
  const ShapeDistance e = obj.distance_sphere(X * V3(0.03, 0.02, 0.02), 0.005);
  EXPECT_TRUE(e.penetrating);
  EXPECT_NEAR(e.depth_m, 0.015, kPosed);
  expect_vec(e.p_OA, V3(kA, 0.02, 0.02), kPosed);
  expect_vec(e.p_OB, V3(0.03, 0.02, 0.02), kPosed);  // the centre
  // Just touching (gap 0) is not penetrating. Unit cube, dyadic numbers: the gap is exactly 0.
  const std::vector<V2> unit = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  const ShapeDistance t =
      CollisionObject(prism_mesh(unit, 1.0)).distance_sphere(V3(1.5, 0.5, 0.25), 0.5);
  EXPECT_FALSE(t.penetrating);
  EXPECT_EQ(t.distance_m, 0.0);
}

TEST(Collision, CapsuleBesideAFaceAndThroughTheCube) {
  CollisionObject obj(cube());
  const Eigen::Isometry3d X = some_pose();
  obj.set_pose(X);
  // Axis parallel to the face x = a at 10 mm, radius 4 mm: gap 6 mm; nearest points on the
  // line x = a, z = 0.02 (any y in [0, a]).
  const ShapeDistance d =
      obj.distance_capsule(X * V3(0.05, -0.01, 0.02), X * V3(0.05, 0.05, 0.02), 0.004);
  ASSERT_TRUE(d.ok);
  EXPECT_FALSE(d.penetrating);
  EXPECT_NEAR(d.distance_m, 0.006, kPosed);
  EXPECT_NEAR(d.p_OA.x(), kA, kPosed);
  EXPECT_NEAR(d.p_OA.z(), 0.02, kPosed);
  EXPECT_NEAR((d.p_OB - d.p_OA).norm(), 0.006, kPosed);
  EXPECT_NEAR(d.p_OB.x(), kA + 0.006, kPosed);
  // Skew: axis from (a + 3 mm, -1, 0.02) direction z... a segment whose nearest point to the
  // cube is an endpoint: (a + 0.003, 0.02, 0.02) -> (a + 0.03, 0.02, 0.02), r = 1 mm: gap 2 mm.
  const ShapeDistance e =
      obj.distance_capsule(X * V3(kA + 0.03, 0.02, 0.02), X * V3(kA + 0.003, 0.02, 0.02), 0.001);
  EXPECT_NEAR(e.distance_m, 0.002, kPosed);
  expect_vec(e.p_OA, V3(kA, 0.02, 0.02), kPosed);
  // Through the cube along z: the axis crosses the surface; depth is reported as >= r.
  const ShapeDistance f =
      obj.distance_capsule(X * V3(0.02, 0.02, -0.05), X * V3(0.02, 0.02, 0.05), 0.003);
  EXPECT_TRUE(f.penetrating);
  EXPECT_EQ(f.distance_m, 0.0);
  EXPECT_NEAR(f.depth_m, 0.003, 0.0);
  // Entirely inside: axis (0.01..0.03, 0.02, 0.02), nearest faces x = 0 and x = a at 10 mm,
  // r = 2 mm -> 12 mm deep.
  const ShapeDistance g =
      obj.distance_capsule(X * V3(0.01, 0.02, 0.02), X * V3(0.03, 0.02, 0.02), 0.002);
  EXPECT_TRUE(g.penetrating);
  EXPECT_NEAR(g.depth_m, 0.012, kPosed);
  // A zero-length capsule is a sphere.
  const ShapeDistance h =
      obj.distance_capsule(X * V3(kA + 0.01, 0.02, 0.02), X * V3(kA + 0.01, 0.02, 0.02), 0.004);
  EXPECT_NEAR(h.distance_m, 0.006, kPosed);
}

TEST(Collision, OpenMeshHasNoInside) {
  TriangleMesh m = cube();
  m.triangles.pop_back();  // one side triangle missing: open
  const CollisionObject obj(m);
  EXPECT_FALSE(obj.closed());
  // Centre at the cube's centre, 20 mm from every face, r = 5 mm: apart from the surface.
  const ShapeDistance d = obj.distance_sphere(V3::Constant(0.02), 0.005);
  EXPECT_FALSE(d.penetrating);
  EXPECT_NEAR(d.distance_m, 0.015, kExact);
}

TEST(Collision, InvalidQueries) {
  const CollisionObject obj(cube());
  EXPECT_FALSE(obj.distance_sphere(V3::Zero(), -1.0).ok);
  EXPECT_FALSE(obj.distance_sphere(V3(NAN, 0, 0), 1.0).ok);
  const CollisionObject empty{TriangleMesh{}};
  EXPECT_TRUE(empty.empty());
  EXPECT_FALSE(empty.distance_sphere(V3::Zero(), 0.01).ok);
  EXPECT_FALSE(empty.distance_capsule(V3::Zero(), V3::UnitX(), 0.01).ok);
  // Moving keeps the BVH and the pose; the moved-from object is empty, not a crash.
  CollisionObject a(cube());
  a.set_pose(some_pose());
  CollisionObject b(std::move(a));
  EXPECT_TRUE(a.empty());  // NOLINT(bugprone-use-after-move): the documented state
  EXPECT_FALSE(a.distance_sphere(V3::Zero(), 0.01).ok);
  EXPECT_NEAR(b.distance_sphere(some_pose() * V3(kA + 0.01, 0.02, 0.02), 0.004).distance_m, 0.006,
              kPosed);
}

// Capsule and cylinder share their input checks and the mapping into O (segment_in_O in
// collision.cpp): each bad input is refused by both, and equal end points make the capsule a
// sphere and the cylinder invalid.
TEST(Collision, InvalidCapsuleAndCylinderQueries) {
  CollisionObject obj(cube());
  obj.set_pose(some_pose());
  const V3 a = some_pose() * V3(kA + 0.01, 0.01, 0.02), b = some_pose() * V3(kA + 0.01, 0.03, 0.02);
  const V3 nan(NAN, 0, 0), inf(0, INFINITY, 0);
  for (const double radius : {-1e-3, double(NAN), double(INFINITY)}) {
    EXPECT_FALSE(obj.distance_capsule(a, b, radius).ok) << radius;
    EXPECT_FALSE(obj.distance_cylinder(a, b, radius).ok) << radius;
  }
  for (const V3& bad : {nan, inf}) {
    EXPECT_FALSE(obj.distance_capsule(bad, b, 0.002).ok);
    EXPECT_FALSE(obj.distance_capsule(a, bad, 0.002).ok);
    EXPECT_FALSE(obj.distance_cylinder(bad, b, 0.002).ok);
    EXPECT_FALSE(obj.distance_cylinder(a, bad, 0.002).ok);
  }
  const CollisionObject empty{TriangleMesh{}};
  EXPECT_FALSE(empty.distance_cylinder(V3::Zero(), V3::UnitX(), 0.01).ok);
  // Valid inputs, for contrast: 10 mm from the x = a face, less the radius.
  EXPECT_NEAR(obj.distance_capsule(a, b, 0.002).distance_m, 0.008, kPosed);
  EXPECT_NEAR(obj.distance_cylinder(a, b, 0.002).distance_m, 0.008, 1e-6);  // GJK's tolerance
  const ShapeDistance point = obj.distance_capsule(a, a, 0.002);
  ASSERT_TRUE(point.ok);
  EXPECT_EQ(point.distance_m, obj.distance_sphere(a, 0.002).distance_m);
  EXPECT_FALSE(obj.distance_cylinder(a, a, 0.002).ok);
}

// Accuracy on a fine mesh (the speed is in tests/bench/bench_hand.cpp).
TEST(Collision, DistancesOnATenThousandTriangleCylinder) {
  std::vector<V2> circle;
  for (int i = 0; i < 2500; ++i)
    circle.emplace_back(0.04 * std::cos(2 * M_PI * i / 2500), 0.04 * std::sin(2 * M_PI * i / 2500));
  const CollisionObject obj(prism_mesh(circle, 0.1));
  const int reps = 200;
  double sum = 0.0;
  for (int i = 0; i < reps; ++i) {
    const double a = 0.1 * i;
    const V3 p(0.06 * std::cos(a), 0.06 * std::sin(a), 0.05);
    sum += obj.distance_sphere(p, 0.012).distance_m;
    sum += obj.distance_capsule(p, p + V3(0, 0, 0.02), 0.012).distance_m;
  }
  // Gap 0.06 - 0.04 - 0.012 = 8 mm, plus at most the chord sagitta 0.04 (1 - cos(pi/2500))
  // = 3.2e-8.
  EXPECT_NEAR(sum / (2 * reps), 0.008, 4e-8);
}

// Cylinders go through FCL's GJK: distances to its tolerance, penetration as a flag.
TEST(Collision, CylinderAboveBesideAndInsideTheCube) {
  const CollisionObject obj(cube());
  constexpr double kGjk = 1e-6;
  // A flat disk (r 30 mm, 4 mm thick) 5 mm above the top face: a capsule around it would reach
  // 30 mm further down and "collide".
  const ShapeDistance above =
      obj.distance_cylinder(V3(0.02, 0.02, kA + 0.005), V3(0.02, 0.02, kA + 0.009), 0.03);
  ASSERT_TRUE(above.ok);
  EXPECT_FALSE(above.penetrating);
  EXPECT_NEAR(above.distance_m, 0.005, kGjk);
  EXPECT_NEAR(above.p_OA.z(), kA, kGjk);
  // Lying beside the x = a face, axis along y: the gap is the rim's 3 mm.
  const ShapeDistance beside =
      obj.distance_cylinder(V3(kA + 0.008, 0.01, 0.02), V3(kA + 0.008, 0.03, 0.02), 0.005);
  EXPECT_NEAR(beside.distance_m, 0.003, kGjk);
  // Pointing away from the top edge x = a, z = a at 45 degrees: its end cap faces the edge
  // head on, so the nearest point is the cap's centre, sqrt(2) * 1 cm away (every rim point is
  // sqrt(2 * 0.01^2 + r^2) away).
  const double r = 0.004;
  const V3 end(kA + 0.01, 0.02, kA + 0.01);
  const V3 dir = V3(1, 0, 1).normalized();
  const ShapeDistance tilted = obj.distance_cylinder(end, end + 0.02 * dir, r);
  EXPECT_NEAR(tilted.distance_m, std::sqrt(2.0) * 0.01, kGjk);
  // Through the top face, and wholly inside (touching no triangle): both penetrate.
  EXPECT_TRUE(obj.distance_cylinder(V3(0.02, 0.02, kA - 0.002), V3(0.02, 0.02, kA + 0.01), 0.005)
                  .penetrating);
  const ShapeDistance inside =
      obj.distance_cylinder(V3(0.02, 0.02, 0.015), V3(0.02, 0.02, 0.025), 0.005);
  EXPECT_TRUE(inside.penetrating);
  EXPECT_GT(inside.depth_m, 0.0);
  EXPECT_LT(inside.signed_distance_m, 0.0);
  // The same answers after moving the cube.
  CollisionObject posed(cube());
  posed.set_pose(some_pose());
  EXPECT_NEAR(posed
                  .distance_cylinder(some_pose() * V3(0.02, 0.02, kA + 0.005),
                                     some_pose() * V3(0.02, 0.02, kA + 0.009), 0.03)
                  .distance_m,
              0.005, kGjk);
  EXPECT_FALSE(obj.distance_cylinder(V3::Zero(), V3::Zero(), 0.01).ok);  // no axis
}

}  // namespace
}  // namespace graspkit::geometry
