// The closing of `start: approach` on a spatial grasp (docs/simulation.md, "Closing from a
// pre-grasp"): the pre-grasp's gaps, the straight closing path along the normals and the time at
// which each fingertip touches on it, the servo bank following that path within its speed limit,
// and the support's normal dampers on a light object that tilts fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>

#include "graspkit/execution/execution.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/simulation/sim_setup.hpp"

namespace graspkit::simulation {
namespace {

const PlanResult& rounded_box_plan() {
  static const PlanResult plan = [] {
    const Config config =
        Config::load_file(std::string(GRASPKIT_SOURCE_DIR) + "/configs/spatial_auto.yaml");
    const PluginLoader loader(loader_options(config));
    return Pipeline(config, loader).plan();
  }();
  return plan;
}

// Fingertip centre of finger i at the flat joint vector q, in O.
Eigen::Vector3d tip_O(const ActuatorSetup& setup, const std::vector<double>& q, std::size_t i) {
  const FingerModel& f = setup.hand->fingers[i];
  const std::size_t k = kinematics::joint_offset(*setup.hand, i);
  return setup.X_OH *
         kinematics::fingertip_position(f, std::span<const double>(q.data() + k, f.joints.size()));
}

// The sphere's clearance from the object's surface (< 0: pressed in by that much).
double clearance(const ObjectModel& object, const Eigen::Vector3d& p_O, double radius) {
  return -sphere_mesh(*object.mesh_tree, p_O, radius).depth_m;
}

TEST(Closing, PregraspGapsMakeEveryFingertipTouchAtTheSameTime) {
  const PlanResult& plan = rounded_box_plan();
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const ActuatorSetup setup = actuator_setup(plan, {}, "test");
  const SimInputs in = sim_inputs(setup, SimOptions{}, "test");
  const double r = setup.problem.fingertip.radius_m, d = 0.005;
  std::string why;
  const auto pre = pregrasp_posture(setup, in.object, d, &why);
  ASSERT_TRUE(pre) << why;
  const auto path = closing_path(setup, *pre, 2.5e-4, &why);
  ASSERT_TRUE(path) << why;
  EXPECT_EQ(path->front(), *pre);
  EXPECT_EQ(path->back(), setup.q_target_rad);
  const std::size_t fingers = setup.hand->fingers.size();
  // Independently of the code under test: each target's depth dr_i where the simulation sees it,
  // so the pre-grasp gaps must be d dr_i / max dr, and a fingertip moving from gap_i out to dr_i
  // in along a straight line (the flat faces of the box) touches at s = gap_i / (gap_i + dr_i)
  // = k / (k + 1), k = d / max dr, the same for every finger.
  std::vector<double> dr(fingers);
  for (std::size_t i = 0; i < fingers; ++i)
    dr[i] = -clearance(in.object, tip_O(setup, setup.q_target_rad, i), r);
  const double dr_max = *std::max_element(dr.begin(), dr.end());
  ASSERT_GT(dr_max, 1e-3);
  const double k = d / dr_max, s_touch = k / (k + 1);
  for (std::size_t i = 0; i < fingers; ++i) {
    SCOPED_TRACE("finger " + std::to_string(i + 1));
    const Eigen::Vector3d a = tip_O(setup, path->front(), i), b = tip_O(setup, path->back(), i);
    EXPECT_NEAR(clearance(in.object, a, r), d * dr[i] / dr_max, 1e-6);
    // Along the normal: the line from the pre-grasp to the target is the plan's n_hat_i.
    EXPECT_GT((b - a).normalized().dot(setup.contacts.contacts[i].n_hat_O), 1.0 - 1e-9);
    double s_i = -1.0, off_line = 0.0;
    for (std::size_t m = 0; m + 1 < path->size(); ++m) {
      const Eigen::Vector3d p = tip_O(setup, (*path)[m], i), q = tip_O(setup, (*path)[m + 1], i);
      // Where the servos' reference passes between two postures: the joint-space midpoint, whose
      // fingertip bows off the line by ~step^2 / (8 L).
      std::vector<double> q_mid((*path)[m].size());
      for (std::size_t j = 0; j < q_mid.size(); ++j)
        q_mid[j] = 0.5 * ((*path)[m][j] + (*path)[m + 1][j]);
      const Eigen::Vector3d mid = tip_O(setup, q_mid, i) - a, u = (b - a).normalized();
      off_line = std::max(off_line, (mid - mid.dot(u) * u).norm());
      const double c0 = clearance(in.object, p, r), c1 = clearance(in.object, q, r);
      if (s_i < 0 && c0 > 0 && c1 <= 0) {
        const double s0 = static_cast<double>(m) / static_cast<double>(path->size() - 1);
        const double s1 = static_cast<double>(m + 1) / static_cast<double>(path->size() - 1);
        s_i = s0 + (s1 - s0) * c0 / (c0 - c1);
      }
    }
    std::printf(
        "finger %zu: dr %.4f mm, gap %.4f mm, touches at s = %.5f (expected %.5f), "
        "%.2g um off its line\n",
        i + 1, dr[i] * 1e3, d * dr[i] / dr_max * 1e3, s_i, s_touch, off_line * 1e6);
    EXPECT_NEAR(s_i, s_touch, 1e-3);
    EXPECT_LT(off_line, 1e-6);
  }
}

TEST(Closing, ServoBankFollowsThePathWithinItsSpeedLimit) {
  // Two joints along a bent path: (0, 0) -> (0.5, 0) -> (0.5, 0.5), commanded over 0.05 s. At
  // 6 rad/s each 0.5 rad leg takes at least 0.5 / 6 = 83 ms, so the playtime stretches to
  // 167 ms, and the joint that is not moving on a leg stays where it is (a straight
  // interpolation would cut the corner: both joints at 0.25 halfway).
  ServoParams p;
  p.approach_path = std::make_shared<const JointPath>(
      JointPath{{0.0, 0.0}, {0.25, 0.0}, {0.5, 0.0}, {0.5, 0.25}, {0.5, 0.5}});
  ServoBank bank(p, {0.0, 0.0});
  bank.command({0.5, 0.5}, 0.05, 0.0);
  const double dt = 2e-4;
  double t = 0.0, max_rate = 0.0, q1_when_q0_half = -1.0;
  while (bank.moving(t) && t < 1.0) {
    bank.step(t, dt);
    t += dt;
    for (const double v : bank.qdot()) max_rate = std::max(max_rate, std::abs(v));
    if (q1_when_q0_half < 0 && bank.q()[0] >= 0.25) q1_when_q0_half = bank.q()[1];
  }
  EXPECT_LE(max_rate, p.max_speed_rad_s + 1e-9);
  EXPECT_GT(t, 2 * 0.5 / p.max_speed_rad_s);
  EXPECT_NEAR(q1_when_q0_half, 0.0, 1e-12);
  EXPECT_NEAR(bank.q()[0], 0.5, p.goal_tolerance_rad);
  EXPECT_NEAR(bank.q()[1], 0.5, p.goal_tolerance_rad);
  // Any other command interpolates straight, as before.
  ServoBank plain(p, {0.0, 0.0});
  plain.command({0.5, 0.4}, 0.5, 0.0);
  double q1_plain = -1.0;
  for (double tt = 0.0; tt < 1.0 && q1_plain < 0; tt += dt) {
    plain.step(tt, dt);
    if (plain.q()[0] >= 0.25) q1_plain = plain.q()[1];
  }
  EXPECT_NEAR(q1_plain, 0.2, 0.01);
}

TEST(Closing, SupportDampersStayStableUnderALightPlateThatTiltsFast) {
  // A 100 x 20 x 4 mm plate of 10 g lying on the table, no finger near it (the hand 1 m above).
  // Tilting about its long axis it has I_xx = m (w^2 + h^2) / 12 = 3.47e-7 kg m^2 against the
  // four corner dampers at |y| = 10 mm: lambda = 4 c y^2 / I_xx = 2.3e4 1/s at c = 20 N s/m,
  // lambda dt = 4.6 at 2e-4 s, past the explicit step's limit of 2, so uncapped dampers would
  // throw it about in alternate steps. Capped at dead-beat, it settles: it starts 0.1 mm high
  // and tilted 0.01 rad about x, and after 0.3 s it rests.
  const PlanResult& plan = rounded_box_plan();
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const double L = 0.1, w = 0.02, h = 0.004, m = 0.01;
  const double I_xx = m * (w * w + h * h) / 12, lambda_dt = 4 * 20.0 * 0.01 * 0.01 / I_xx * 2e-4;
  ASSERT_GT(lambda_dt, 4.0);
  ActuatorSetup setup = actuator_setup(plan, {}, "test");
  setup.problem.mesh = {};
  setup.problem.prism.polygon_O_m = {
      {-L / 2, -w / 2}, {L / 2, -w / 2}, {L / 2, w / 2}, {-L / 2, w / 2}};
  setup.problem.prism.height_m = h;
  setup.X_OH.translation().z() += 1.0;
  SimOptions o;
  o.object_mass_kg = m;
  o.world.support.enabled = true;
  o.initial_offset_m = {0.0, 0.0, 1e-4};
  o.initial_rpy_rad = {0.01, 0.0, 0.0};
  o.scenario.hold_s = 0.3;
  o.scenario.settle_window_s = 0.1;
  GraspSimulation sim = make_grasp_simulation(setup, o);
  sim.command(setup.q_target_rad, 0.0);
  double late_w = 0.0;
  while (sim.busy()) {
    sim.advance(0.01);
    if (sim.world().time() > 0.2) late_w = std::max(late_w, sim.world().body().w_WB.norm());
  }
  const Eigen::Isometry3d X = sim.world().X_WO();
  std::printf(
      "plate: lambda dt %.2f uncapped; after 0.3 s |w| <= %.3g rad/s, z %.3g mm, tilt "
      "%.3g rad\n",
      lambda_dt, late_w, X.translation().z() * 1e3, Eigen::AngleAxisd(X.linear()).angle());
  EXPECT_LT(late_w, 1e-2);
  EXPECT_LT(Eigen::AngleAxisd(X.linear()).angle(), 1e-3);
}

}  // namespace
}  // namespace graspkit::simulation
