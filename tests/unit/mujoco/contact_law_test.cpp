// The fitted contact (fingertip_contact.hpp) against the paper's law f = k_e dr^2 (Eq. 1), a free
// fall against the closed form, and MuJoCo errors turned into exceptions.
#include <gtest/gtest.h>

#include <cmath>

#include "fingertip_contact.hpp"
#include "mujoco_errors.hpp"
#include "mujoco_rig.hpp"

namespace graspkit::mujoco_sim {
namespace {

using testing::cube_inputs;
using testing::kKe;
using testing::kRadius;
using testing::point_hand;

// A fingertip pressed dr into a face of a 40 mm cube. Two fingertips press opposite faces by the
// same depth, without gravity: by symmetry the object does not accelerate, which is the state
// the steady-state law describes, and each pair's force is one fingertip's law.
simulation::ContactForce pressed(double depth_m) {
  const double side = 0.04;
  const double x = side / 2 + kRadius - depth_m;
  const double z = side / 2;
  const MujocoWorld world(point_hand({{-x, 0, z}, {x, 0, z}}), Eigen::Isometry3d::Identity(),
                          cube_inputs(2, side, 0.1, Eigen::Vector3d::Zero()), SolverOptions{});
  // Equal to the constraint solver's tolerance (1e-8 relative measured).
  EXPECT_NEAR(world.contacts()[0].normal_n, world.contacts()[1].normal_n, 1e-6);
  EXPECT_NEAR(world.body().v_WBcm.norm(), 0.0, 1e-12);
  return world.contacts()[0];
}

TEST(MujocoContact, NormalForceFollowsKeDrSquaredFrom1p5To4mm) {
  for (const double d : {1.5e-3, 2e-3, 2.5e-3, 3e-3, 3.5e-3, 4e-3}) {
    SCOPED_TRACE("depth " + std::to_string(d));
    const simulation::ContactForce c = pressed(d);
    // MuJoCo's sphere-box depth is exact to its collision tolerance (um).
    EXPECT_NEAR(c.depth_m, d, 1e-6);
    const double law = kKe * d * d;  // Eq. 1: 0.945 N at 1.5 mm, 6.72 N at 4 mm
    std::printf("dr %.1f mm: f %.4f N, k_e dr^2 %.4f N, ratio %.4f\n", d * 1e3, c.normal_n, law,
                c.normal_n / law);
    EXPECT_NEAR(c.normal_n / law, 1.0, 0.05);
    // And the steady-state formula the fit was made with describes what MuJoCo does.
    EXPECT_NEAR(c.normal_n / fitted_force(kKe, d), 1.0, 1e-3);
    // The force pushes the object away from the fingertip at x < 0: along +x.
    EXPECT_GT(c.force_on_object_W.x(), 0.99 * c.normal_n);
  }
}

TEST(MujocoContact, FitIsWithinOnePercentFrom2To4mm) {
  // The fit's own curve, independent of MuJoCo: 225.26 s/A for k_e = 4.2e5, solimp shape.
  for (double d = 2e-3; d <= 4e-3 + 1e-12; d += 1e-4) {
    EXPECT_NEAR(fitted_force(kKe, d) / (kKe * d * d), 1.0, 0.01) << d;
  }
  // Another stiffness scales the force.
  EXPECT_NEAR(fitted_force(2 * kKe, 3e-3), 2 * fitted_force(kKe, 3e-3), 1e-12);
}

TEST(MujocoWorld, FreeFallMatchesSemiImplicitEuler) {
  // Fingertips far away, gravity only: MuJoCo's Euler updates v += g dt, then z += v dt, so
  // after n steps z = -g dt^2 n (n + 1) / 2 and v = -g dt n.
  const double g = 9.81, dt = 1e-3;
  MujocoWorld world(point_hand({{1.0, 1.0, 1.0}}), Eigen::Isometry3d::Identity(),
                    cube_inputs(1, 0.04, 0.1, {0, 0, -g}), SolverOptions{});
  const double z0 = world.X_WO().translation().z();
  const int n = 200;
  for (int i = 0; i < n; ++i) world.step(dt);
  EXPECT_NEAR(world.time(), n * dt, 1e-15);
  EXPECT_NEAR(world.X_WO().translation().z() - z0, -g * dt * dt * n * (n + 1) / 2, 1e-12);
  EXPECT_NEAR(world.body().v_WBcm.z(), -g * dt * n, 1e-12);
  EXPECT_NEAR(world.body().v_WBcm.x(), 0.0, 1e-15);
  EXPECT_EQ(world.contacts()[0].mode, simulation::ContactMode::kNone);
}

TEST(MujocoErrors, AnErrorThrowsInsteadOfExiting) {
  install_mujoco_handlers();
  // MuJoCo's default handler would print "Press Enter to exit" and call exit(1).
  EXPECT_THROW(mju_error("a test error"), MujocoError);
  try {
    mju_error("a test error");
  } catch (const MujocoError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo: a test error");
  }
}

TEST(MujocoErrors, ABadModelIsAnError) {
  // A finger joint with its limits the wrong way round: MuJoCo's compiler refuses it.
  auto hand = std::make_shared<HandModel>(*point_hand({{1.0, 1.0, 1.0}}));
  hand->fingers[0].joints[0].lower_rad = 1.0;
  hand->fingers[0].joints[0].upper_rad = -1.0;
  try {
    const MujocoWorld world(hand, Eigen::Isometry3d::Identity(),
                            cube_inputs(1, 0.04, 0.1, {0, 0, -9.81}), SolverOptions{});
    ADD_FAILURE() << "no error";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("could not compile"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit::mujoco_sim
