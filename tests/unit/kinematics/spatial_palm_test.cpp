// The spatial palm search (palm_spatial.hpp): approach directions over the sphere, roll,
// stand-off and the finger-to-contact assignment, with the reasons poses are dropped; and
// configs/spatial_auto.yaml end to end, on the shipped box and the YCB scans.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>

#include "../../support/plugin_defaults.hpp"
#include "../../support/sanitizer.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kSpatialPalmRepo = KINEMATICS_REPO_DIR;

const kinematics::HandLoadResult& spatial_palm_hand() {
  static const auto loaded =
      kinematics::load_hand(kSpatialPalmRepo / "configs" / "hands" / "reference_hand.yaml");
  return loaded;
}

std::shared_ptr<IkSolver> spatial_palm_ik() {
  static const PluginLoader loader{LoaderOptions{}};
  return test::make_plugin<IkSolver>(loader, "analytic");
}

// A square prism (side 2 * half, z from 0 to height) centred on x = y = 0.
geometry::TriangleMesh spatial_palm_box(double half, double height) {
  const std::vector<Eigen::Vector2d> square = {
      {-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return geometry::prism_mesh(square, height);
}

// As the pipeline's final search: every pose passing IK and the margin may be collision-checked.
constexpr std::size_t kSpatialPalmEveryCheck = std::numeric_limits<std::size_t>::max();
SpatialPalmOptions spatial_palm_every() {
  SpatialPalmOptions o;
  o.max_collision_checks = kSpatialPalmEveryCheck;
  return o;
}

// Every searched pose is counted once: under the first test it failed, as not chosen, or chosen.
std::size_t spatial_palm_count_sum(const PalmSearchResult& r) {
  return r.out_of_reach + r.ik_failed + r.joint_margin + r.distal_inward + r.collision_object +
         r.collision_support + r.not_chosen + (r.found ? 1 : 0);
}

// The fingertip centres of the hand at palm pose X_OH and the same posture q on every finger.
std::vector<Eigen::Vector3d> spatial_palm_tips(const Eigen::Isometry3d& X_OH,
                                               const std::vector<double>& q) {
  std::vector<Eigen::Vector3d> tips;
  for (const FingerModel& f : spatial_palm_hand().hand.fingers)
    tips.push_back(X_OH * kinematics::fingertip_position(f, q));
  return tips;
}

// The selector's distal-link test (SpatialPalmOptions::outward_min_cos) on the column's side
// grasp below: with -0.5 the chosen pose's distal links, recomputed here by forward kinematics
// from its joint values, all leave their fingertips at u . m >= -0.5 (u from the tip centre to
// the distal joint, m the outward normal); with 1 (a link exactly along its contact's outward
// normal, which no grid pose gives) every pose passing IK and the margin is counted as
// distal_inward before FCL and nothing is found.
TEST(SpatialPalm, TheDistalLinkTestSkipsLinksEnteringTheirContactsSurface) {
  const auto hand = std::make_shared<const HandModel>(spatial_palm_hand().hand);
  const HandCollisionChecker checker(spatial_palm_hand(), spatial_palm_box(0.02, 0.30));
  const double r = 0.012, dr = 0.003, z = 0.15;
  const std::vector<Eigen::Vector3d> targets = {
      {0.02 + r - dr, 0.005, z}, {-0.02 - (r - dr), 0.005, z}, {0.0, 0.02 + r - dr, z}};
  const std::vector<Eigen::Vector3d> normals = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}};  // inward
  const std::vector<double> deformation = {dr, dr, dr};
  const auto ik = spatial_palm_ik();

  SpatialPalmOptions o = spatial_palm_every();
  o.stop_at_first = true;  // as the selector's checks
  o.outward_min_cos = -0.5;
  const PalmSearchResult on =
      search_spatial_palm_pose(hand, *ik, checker, targets, deformation, o, nullptr, normals);
  ASSERT_TRUE(on.found) << on.reason;
  EXPECT_GT(on.distal_inward, 0u);
  EXPECT_EQ(spatial_palm_count_sum(on), on.poses + on.refined_poses);
  std::size_t offset = 0;
  for (std::size_t f = 0; f < hand->fingers.size(); ++f) {
    const FingerModel& finger = hand->fingers[f];
    const std::vector<double> q(
        on.ik.q_rad.begin() + static_cast<std::ptrdiff_t>(offset),
        on.ik.q_rad.begin() + static_cast<std::ptrdiff_t>(offset + finger.joints.size()));
    offset += finger.joints.size();
    const kinematics::FingerPose pose = kinematics::forward_kinematics(finger, q);
    const Eigen::Vector3d u_O =
        on.X_OH.linear() * (pose.X_HJ.back().translation() - pose.p_HF).normalized();
    const Eigen::Vector3d m_O = -normals[static_cast<std::size_t>(on.finger_contact[f])];
    EXPECT_GE(u_O.dot(m_O), -0.5) << "finger " << f + 1;
  }

  o.outward_min_cos = 1.0;
  const PalmSearchResult none =
      search_spatial_palm_pose(hand, *ik, checker, targets, deformation, o, nullptr, normals);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.reachable_poses, 0u);  // counted after the distal-link test
  EXPECT_GT(none.distal_inward, 0u);
  EXPECT_EQ(none.collision_checked, 0u);
  EXPECT_THAT(none.reason, HasSubstr("distal link into its contact's surface"));
  EXPECT_EQ(spatial_palm_count_sum(none), none.poses);

  // Without the normals the test is off, whatever the option says.
  const PalmSearchResult without =
      search_spatial_palm_pose(hand, *ik, checker, targets, deformation, o);
  EXPECT_TRUE(without.found) << without.reason;
  EXPECT_EQ(without.distal_inward, 0u);
}

// Contacts at mid-height of a 40 mm square column 300 mm tall, on three of its sides: from above
// the fingers (~130 mm) cannot get down to 150 mm below the top, so palm-down fails and the
// search finds the grasp from the side.
TEST(SpatialPalm, ContactsOnlyReachableFromTheSideAreFoundFromTheSide) {
  const auto hand = std::make_shared<const HandModel>(spatial_palm_hand().hand);
  const HandCollisionChecker checker(spatial_palm_hand(), spatial_palm_box(0.02, 0.30));
  const double r = 0.012, dr = 0.003, z = 0.15;
  // p_ri = p_i - (r - dr) n_i with n_i into the column.
  const std::vector<Eigen::Vector3d> targets = {
      {0.02 + r - dr, 0.005, z}, {-0.02 - (r - dr), 0.005, z}, {0.0, 0.02 + r - dr, z}};
  const std::vector<double> deformation = {dr, dr, dr};
  const auto ik = spatial_palm_ik();

  SpatialPalmOptions down;  // palm-down only: one direction
  down.max_collision_checks = kSpatialPalmEveryCheck;
  down.directions = 1;
  down.rolls = 24;
  const PalmSearchResult from_above =
      search_spatial_palm_pose(hand, *ik, checker, targets, deformation, down);
  EXPECT_FALSE(from_above.found);
  EXPECT_THAT(from_above.reason, HasSubstr("no palm pose reaches every contact"));

  const PalmSearchResult any =
      search_spatial_palm_pose(hand, *ik, checker, targets, deformation, spatial_palm_every());
  ASSERT_TRUE(any.found) << any.reason;
  // Not palm-down (within ~25 deg of -z): from the side or below.
  EXPECT_GT(any.approach_O.z(), -0.9) << "approach " << any.approach_O.transpose();
  EXPECT_TRUE(any.collision.collision_free);
  EXPECT_GE(any.joint_margin_rad, SpatialPalmOptions{}.joint_margin_min_rad);
  EXPECT_EQ(spatial_palm_count_sum(any), any.poses + any.refined_poses);
  EXPECT_EQ(any.poses, 48u * 12u * 16u * 6u);
  // Independent of the search: forward kinematics at the chosen pose lands on the targets.
  const HandModel& h = *hand;
  for (std::size_t f = 0; f < 3; ++f) {
    const auto off = static_cast<std::ptrdiff_t>(kinematics::joint_offset(h, f));
    const std::vector<double> q(any.ik.q_rad.begin() + off, any.ik.q_rad.begin() + off + 3);
    const Eigen::Vector3d tip = any.X_OH * kinematics::fingertip_position(h.fingers[f], q);
    const auto c = static_cast<std::size_t>(any.finger_contact[f]);
    EXPECT_LT((tip - targets[c]).norm(), 1e-6) << "finger " << f;
  }
}

// Fingertips spread out (posture [0, -0.5, 0.3]: ~100 mm from the palm axis) at a fixed palm
// pose, the contacts listed starting from finger 2's: contact i for finger i makes each finger
// reach 120 deg round the palm, beyond its reach; the search assigns them back.
TEST(SpatialPalm, TheFingerAssignmentIsSearched) {
  const auto hand = std::make_shared<const HandModel>(spatial_palm_hand().hand);
  // The object far away: only the assignment decides.
  geometry::TriangleMesh far = spatial_palm_box(0.01, 0.02);
  for (Eigen::Vector3d& v : far.vertices_m) v += Eigen::Vector3d(1.0, 1.0, 0.0);
  const HandCollisionChecker checker(spatial_palm_hand(), far);
  const Eigen::Isometry3d X_OH = palm_down_pose({0, 0, 0.25}, 0.0);
  const std::vector<Eigen::Vector3d> tips = spatial_palm_tips(X_OH, {0.0, -0.5, 0.3});
  ASSERT_GT(std::hypot(tips[0].x(), tips[0].y()), 0.08);
  const std::vector<Eigen::Vector3d> targets = {tips[1], tips[2], tips[0]};
  const Eigen::Vector3d c = (tips[0] + tips[1] + tips[2]) / 3;
  SpatialPalmOptions fixed;  // this one pose: palm-down, roll 0, the stand-off it has
  fixed.directions = 1;
  fixed.rolls = 1;
  fixed.standoff_min_m = fixed.standoff_max_m = 0.25 - c.z();
  fixed.refinements = 0;
  fixed.all_assignments = false;
  const auto ik = spatial_palm_ik();
  const PalmSearchResult identity =
      search_spatial_palm_pose(hand, *ik, checker, targets, {0.003, 0.003, 0.003}, fixed);
  EXPECT_FALSE(identity.found);
  EXPECT_EQ(identity.poses, 1u);
  EXPECT_EQ(identity.out_of_reach + identity.ik_failed, 1u);

  fixed.all_assignments = true;
  const PalmSearchResult searched =
      search_spatial_palm_pose(hand, *ik, checker, targets, {0.003, 0.003, 0.003}, fixed);
  ASSERT_TRUE(searched.found) << searched.reason;
  EXPECT_EQ(searched.poses, 6u);
  EXPECT_EQ(searched.finger_contact, (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(spatial_palm_count_sum(searched), 6u);
}

// Fingertip targets 5 mm above the table (palm-down, fixed pose): the fingertips, shrunk by the
// planned deformation, still reach below z = 0, and the pose is dropped as a support collision.
TEST(SpatialPalm, APoseThroughTheTableIsDroppedWithThatReason) {
  const auto hand = std::make_shared<const HandModel>(spatial_palm_hand().hand);
  geometry::TriangleMesh far = spatial_palm_box(0.01, 0.02);
  for (Eigen::Vector3d& v : far.vertices_m) v += Eigen::Vector3d(1.0, 1.0, 0.0);
  const HandCollisionChecker checker(spatial_palm_hand(), far);
  const std::vector<double> q = {0.0, -0.2, 0.9};
  const Eigen::Isometry3d at_origin = palm_down_pose({0, 0, 0}, 0.0);
  const double tip_z = spatial_palm_tips(at_origin, q)[0].z();
  const double height = 0.005 - tip_z;  // puts the fingertip centres at z = 5 mm
  const std::vector<Eigen::Vector3d> targets =
      spatial_palm_tips(palm_down_pose({0, 0, height}, 0.0), q);
  SpatialPalmOptions fixed;
  fixed.directions = 1;
  fixed.rolls = 1;
  fixed.standoff_min_m = fixed.standoff_max_m = height - targets[0].z();
  fixed.refinements = 0;
  fixed.all_assignments = false;
  const PalmSearchResult r = search_spatial_palm_pose(hand, *spatial_palm_ik(), checker, targets,
                                                      {0.003, 0.003, 0.003}, fixed);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.collision_support, 1u);
  EXPECT_EQ(r.collision_object, 0u);
  EXPECT_THAT(r.reason, HasSubstr("1 collide with the support plane"));
  EXPECT_THAT(r.reason, HasSubstr("below the support plane z = 0"));
}

// The search's boolean test (first_hit: support first, then the shapes most often hit, each by
// its enclosing capsule before the exact cylinder query) against the full report (check: every
// shape's exact clearance, in the hand file's order) at seeded random poses around a column on
// the table: the same verdict at every pose, a support hit exactly when some shape's lowest
// point is below z = 0, and all three outcomes among the poses (so the test can fail each way).
TEST(SpatialPalm, FirstHitGivesTheFullChecksVerdict) {
  const kinematics::HandLoadResult& loaded = spatial_palm_hand();
  const HandCollisionChecker checker(loaded, spatial_palm_box(0.02, 0.10));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::size_t free = 0, object = 0, support = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d approach =
        Eigen::Vector3d(unit(rng), unit(rng), unit(rng) - 0.5).normalized();
    const Eigen::Vector3d centre(0.03 * unit(rng), 0.03 * unit(rng), 0.05 + 0.05 * unit(rng));
    const double standoff = 0.09 + 0.06 * unit(rng);
    const Eigen::Isometry3d X_OH =
        approach_pose(approach, std::numbers::pi * unit(rng), centre - standoff * approach);
    std::vector<double> q;
    for (const FingerModel& f : loaded.hand.fingers) {
      for (const JointModel& j : f.joints)
        q.push_back(j.lower_rad + (j.upper_rad - j.lower_rad) * (0.5 + 0.5 * unit(rng)));
    }
    const std::vector<double> dr = {0.002, 0.002, 0.002};
    std::string why;
    const HandHit hit = checker.first_hit(X_OH, q, dr, &why);
    const HandCollisionReport full = checker.check(X_OH, q, dr);
    ASSERT_EQ(hit == HandHit::kNone, full.collision_free) << "pose " << i << ": " << why;
    const bool below = full.min_table_clearance_m < 0.0;
    if (hit == HandHit::kNone) ++free;
    if (hit == HandHit::kObject) {
      ++object;
      EXPECT_FALSE(below) << "pose " << i;
      EXPECT_THAT(why, HasSubstr("the object"));
    }
    if (hit == HandHit::kSupport) {
      ++support;
      EXPECT_TRUE(below) << "pose " << i;
      EXPECT_THAT(why, HasSubstr("below the support plane"));
    }
  }
  EXPECT_GT(free, 0u);
  EXPECT_GT(object, 0u);
  EXPECT_GT(support, 0u);
}

// The palm's lowest point before IK: the reference palm is a disc of radius 60 mm, 20 mm thick
// behind H's origin (reference_hand.urdf). Tilted by theta about x at height h its lowest point
// is h - 0.02 cos(theta) - 0.06 |sin(theta)| (the back face's rim).
TEST(SpatialPalm, PalmTableClearanceIsTheDiscsLowestPoint) {
  const HandCollisionChecker checker(spatial_palm_hand(), spatial_palm_box(0.02, 0.10));
  const double h = 0.05, theta = 0.3;
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  X_OH.translation() = Eigen::Vector3d(0.1, 0.0, h);
  X_OH.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(checker.palm_table_m(X_OH),
              h - 0.02 * std::cos(theta) - 0.06 * std::abs(std::sin(theta)), 1e-12);
}

TEST(SpatialPalm, TheSearchIsDeterministic) {
  const auto hand = std::make_shared<const HandModel>(spatial_palm_hand().hand);
  // The column of the side test: a search with every stage (reach, IK, margin, both
  // collisions, fine passes) at work.
  const HandCollisionChecker checker(spatial_palm_hand(), spatial_palm_box(0.02, 0.30));
  const std::vector<Eigen::Vector3d> targets = {
      {0.029, 0.005, 0.15}, {-0.029, 0.005, 0.15}, {0.0, 0.029, 0.15}};
  const auto ik = spatial_palm_ik();
  const PalmSearchResult a = search_spatial_palm_pose(hand, *ik, checker, targets,
                                                      {0.003, 0.003, 0.003}, spatial_palm_every());
  const PalmSearchResult b = search_spatial_palm_pose(hand, *ik, checker, targets,
                                                      {0.003, 0.003, 0.003}, spatial_palm_every());
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_TRUE(a.X_OH.matrix() == b.X_OH.matrix());
  EXPECT_EQ(a.ik.q_rad, b.ik.q_rad);
  EXPECT_EQ(a.finger_contact, b.finger_contact);
  EXPECT_EQ(a.ik_failed, b.ik_failed);
  EXPECT_EQ(a.collision_object, b.collision_object);
  EXPECT_EQ(a.not_chosen, b.not_chosen);
}

TEST(SpatialPalm, FibonacciDirectionsAreUnitAndStartPalmDown) {
  const std::vector<Eigen::Vector3d> d = fibonacci_directions(48);
  ASSERT_EQ(d.size(), 48u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    sum += v;
  }
  EXPECT_LT(d.front().z(), -0.95);
  EXPECT_LT(sum.norm() / 48, 0.05);  // spread over the sphere
  EXPECT_EQ(finger_permutations(3).size(), 6u);
  // Palm-down with roll = yaw is palm_down_pose.
  // Palm-down, a roll about the approach (-z) is minus the yaw about +z.
  const Eigen::Isometry3d a = approach_pose(-Eigen::Vector3d::UnitZ(), 0.7, {0.01, 0.02, 0.2});
  EXPECT_LT((a.matrix() - palm_down_pose({0.01, 0.02, 0.2}, -0.7).matrix()).norm(), 1e-12);
}

PlanResult spatial_auto_plan(const std::vector<std::string>& overrides) {
  const Config config =
      Config::load_file(kSpatialPalmRepo / "configs" / "spatial_auto.yaml", overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

// configs/spatial_auto.yaml: chosen, reached and planned; contact i is for finger i in the plan.
TEST(SpatialPalm, SpatialAutoConfigPlansEndToEnd) {
  const PlanResult r = spatial_auto_plan({});
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_TRUE(r.palm_search && r.palm_search->spatial && r.palm_search->found);
  ASSERT_TRUE(r.collision && r.collision->collision_free);
  EXPECT_GE(r.collision->min_object_clearance_m, 0.0005);
  EXPECT_GE(r.collision->min_table_clearance_m, 0.0);
  const HandModel& h = *r.hand;
  for (std::size_t f = 0; f < 3; ++f) {
    const auto off = static_cast<std::ptrdiff_t>(kinematics::joint_offset(h, f));
    const std::vector<double> q(r.ik->q_rad.begin() + off, r.ik->q_rad.begin() + off + 3);
    const Eigen::Vector3d tip = r.X_OH * kinematics::fingertip_position(h.fingers[f], q);
    EXPECT_LT((tip - r.fingertip_targets_O[f]).norm(), 1e-6) << "finger " << f;
  }
}

// The YCB scans with their masses (issue 19): reached without collision (the cracker box, the
// mustard bottle, the mug, the banana), or infeasible with the limit named (the drill: its
// weight). The palm budget is 30 s here, not the config's 10 s: the mustard bottle's ~100 checks
// take ~2 s CPU but 10 s of wall time were exceeded once under a load average of ~10 (two test
// jobs and other builds on two cores); far above what any scan needs, so the outcome does not
// depend on the machine's load. Printed for docs/spatial.md.
TEST(SpatialPalm, YcbScans) {
  const std::filesystem::path dir = kSpatialPalmRepo.parent_path() / "shared" / "objects";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no YCB scans at " << dir << " (../shared/objects)";
  if (test::kSanitized) {
    // The outcomes need the searches to end by themselves inside the budget, which takes up to
    // ~2 s CPU a scan at -O2 (the mustard bottle, ~100 palm checks) but can exceed it under ASan
    // on a loaded machine (seen in a full asan run: the mustard bottle cut off by the clock).
    GTEST_SKIP() << "the five scans' palm searches can outrun the 10 s budget under ASan; the "
                    "search code runs under ASan in SpatialPalm.SpatialAutoConfigPlansEndToEnd "
                    "and SpatialPalm.FirstHitGivesTheFullChecksVerdict";
  }
  struct Scan {
    std::string file;
    double mass;
    const char* limit;  // nullptr: reached
  };
  const std::vector<Scan> objects = {
      // Reached since the selector steers its checks to two-against-one tuples away from samples
      // of unreachable ones and scores further batches while none is reachable (before: none of
      // the first 200 scored tuples was reachable).
      {"cracker_box.obj", 0.411, nullptr},
      {"mustard_bottle.stl", 0.603, nullptr},
      {"mug.obj", 0.118, nullptr},
      {"banana.ply", 0.066, nullptr},
      {"power_drill.stl", 0.895, "exceeds the largest load"}};
  for (const auto& [file, mass, limit] : objects) {
    const auto start = std::chrono::steady_clock::now();
    const PlanResult r =
        spatial_auto_plan({"object.mesh.file=" + (dir / file).string(),
                           "object.mass=" + std::to_string(mass), "hand.search_time_limit=30"});
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The selector's span test took the hand's reach-sphere bounds from the pipeline (0.340 m
    // between two tips, 0.176 m ball: 45 sqrt(3) + 2 x 131 mm and 45 + 131 mm) and, loose as
    // they are, dropped no tuple of any scan (docs/spatial.md, "Contact selection on surfaces").
    const auto contacts = std::find_if(r.stages.begin(), r.stages.end(),
                                       [](const StageInfo& st) { return st.stage == "contacts"; });
    ASSERT_NE(contacts, r.stages.end());
    EXPECT_NEAR(contacts->params.get_double("hand_span"), 0.045 * std::sqrt(3.0) + 0.262, 1e-9);
    EXPECT_NEAR(contacts->params.get_double("hand_reach"), 0.045 + 0.131, 1e-9);
    for (const auto& [reason, n] : r.selection.dropped) {
      EXPECT_NE(reason.rfind("span: ", 0), 0u) << file << ": " << reason << ": " << n;
    }
    if (!limit) {
      ASSERT_TRUE(r.feasible) << file << ": " << r.reason;
      ASSERT_TRUE(r.collision && r.collision->collision_free) << file;
      const PalmSearchResult& p = *r.palm_search;
      EXPECT_FALSE(p.time_limited) << file;
      std::printf(
          "%s: reached in %.2f s, approach (%.2f, %.2f, %.2f), object %.2f mm, table "
          "%.2f mm, joint margin %.3f rad\n",
          file.c_str(), s, p.approach_O.x(), p.approach_O.y(), p.approach_O.z(),
          r.collision->min_object_clearance_m * 1e3, r.collision->min_table_clearance_m * 1e3,
          p.joint_margin_rad);
    } else {
      EXPECT_FALSE(r.feasible) << file;
      EXPECT_THAT(r.reason, HasSubstr(limit)) << file;
      EXPECT_THAT(r.reason, ::testing::Not(HasSubstr("time limit"))) << file;
      std::printf("%s: infeasible in %.2f s: %s\n", file.c_str(), s, r.reason.c_str());
    }
  }
}

}  // namespace
}  // namespace graspkit
