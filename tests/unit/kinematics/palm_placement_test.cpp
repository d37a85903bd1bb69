// The hand in the world: collision checks of the links against the object, and the automatic
// palm pose (`hand.palm_pose: auto`) on the paper's grasp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../../support/plugin_defaults.hpp"
#include "../../support/temp_dir.hpp"
#include "graspkit/pipeline/hand_collision.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/kinematics/forward.hpp"

namespace graspkit {
namespace {

namespace kin = kinematics;
using ::testing::HasSubstr;

const std::filesystem::path kRepo = KINEMATICS_REPO_DIR;
const std::filesystem::path kPaperConfig = kRepo / "configs" / "paper_pentagon.yaml";
const std::vector<std::string> kAuto = {"hand.palm_pose=auto", "hand.palm_xyz=null",
                                        "hand.palm_rpy=null"};

PlanResult plan(const std::vector<std::string>& overrides) {
  const Config config = Config::load_file(kPaperConfig, overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

std::string config_error(const std::vector<std::string>& overrides) {
  try {
    plan(overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

const kin::HandLoadResult& hand_data() {
  static const auto loaded = kin::load_hand(kRepo / "configs" / "hands" / "reference_hand.yaml");
  return loaded;
}

geometry::TriangleMesh paper_prism(const PlanResult& r) {
  return geometry::prism_mesh(r.problem.prism.polygon_O_m, r.problem.prism.height_m);
}

std::vector<double> finger_q(const HandModel& hand, const std::vector<double>& q, std::size_t i) {
  const auto off = static_cast<std::ptrdiff_t>(kin::joint_offset(hand, i));
  const auto n = static_cast<std::ptrdiff_t>(hand.fingers[i].joints.size());
  return {q.begin() + off, q.begin() + off + n};
}

// The acceptance test: Eq. 16's targets at contact height 28 mm, reached by the
// reference hand from a palm pose the search chose, with no link touching the prism or the table.
TEST(PalmAuto, PaperEq16TargetsAreReachedWithoutCollision) {
  const PlanResult r = plan(kAuto);
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_TRUE(r.palm_search && r.palm_search->found);
  ASSERT_TRUE(r.collision && r.collision->collision_free) << r.collision->reason;
  ASSERT_TRUE(r.ik);
  const HandModel& hand = hand_data().hand;
  // Independent of the search: forward kinematics of the joint targets, placed at the chosen
  // palm pose, lands on each Eq. 16 target (the paper tests check those against Eq. 16).
  ASSERT_EQ(r.fingertip_targets_O.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double> q = finger_q(hand, r.ik->q_rad, i);
    EXPECT_TRUE(kin::within_limits(hand.fingers[i], q)) << "finger " << i;
    const Eigen::Vector3d p_OF = r.X_OH * kin::fingertip_position(hand.fingers[i], q);
    EXPECT_NEAR((p_OF - r.fingertip_targets_O[i]).norm(), 0.0, 1e-9) << "finger " << i;
    EXPECT_NEAR(r.fingertip_targets_O[i].z(), 0.028, 1e-15);
  }
  EXPECT_NEAR(r.palm_search->joint_margin_rad, joint_limit_margin(hand, r.ik->q_rad), 1e-15);
  EXPECT_GT(r.palm_search->joint_margin_rad, 0.1);
  // Palm facing down above the object, higher than the prism's top (0.1 m).
  EXPECT_NEAR((r.X_OH.rotation() * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm(), 0.0,
              1e-12);
  EXPECT_GT(r.X_OH.translation().z(), 0.1);
  EXPECT_GE(r.collision->min_object_clearance_m, 0.0005);  // hand.clearance default
  EXPECT_GT(r.collision->min_table_clearance_m, 0.0);
  // The search's own bookkeeping: every checked pose was reachable, the grid is 72 x 81.
  EXPECT_EQ(r.palm_search->poses, 72u * 81u);
  EXPECT_LE(r.palm_search->collision_checked, r.palm_search->reachable_poses);
}

// The same grasp from the numeric IK plugin finds the same pose (the grid and the objective are
// the same; the joint values agree to the numeric solver's tolerance).
TEST(PalmAuto, AnalyticAndNloptChooseTheSamePose) {
  std::vector<std::string> coarse = kAuto;
  coarse.push_back("hand.search_yaw_step=0.2617993877991494");  // 15 degrees: nlopt is slower
  coarse.push_back("hand.search_height_step=0.01");
  const PlanResult a = plan(coarse);
  coarse.push_back("stages.ik.plugin=nlopt");
  const PlanResult n = plan(coarse);
  ASSERT_TRUE(a.feasible && n.feasible) << a.reason << " / " << n.reason;
  EXPECT_NEAR((a.X_OH.matrix() - n.X_OH.matrix()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.palm_search->joint_margin_rad, n.palm_search->joint_margin_rad, 1e-5);
}

TEST(PalmAuto, ConfigErrorsNameTheKey) {
  EXPECT_THAT(config_error({"hand.palm_pose=auto"}), HasSubstr("hand.palm_xyz: is searched"));
  EXPECT_THAT(config_error({"hand.palm_xyz=null"}), HasSubstr("hand.palm_xyz: missing"));
  EXPECT_THAT(config_error({"hand.palm_pose=sideways"}), HasSubstr("hand.palm_pose"));
  std::vector<std::string> bad = kAuto;
  bad.push_back("hand.search_height=[0.2, 0.1]");
  EXPECT_THAT(config_error(bad), HasSubstr("hand.search_height: needs [lowest, highest]"));
  bad = kAuto;
  bad.push_back("stages.ik=null");
  EXPECT_THAT(config_error(bad), HasSubstr("hand.palm_pose: auto needs an ik stage"));
}

TEST(PalmAuto, UnreachableTargetsAreAResultWithAReason) {
  const PlanResult paper = plan({});
  const HandCollisionChecker checker(hand_data(), paper_prism(paper));
  const PluginLoader loader{LoaderOptions{}};
  const ClassInfo info = loader.load_class("analytic");
  Params params;
  for (const ParamInfo& p : info.params) params.set(p.name, parse_default(p));
  const auto ik = loader.create<IkSolver>("analytic", params);
  // Targets 0.4 m apart: wider than the hand (base circle 45 mm + 130 mm of finger).
  const std::vector<Eigen::Vector3d> far = {{0.2, 0, 0.028}, {-0.2, 0, 0.028}, {0, 0.2, 0.028}};
  const auto hand = std::make_shared<const HandModel>(hand_data().hand);
  const PalmSearchResult r = search_palm_pose(hand, *ik, checker, far, {0.003, 0.003, 0.003});
  EXPECT_FALSE(r.found);
  EXPECT_THAT(r.reason, HasSubstr("no palm pose in the search reaches every target"));
  EXPECT_EQ(r.reachable_poses, 0u);
}

// The reach prefilter (PalmSearchOptions::reach_slack_m) skips only poses that IK would reject:
// with it and without it (slack +inf) the search finds the same pose and joint angles to the
// last bit, and counts the same reachable poses, for both IK plugins, on the paper's targets and
// on seeded random ones; it does skip poses.
TEST(PalmAuto, ReachPrefilterSkipsOnlyPosesIkRejects) {
  const PlanResult paper = plan({});
  ASSERT_TRUE(paper.feasible) << paper.reason;
  const HandCollisionChecker checker(hand_data(), paper_prism(paper));
  const auto hand = std::make_shared<const HandModel>(hand_data().hand);
  const PluginLoader loader{LoaderOptions{}};
  PalmSearchOptions coarse;  // 24 x 21 poses
  coarse.yaw_step_rad = std::numbers::pi / 12;
  coarse.height_step_m = 0.01;
  std::vector<std::vector<Eigen::Vector3d>> target_sets = {paper.fingertip_targets_O};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.06, 0.06), z(0.0, 0.06);
  for (int n = 0; n < 3; ++n) {
    target_sets.push_back(
        {{u(rng), u(rng), z(rng)}, {u(rng), u(rng), z(rng)}, {u(rng), u(rng), z(rng)}});
  }
  for (const char* name : {"analytic", "nlopt"}) {
    const auto ik = test::make_plugin<IkSolver>(loader, name);
    // nlopt: the paper's targets only (each unreachable pose costs it every start).
    const std::size_t sets = std::string(name) == "nlopt" ? 1 : target_sets.size();
    for (std::size_t t = 0; t < sets; ++t) {
      PalmSearchOptions all = coarse;
      all.reach_slack_m = std::numeric_limits<double>::infinity();
      const PalmSearchResult a =
          search_palm_pose(hand, *ik, checker, target_sets[t], paper.deformation_m, coarse);
      const PalmSearchResult b =
          search_palm_pose(hand, *ik, checker, target_sets[t], paper.deformation_m, all);
      const std::string what = std::string(name) + " target set " + std::to_string(t);
      EXPECT_EQ(b.out_of_reach_poses, 0u) << what;
      EXPECT_GT(a.out_of_reach_poses, 0u) << what;
      EXPECT_EQ(a.poses, b.poses) << what;
      EXPECT_EQ(a.reachable_poses, b.reachable_poses) << what;
      EXPECT_EQ(a.found, b.found) << what;
      EXPECT_EQ(a.reason, b.reason) << what;
      EXPECT_EQ(a.collision_checked, b.collision_checked) << what;
      EXPECT_TRUE(a.X_OH.matrix() == b.X_OH.matrix()) << what;
      EXPECT_EQ(a.ik.q_rad, b.ik.q_rad) << what;
      if (t == 0) {
        EXPECT_TRUE(a.found) << what << ": " << a.reason;
      }
    }
  }
}

// The pipeline gives the prefilter at least the IK stage's reach_tolerance as slack: a looser
// IK skips fewer poses.
TEST(PalmAuto, ReachPrefilterSlackFollowsTheIkTolerance) {
  const PlanResult strict = plan(kAuto);
  std::vector<std::string> loose_overrides = kAuto;
  loose_overrides.push_back("stages.ik.with.reach_tolerance=0.02");
  const PlanResult loose = plan(loose_overrides);
  ASSERT_TRUE(strict.palm_search && loose.palm_search);
  EXPECT_GT(strict.palm_search->out_of_reach_poses, 0u);
  EXPECT_LT(loose.palm_search->out_of_reach_poses, strict.palm_search->out_of_reach_poses);
}

// Fingertips overlap the object by dr by design (Eq. 9): shrunk by dr + tip_tolerance they
// clear it by exactly tip_tolerance, since their centres sit r - dr from the contact face.
TEST(HandCollision, FingertipsClearByTheTolerance) {
  const PlanResult r = plan({});
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_TRUE(r.collision);
  int tips = 0;
  for (const ShapeClearance& s : r.collision->shapes) {
    if (!s.fingertip) continue;
    ++tips;
    EXPECT_NEAR(s.object_m, 2e-4, 1e-9) << s.link;
  }
  EXPECT_EQ(tips, 3);
  EXPECT_EQ(r.collision->shapes.size(), 13u);  // palm, 3 x (knuckle, proximal, distal, tip)
}

double palm_clearance(const HandCollisionReport& report) {
  for (const ShapeClearance& s : report.shapes) {
    if (s.link == "palm") return s.object_m;
  }
  ADD_FAILURE() << "no palm shape";
  return 0;
}

// The palm disk (radius 60 mm, 20 mm thick, behind the palm plane) against the prism's top face
// at z = 0.1; the fingers move with the palm and hit the object first, so the palm's own entry
// is what is checked.
TEST(HandCollision, PalmPushedIntoTheObjectIsCaught) {
  const PlanResult r = plan({});
  HandCollisionOptions no_table;  // lowered 40-50 mm, the fingertips would also hit the table
  no_table.support_plane = false;
  const HandCollisionChecker checker(hand_data(), paper_prism(r), no_table);
  Eigen::Isometry3d lowered = r.X_OH;
  lowered.translation().z() = 0.105;  // the disk spans z in [0.105, 0.125]: 5 mm above the top
  EXPECT_NEAR(palm_clearance(checker.check(lowered, r.ik->q_rad, r.deformation_m)), 0.005, 1e-8);
  lowered.translation().z() = 0.095;  // [0.095, 0.115]: through the top face
  const HandCollisionReport hit = checker.check(lowered, r.ik->q_rad, r.deformation_m);
  EXPECT_FALSE(hit.collision_free);
  EXPECT_LT(palm_clearance(hit), 0.0);
  EXPECT_THAT(hit.reason, HasSubstr("penetrates the object"));
  // At the configured pose the palm is 45 mm above the top (0.145 - 0.1), beyond the broad
  // phase's 10 mm: reported as the box-to-box bound, which is exact for a disk over a flat top.
  EXPECT_NEAR(palm_clearance(*r.collision), 0.045, 1e-12);
}

TEST(HandCollision, TheSupportPlaneIsTheTable) {
  // An object far away, so that only the table can be hit: the palm at 5 cm with the fingers
  // stretched down (all joints 0) puts the fingertip centres d1 + L1 + L2 = 15 + 65 + 50 mm below
  // the palm, and the fingertip sphere (r - tip_tolerance = 11.8 mm) reaches further.
  const std::vector<Eigen::Vector2d> square = {{1.0, 1.0}, {1.01, 1.0}, {1.01, 1.01}, {1.0, 1.01}};
  const auto far = geometry::prism_mesh(square, 0.01);
  const Eigen::Isometry3d X_OH = palm_down_pose({0, 0, 0.05}, 0.0);
  const std::vector<double> q(9, 0.0);
  const HandCollisionReport with_table = HandCollisionChecker(hand_data(), far).check(X_OH, q, {});
  EXPECT_FALSE(with_table.collision_free);
  EXPECT_THAT(with_table.reason, HasSubstr("below the support plane z = 0"));
  EXPECT_NEAR(with_table.min_table_clearance_m, 0.05 - 0.015 - 0.065 - 0.050 - 0.0118, 1e-12);
  HandCollisionOptions no_table;
  no_table.support_plane = false;
  EXPECT_TRUE(HandCollisionChecker(hand_data(), far, no_table).check(X_OH, q, {}).collision_free);
  EXPECT_THROW((void)HandCollisionChecker(hand_data(), far).check(X_OH, std::vector<double>(8), {}),
               std::invalid_argument);
}

// stop_at_unreachable gives the same verdict as the full solve, faster, and says where it
// stopped: the first unreachable finger's residual is +inf, the later ones are NaN.
TEST(IkFeasibilityOnly, SameVerdictAsTheFullSolve) {
  const PluginLoader loader{LoaderOptions{}};
  const auto hand = std::make_shared<const HandModel>(hand_data().hand);
  for (const char* name : {"analytic", "nlopt"}) {
    const ClassInfo info = loader.load_class(name);
    Params params;
    for (const ParamInfo& p : info.params) params.set(p.name, parse_default(p));
    const auto ik = loader.create<IkSolver>(name, params);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.12, 0.12), w(0.0, 0.16);
    int stopped = 0;
    for (int n = 0; n < 40; ++n) {
      IkRequest full{
          hand, {{u(rng), u(rng), w(rng)}, {u(rng), u(rng), w(rng)}, {u(rng), u(rng), w(rng)}}, {}};
      IkRequest quick = full;
      quick.stop_at_unreachable = true;
      const IkResult a = ik->solve(full);
      const IkResult b = ik->solve(quick);
      ASSERT_EQ(a.status, b.status) << name << " sample " << n;
      if (b.status == StageStatus::kOk) continue;
      ++stopped;
      const auto first = static_cast<std::size_t>(
          std::find(a.reachable.begin(), a.reachable.end(), false) - a.reachable.begin());
      // analytic skips the distance to the workspace (+inf); nlopt has it from the solve anyway.
      if (std::string(name) == "analytic") {
        EXPECT_TRUE(std::isinf(b.residual_m[first])) << n;
      }
      EXPECT_GT(b.residual_m[first], 1e-6) << name << " sample " << n;
      EXPECT_FALSE(b.reachable[first]);
      for (std::size_t k = first + 1; k < 3; ++k) EXPECT_TRUE(std::isnan(b.residual_m[k]));
    }
    EXPECT_GT(stopped, 5) << name;  // the sample set exercises the early exit
  }
}

// The same grasp on the pentagon given as an STL (object.mesh): the slice at 28 mm is the
// prism's polygon (to float32 rounding), so the plan, the collision check (now on the mesh) and
// the palm search give the same joint targets.
TEST(MeshObject, PaperGraspOnThePentagonStl) {
  const PlanResult prism = plan({});
  test::TempDir dir;
  const std::filesystem::path stl = dir.path() / "pentagon.stl";
  ASSERT_TRUE(geometry::write_stl(paper_prism(prism), stl).ok);
  std::vector<std::string> mesh = {"object.prism=null", "object.mesh={file: " + stl.string() + "}"};
  for (bool automatic : {false, true}) {
    std::vector<std::string> overrides = mesh;
    if (automatic) overrides.insert(overrides.end(), kAuto.begin(), kAuto.end());
    const PlanResult r = plan(overrides);
    const PlanResult& ref = automatic ? plan(kAuto) : prism;
    ASSERT_TRUE(r.feasible) << r.reason;
    EXPECT_FALSE(r.problem.mesh.triangles.empty());
    ASSERT_TRUE(r.collision && r.collision->collision_free);
    ASSERT_EQ(r.ik->q_rad.size(), 9u);
    // float32 vertices move the faces by < 1e-8 m; the joint angles follow within 1e-6 rad.
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(r.ik->q_rad[k], ref.ik->q_rad[k], 1e-6) << k;
    EXPECT_NEAR((r.X_OH.matrix() - ref.X_OH.matrix()).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace graspkit
