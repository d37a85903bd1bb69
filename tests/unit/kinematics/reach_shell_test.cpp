// kinematics::FingerReachShell (reach_shell.hpp; tests PalmReachShell.*), the spatial palm search's
// test before IK: it must never reject a target the IK stage reaches. Shown on tips placed by
// forward kinematics (the reference hand and a finger with every offset the structure allows),
// against the analytic IK on random targets, and on the palm search's whole grid for
// configs/spatial_auto.yaml and the YCB scans' planned targets; the search with and without it
// gives the same answer and counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

#include "../../support/plugin_defaults.hpp"
#include "../../support/sanitizer.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/kinematics/reach_shell.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {
namespace {

const std::filesystem::path kReachShellRepo = KINEMATICS_REPO_DIR;

const HandModel& reach_shell_hand() {
  static const kinematics::HandLoadResult loaded =
      kinematics::load_hand(kReachShellRepo / "configs" / "hands" / "reference_hand.yaml");
  return loaded.hand;
}

std::shared_ptr<IkSolver> reach_shell_ik() {
  static const PluginLoader loader{LoaderOptions{}};
  return test::make_plugin<IkSolver>(loader, "analytic");
}

// Abduction about a tilted z, then two parallel flexions about -+y: joint 2 off the abduction
// axis (o2 != 0), offsets along the flexion axis (e = 0.004 + 0.003 + 0.002 m) and a tip off
// the link's axis, the kinds of offset the structure allows.
FingerModel reach_shell_offset_finger() {
  FingerModel f;
  f.name = "offset";
  JointModel a;
  a.X_PJ.translation() = Eigen::Vector3d(0.01, 0.02, 0.0);
  a.X_PJ.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  a.axis_J = Eigen::Vector3d::UnitZ();
  a.lower_rad = -0.6;
  a.upper_rad = 0.5;
  JointModel b;
  b.X_PJ.translation() = Eigen::Vector3d(0.015, 0.004, 0.02);
  b.axis_J = Eigen::Vector3d::UnitY();
  b.lower_rad = -0.5;
  b.upper_rad = 1.4;
  JointModel c;
  c.X_PJ.translation() = Eigen::Vector3d(0.0, 0.003, 0.05);
  c.axis_J = -Eigen::Vector3d::UnitY();
  c.lower_rad = -0.3;
  c.upper_rad = 1.8;
  f.joints = {a, b, c};
  f.p_LF = Eigen::Vector3d(0.005, 0.002, 0.04);
  return f;
}

std::vector<double> reach_shell_random_q(const FingerModel& f, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> q;
  for (const JointModel& j : f.joints)
    q.push_back(j.lower_rad + (j.upper_rad - j.lower_rad) * u(rng));
  return q;
}

// The shell's radii are the elbow's extremes: the distance from joint 2's axis point (its
// origin, the flexion plane's pivot) to the tip over joint 3's range, here by forward kinematics
// on 20 001 values of q3 (the extremes of the reference hand's elbow lie inside the range or at
// its ends; the grid is fine enough for 1e-6 m either way).
TEST(PalmReachShell, RadiiAreTheElbowsExtremes) {
  for (const FingerModel& f : {reach_shell_hand().fingers[0], reach_shell_offset_finger()}) {
    const kinematics::FingerReachShell shell(f);
    ASSERT_TRUE(shell.valid()) << f.name;
    double lo = 1e9, hi = 0;
    const JointModel& j3 = f.joints[2];
    for (int k = 0; k <= 20000; ++k) {
      const std::vector<double> q = {0.0, 0.0,
                                     j3.lower_rad + (j3.upper_rad - j3.lower_rad) * k / 20000.0};
      const kinematics::FingerPose pose = kinematics::forward_kinematics(f, q);
      // The distance in the flexion plane: the tip and joint 2 differ by the offset along the
      // flexion axis too (the constant part of e), which the radii leave out.
      const Eigen::Vector3d axis = pose.X_HJ[1].linear() * f.joints[1].axis_J;
      Eigen::Vector3d d = pose.p_HF - pose.X_HJ[1].translation();
      d -= d.dot(axis) * axis;
      lo = std::min(lo, d.norm());
      hi = std::max(hi, d.norm());
    }
    EXPECT_NEAR(shell.inner_radius_m(), lo, 1e-6) << f.name;
    EXPECT_NEAR(shell.outer_radius_m(), hi, 1e-6) << f.name;
    EXPECT_GT(shell.inner_radius_m(), 0.005) << f.name;  // a real hole: the elbow cannot fold flat
  }
}

// Tips placed by forward kinematics within the limits, moved by less than the tolerance in a
// random direction, are never rejected; and the test rejects something (points 1 m away, and the
// abduction axis' far side when the abduction range is below pi).
TEST(PalmReachShell, NeverRejectsATipWithinTheLimits) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const FingerModel& f : {reach_shell_hand().fingers[1], reach_shell_offset_finger()}) {
    const kinematics::FingerReachShell shell(f);
    ASSERT_TRUE(shell.valid());
    for (const double tol : {0.0, 1e-6, 1e-3, 0.01}) {
      for (int i = 0; i < 20000; ++i) {
        const std::vector<double> q = reach_shell_random_q(f, rng);
        const Eigen::Vector3d tip = kinematics::fingertip_position(f, q);
        const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
        const Eigen::Vector3d t = tip + dir * tol * std::uniform_real_distribution<>(0, 1)(rng);
        ASSERT_TRUE(shell.may_reach(t, tol))
            << f.name << " tol " << tol << " q " << q[0] << " " << q[1] << " " << q[2];
      }
    }
    EXPECT_FALSE(shell.may_reach(f.joints[0].X_PJ.translation() + Eigen::Vector3d(1, 0, 0), 1e-3));
  }
}

// Against the analytic IK (one finger, stop_at_unreachable, as the palm search asks) on random
// targets around the finger: every target it reaches is in the shell, at the IK's own tolerance
// (1e-6 m) and at the search's (1e-3 m); and the shell rejects a good share of those it misses.
TEST(PalmReachShell, NeverRejectsWhatTheIkReaches) {
  const auto ik = reach_shell_ik();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.16, 0.16);
  std::normal_distribution<double> n(0.0, 1e-3);
  for (const FingerModel& f : {reach_shell_hand().fingers[2], reach_shell_offset_finger()}) {
    const kinematics::FingerReachShell shell(f);
    auto one = std::make_shared<HandModel>();
    one->fingers = {f};
    IkRequest request;
    request.hand = one;
    request.stop_at_unreachable = true;
    std::size_t reached = 0, missed = 0, rejected = 0;
    for (int i = 0; i < 40000; ++i) {
      // Half near a tip within the limits (so that many are reached), half anywhere around.
      const Eigen::Vector3d t =
          i % 2 == 0
              ? Eigen::Vector3d(kinematics::fingertip_position(f, reach_shell_random_q(f, rng)) +
                                Eigen::Vector3d(n(rng), n(rng), n(rng)))
              : Eigen::Vector3d(f.joints[0].X_PJ.translation() +
                                Eigen::Vector3d(u(rng), u(rng), u(rng)));
      request.p_HF_targets.assign(1, t);
      const IkResult r = ik->solve(request);
      const bool ok = r.status == StageStatus::kOk && r.reachable.at(0);
      if (ok) {
        ++reached;
        ASSERT_TRUE(shell.may_reach(t, 1e-6)) << f.name << " " << t.transpose();
        ASSERT_TRUE(shell.may_reach(t, 1e-3)) << f.name << " " << t.transpose();
      } else {
        ++missed;
        if (!shell.may_reach(t, 1e-3)) ++rejected;
      }
    }
    std::printf("%s: %zu reached, %zu missed, %zu of them rejected by the shell\n", f.name.c_str(),
                reached, missed, rejected);
    EXPECT_GT(reached, 5000u) << f.name;
    EXPECT_GT(rejected, missed / 2) << f.name;
  }
}

TEST(PalmReachShell, OtherStructuresAreNeverRejected) {
  FingerModel f = reach_shell_offset_finger();
  f.joints[2].axis_J = Eigen::Vector3d::UnitX();  // not parallel to the first flexion
  const kinematics::FingerReachShell shell(f);
  EXPECT_FALSE(shell.valid());
  EXPECT_TRUE(shell.may_reach(Eigen::Vector3d(5, 5, 5), 0.0));
  f.joints.pop_back();
  EXPECT_FALSE(kinematics::FingerReachShell(f).valid());
}

// The palm search's coarse grid (48 directions x 12 rolls x 16 stand-offs of 10 mm, the final
// search's; the selector's 20 mm stand-offs are every other one) on these targets: every
// (finger, target) pair the IK reaches is in the shell at the search's tolerance; returns how
// many pairs the shell rejected, and counts the IK's.
std::size_t reach_shell_grid_audit(const std::vector<Eigen::Vector3d>& targets_O,
                                   std::size_t& ik_reached, std::size_t& ik_missed) {
  const HandModel& hand = reach_shell_hand();
  const auto ik = reach_shell_ik();
  const SpatialPalmOptions o;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& t : targets_O) c += t;
  c /= static_cast<double>(targets_O.size());
  std::vector<kinematics::FingerReachShell> shells;
  std::vector<IkRequest> requests;
  for (const FingerModel& f : hand.fingers) {
    shells.emplace_back(f);
    auto one = std::make_shared<HandModel>();
    one->fingers = {f};
    IkRequest request;
    request.hand = one;
    request.stop_at_unreachable = true;
    requests.push_back(request);
  }
  std::size_t rejected = 0;
  ik_reached = ik_missed = 0;
  for (const Eigen::Vector3d& a : fibonacci_directions(o.directions)) {
    for (int ir = 0; ir < o.rolls; ++ir) {
      for (int is = 0; is < 16; ++is) {
        const double s = o.standoff_min_m + is * o.standoff_step_m;
        const Eigen::Isometry3d X_HO =
            approach_pose(a, 2 * std::numbers::pi * ir / o.rolls, c - s * a).inverse();
        for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
          for (const Eigen::Vector3d& t : targets_O) {
            const Eigen::Vector3d p = X_HO * t;
            requests[f].p_HF_targets.assign(1, p);
            const IkResult r = ik->solve(requests[f]);
            const bool in = shells[f].may_reach(p, o.reach_slack_m);
            if (r.status == StageStatus::kOk && r.reachable.at(0)) {
              ++ik_reached;
              EXPECT_TRUE(in) << "finger " << f << " target " << p.transpose();
            } else {
              ++ik_missed;
            }
            rejected += in ? 0 : 1;
          }
        }
      }
    }
  }
  return rejected;
}

PlanResult reach_shell_plan(const std::vector<std::string>& overrides) {
  const Config config =
      Config::load_file(kReachShellRepo / "configs" / "spatial_auto.yaml", overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

// The search on a plan's targets with and without the shell: the same pose, joint values,
// assignment and every count, with the final search's options and with the selector's
// (stop at the first direction, 8 collision checks a direction, 20 mm stand-offs).
void reach_shell_same_search(const PlanResult& plan, const std::string& label) {
  const auto hand = std::make_shared<const HandModel>(reach_shell_hand());
  const geometry::TriangleMesh mesh{plan.problem.mesh.vertices_O_m, plan.problem.mesh.triangles};
  const kinematics::HandLoadResult loaded =
      kinematics::load_hand(kReachShellRepo / "configs" / "hands" / "reference_hand.yaml");
  const HandCollisionChecker checker(loaded, mesh);
  const auto ik = reach_shell_ik();
  for (const bool selector : {false, true}) {
    SpatialPalmOptions with;
    with.max_collision_checks = selector ? 8 : std::numeric_limits<std::size_t>::max();
    with.stop_at_first = selector;
    with.standoff_step_m = selector ? 0.02 : 0.01;
    SpatialPalmOptions without = with;
    without.reach_shell = false;
    const PalmSearchResult a = search_spatial_palm_pose(
        hand, *ik, checker, plan.fingertip_targets_O, plan.deformation_m, with);
    const PalmSearchResult b = search_spatial_palm_pose(
        hand, *ik, checker, plan.fingertip_targets_O, plan.deformation_m, without);
    const std::string what = label + (selector ? " (selector's options)" : " (final search)");
    EXPECT_EQ(a.found, b.found) << what;
    EXPECT_TRUE(a.X_OH.matrix() == b.X_OH.matrix()) << what;
    EXPECT_EQ(a.ik.q_rad, b.ik.q_rad) << what;
    EXPECT_EQ(a.finger_contact, b.finger_contact) << what;
    EXPECT_EQ(a.joint_margin_rad, b.joint_margin_rad) << what;
    EXPECT_EQ(a.poses, b.poses) << what;
    EXPECT_EQ(a.refined_poses, b.refined_poses) << what;
    EXPECT_EQ(a.out_of_reach, b.out_of_reach) << what;
    EXPECT_EQ(a.ik_failed, b.ik_failed) << what;
    EXPECT_EQ(a.joint_margin, b.joint_margin) << what;
    EXPECT_EQ(a.collision_object, b.collision_object) << what;
    EXPECT_EQ(a.collision_support, b.collision_support) << what;
    EXPECT_EQ(a.not_chosen, b.not_chosen) << what;
    EXPECT_EQ(a.collision_checked, b.collision_checked) << what;
    EXPECT_EQ(a.reachable_poses, b.reachable_poses) << what;
    EXPECT_GT(a.ik_failed, 0u) << what;
  }
}

void reach_shell_check_plan(const PlanResult& r, const std::string& label) {
  ASSERT_TRUE(r.feasible) << label << ": " << r.reason;
  std::size_t reached = 0, missed = 0;
  const std::size_t rejected = reach_shell_grid_audit(r.fingertip_targets_O, reached, missed);
  std::printf("%s: grid pairs %zu reached by IK, %zu not, %zu rejected by the shell\n",
              label.c_str(), reached, missed, rejected);
  EXPECT_GT(reached, 0u) << label;
  EXPECT_GT(rejected, missed / 2) << label;
  reach_shell_same_search(r, label);
}

TEST(PalmReachShell, NeverRejectsWhatTheIkReachesOnTheBoxGrid) {
  reach_shell_check_plan(reach_shell_plan({}), "spatial_auto box");
}

// The YCB scans the search reaches (the drill is too heavy to get there), their planned targets.
TEST(PalmReachShell, NeverRejectsWhatTheIkReachesOnTheScansGrids) {
  const std::filesystem::path dir = kReachShellRepo.parent_path() / "shared" / "objects";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no YCB scans at " << dir << " (../shared/objects)";
  if (test::kSanitized) {
    // Each scan's plan must finish its palm search inside the budget; under ASan the mustard
    // bottle's (~1.3 s CPU at -O2) ran past 30 s of wall time in a full asan run.
    GTEST_SKIP() << "the scans' palm searches can outrun their budget under ASan; the shell and "
                    "the search run under ASan in NeverRejectsWhatTheIkReachesOnTheBoxGrid";
  }
  const std::vector<std::pair<std::string, double>> scans = {{"cracker_box.obj", 0.411},
                                                             {"mustard_bottle.stl", 0.603},
                                                             {"mug.obj", 0.118},
                                                             {"banana.ply", 0.066}};
  for (const auto& [file, mass] : scans) {
    reach_shell_check_plan(
        reach_shell_plan({"object.mesh.file=" + (dir / file).string(),
                          "object.mass=" + std::to_string(mass), "hand.search_time_limit=30"}),
        file);
  }
}

}  // namespace
}  // namespace graspkit
