// The paper's grasp (configs/paper_pentagon.yaml, Eq. 16) executed in MuJoCo: it converges and
// holds through a lift, it drops without friction, equal configs give equal CSV bytes, and two
// instances on two threads give the serial result.
#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "mujoco_rig.hpp"

namespace graspkit::mujoco_sim {
namespace {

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
