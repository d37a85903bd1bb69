// The mujoco actuator's world (plugins/actuator/mujoco), in one translation unit to keep CI's
// compile time down: the fitted contact (fingertip_contact.hpp) against the paper's law
// f = k_e dr^2 (Eq. 1); a free fall against the closed form; MuJoCo errors turned into
// exceptions; and the paper's grasp (configs/paper_pentagon.yaml, Eq. 16) executed in MuJoCo: it
// converges and holds through a lift, it drops without friction, equal configs give equal CSV
// bytes, and two instances on two threads give the serial result.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>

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

using simulation::testing::paper_plan;
using testing::run_paper_mujoco;
using testing::short_mujoco_options;

MujocoOptions lift_options() {
  MujocoOptions o = short_mujoco_options();
  o.sim.scenario.lift_height_m = 0.05;  // Sec. 6.3's 5 cm
  return o;
}

TEST(MujocoGrasp, PaperGraspConvergesAndHoldsThroughTheLift) {
  const simulation::SimSummary s = run_paper_mujoco(paper_plan(), lift_options()).summary();
  EXPECT_TRUE(s.converged) << s.reason;
  ASSERT_TRUE(s.held.has_value());
  EXPECT_TRUE(*s.held) << s.reason;
  EXPECT_FALSE(s.lost);
  EXPECT_EQ(s.contacts_at_end, 3);
  // The fingertips start at Eq. 16's targets with the object where the plan put it: it moves
  // only by the contacts' settling (the soft normal law gives the same depths as the plan, so
  // ~0.1 mm) and by creep during the 0.4 s hold.
  EXPECT_LT(s.final_position_error_m, 1e-3);
  EXPECT_LT(s.final_rotation_error_rad, 0.02);
  EXPECT_LT(s.lift_error_m, 0.005);
  EXPECT_TRUE(s.reason.empty()) << s.reason;
}

TEST(MujocoGrasp, WithoutFrictionTheObjectDrops) {
  // The paper's fingertips press horizontally: without friction nothing carries the weight.
  MujocoOptions o = lift_options();
  o.sim.friction = 0.0;
  const simulation::SimSummary s = run_paper_mujoco(paper_plan(), o).summary();
  EXPECT_FALSE(s.converged);
  ASSERT_TRUE(s.held.has_value());
  EXPECT_FALSE(*s.held);
  EXPECT_TRUE(s.lost) << s.reason;
}

TEST(MujocoGrasp, SameConfigSameCsvBytes) {
  MujocoOptions o = short_mujoco_options();
  o.sim.initial_offset_m = {0.001, 0.001, 0.0};
  o.sim.initial_rpy_rad = {0.0, 0.0, -0.1};
  const PlanResult plan = paper_plan();
  const std::string a = run_paper_mujoco(plan, o).csv();
  const std::string b = run_paper_mujoco(plan, o).csv();
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
  // The sim actuator's columns.
  EXPECT_EQ(a.substr(0, a.find('\n')),
            "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,hand_lift_m,"
            "fn_1_N,ft_1_N,dr_1_m,slip_1_m,contact_1,fn_2_N,ft_2_N,dr_2_m,slip_2_m,contact_2,"
            "fn_3_N,ft_3_N,dr_3_m,slip_3_m,contact_3");
}

TEST(MujocoGrasp, TwoInstancesOnTwoThreadsGiveTheSerialResult) {
  // Different cases on the two threads, so that a shared state would show.
  const PlanResult plan = paper_plan();
  MujocoOptions a = short_mujoco_options();
  MujocoOptions b = short_mujoco_options();
  b.sim.initial_offset_m = {0.001, 0.001, 0.0};
  b.sim.initial_rpy_rad = {0.0, 0.0, -0.1};
  const std::string serial_a = run_paper_mujoco(plan, a).csv();
  const std::string serial_b = run_paper_mujoco(plan, b).csv();
  ASSERT_NE(serial_a, serial_b);
  std::string threaded_a, threaded_b;
  std::thread ta([&] { threaded_a = run_paper_mujoco(plan, a).csv(); });
  std::thread tb([&] { threaded_b = run_paper_mujoco(plan, b).csv(); });
  ta.join();
  tb.join();
  EXPECT_EQ(threaded_a, serial_a);
  EXPECT_EQ(threaded_b, serial_b);
}

}  // namespace
}  // namespace graspkit::mujoco_sim
