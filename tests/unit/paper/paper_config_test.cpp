// configs/paper_pentagon.yaml is the paper's Sec. 6 problem: its rebuilt pentagon has the printed
// edge lengths, every printed contact lies on an edge, and planning it gives Eq. (16) (and with
// maximize_psi=false Eq. (15)) to the printed digits that are consistent (docs/paper-reproduction.md).
#include <gtest/gtest.h>

#include <cmath>

#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit {
namespace {

const std::string kConfig = std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml";

PlanResult plan(const std::vector<std::string>& overrides = {}) {
  const Config config = Config::load_file(kConfig, overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

TEST(PaperConfig, PentagonHasThePrintedEdgeLengths) {
  const GraspProblem problem = problem_from_config(Config::load_file(kConfig));
  const auto& v = problem.prism.polygon_O_m;
  ASSERT_EQ(v.size(), 5u);
  auto edge = [&](int i) { return (v[(i + 1) % 5] - v[i]).norm(); };
  // Sec. 6: AB = 0.0450, BC = 0.0160, DE = 0.0220, EA = 0.0420 m (vertices A..E in order).
  EXPECT_NEAR(edge(0), 0.0450, 1e-15);
  EXPECT_NEAR(edge(1), 0.0160, 1e-15);
  EXPECT_NEAR(edge(3), 0.0220, 1e-15);
  EXPECT_NEAR(edge(4), 0.0420, 1e-15);
  EXPECT_DOUBLE_EQ(problem.prism.height_m, 0.100);
  EXPECT_DOUBLE_EQ(problem.object_mass_kg, 0.0481);
}

TEST(PaperConfig, EveryContactLiesOnAnEdgeWithTheEdgeNormal) {
  const Config config = Config::load_file(kConfig);
  const GraspProblem problem = problem_from_config(config);
  const PlanResult result = plan();
  ASSERT_EQ(result.contacts.contacts.size(), 3u);
  const auto& v = problem.prism.polygon_O_m;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector2d p = result.contacts.contacts[i].p_OC.head<2>();
    const Eigen::Vector2d n = result.contacts.contacts[i].n_hat_O.head<2>();
    double best = 1e9;
    std::size_t best_edge = 0;
    double along = -1;
    for (std::size_t e = 0; e < v.size(); ++e) {
      const Eigen::Vector2d a = v[e], b = v[(e + 1) % v.size()];
      const double s = (p - a).dot(b - a) / (b - a).squaredNorm();
      const double d = (p - (a + std::clamp(s, 0.0, 1.0) * (b - a))).norm();
      if (d < best) best = d, best_edge = e, along = s;
    }
    // The vertices were rebuilt so that the printed contacts lie exactly on edges; 1e-12 m is
    // rounding of 17-digit vertex coordinates, far below the 5e-6 m of the printed contacts.
    EXPECT_LT(best, 1e-12) << "contact " << i + 1;
    EXPECT_GT(along, 0.0);
    EXPECT_LT(along, 1.0);
    // The inward normal of a counter-clockwise edge a->b is the edge direction rotated +90 deg.
    const Eigen::Vector2d a = v[best_edge], b = v[(best_edge + 1) % v.size()];
    const Eigen::Vector2d inward = Eigen::Vector2d(-(b - a).y(), (b - a).x()).normalized();
    // The printed n1 has 3 digits: 1e-3 rad of direction error is its rounding.
    EXPECT_GT(inward.dot(n), std::cos(1e-3)) << "contact " << i + 1;
  }
}

TEST(PaperConfig, DefaultPlanIsEq16) {
  const PlanResult result = plan();
  ASSERT_TRUE(result.feasible) << result.reason;
  EXPECT_EQ(result.forces.method_used, "max_psi");
  // Eq. (16) printed: p_r2 = (-0.0223, -0.00130), p_r3 = (0.00172, 0.0279). p_r3 and p_r2.y come
  // out; p_r2.x is -0.02224967 (a rounding tie, see the doc), p_r1 cannot come out.
  EXPECT_NEAR(result.fingertip_targets_O[2].y(), 0.0279, 5e-5);
  EXPECT_NEAR(result.fingertip_targets_O[2].x(), 0.00172, 5e-7);
  EXPECT_NEAR(result.fingertip_targets_O[1].y(), -0.00130, 5e-7);
  EXPECT_NEAR(result.fingertip_targets_O[1].x(), -0.0137 - 0.012 + std::sqrt(5.0 / 4.2e5), 1e-15);
  for (const auto& t : result.fingertip_targets_O) EXPECT_DOUBLE_EQ(t.z(), 0.028);
  // Psi is the closed-form maximum 2 sin(phi) dr_max + 2 (phi - sin phi)(r - p_2.n_2),
  // with p_2.n_2 = -0.0137: = 0.0018406860095823748 m rad.
  const double phi = 0.25, dr_max = std::sqrt(5.0 / 4.2e5);
  ASSERT_TRUE(result.index.has_value());
  EXPECT_NEAR(result.index->scalars.at("psi"),
              2 * std::sin(phi) * dr_max + 2 * (phi - std::sin(phi)) * (0.012 + 0.0137), 1e-15);
}

TEST(PaperConfig, EquilibriumOnlyPlanIsEq15) {
  const PlanResult result = plan({"stages.forces.with.maximize_psi=false"});
  ASSERT_TRUE(result.feasible) << result.reason;
  EXPECT_EQ(result.forces.method_used, "equilibrium");
  // Eq. (15) printed: p_r2 = (-0.0229, -0.00130), p_r3 = (0.00172, 0.0283).
  EXPECT_NEAR(result.fingertip_targets_O[1].x(), -0.0229, 5e-5);
  EXPECT_NEAR(result.fingertip_targets_O[2].y(), 0.0283, 5e-5);
  // Eq. (6): the largest normal force is f_max.
  EXPECT_DOUBLE_EQ(*std::max_element(result.forces.normal_n.begin(), result.forces.normal_n.end()), 5.0);
  EXPECT_LT(result.index->scalars.at("psi"), 0.0018406860095823748);
}

TEST(PaperConfig, NoFallbackWithMuTooSmallIsInfeasibleWithAReason) {
  // docs/paper-reproduction.md Sec. 4.2: at mu = 0.3 the Eq. 14 cone is empty on these contacts.
  const PlanResult result = plan({"grasp.friction=0.3", "stages.forces.with.fallback=none"});
  EXPECT_FALSE(result.feasible);
  EXPECT_NE(result.reason.find("Eq. 14"), std::string::npos) << result.reason;
  const PlanResult fallback = plan({"grasp.friction=0.3"});
  ASSERT_TRUE(fallback.feasible) << fallback.reason;
  EXPECT_EQ(fallback.forces.method_used, "equilibrium (fallback: Eq. 14 infeasible)");
}

}  // namespace
}  // namespace graspkit

namespace graspkit {
namespace {

TEST(PaperConfig, HandReachesTheEq16TargetsWithinItsJointLimits) {
  const PlanResult result = plan();
  ASSERT_TRUE(result.feasible) << result.reason;
  ASSERT_TRUE(result.ik.has_value());
  ASSERT_EQ(result.ik->q_rad.size(), 9u);
  const auto hand = kinematics::load_hand(std::string(GRASPKIT_SOURCE_DIR) +
                                          "/configs/hands/reference_hand.yaml").hand;
  std::size_t k = 0;
  for (std::size_t f = 0; f < 3; ++f) {
    EXPECT_TRUE(result.ik->reachable[f]) << "finger " << f + 1;
    std::vector<double> q;
    for (const JointModel& joint : hand.fingers[f].joints) {
      const double value = result.ik->q_rad[k++];
      EXPECT_GE(value, joint.lower_rad);
      EXPECT_LE(value, joint.upper_rad);
      q.push_back(value);
    }
    // Independent check of the IK: forward kinematics of the joint targets, mapped into the
    // object frame with the configured palm pose, lands on the Eq. 9 fingertip target. 1e-9 m:
    // the analytic IK is exact to rounding.
    const Eigen::Vector3d p_OF = result.X_OH * kinematics::fingertip_position(hand.fingers[f], q);
    EXPECT_LT((p_OF - result.fingertip_targets_O[f]).norm(), 1e-9) << "finger " << f + 1;
  }
}

TEST(PaperConfig, IkWithoutAHandIsAConfigError) {
  const std::string config_text = "stages:\n  contacts: {plugin: fixed, with: {points: [[0.01, 0]], "
                                  "normals: [[-1, 0]]}}\n  forces: {plugin: exact_max_psi}\n"
                                  "  ik: {plugin: analytic}\n";
  try {
    const Config config = Config::load_string(config_text, "ik.yaml", "/tmp");
    const PluginLoader loader(loader_options(config));
    Pipeline pipeline(config, loader);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stages.ik: needs a hand"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit
