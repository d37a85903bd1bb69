// Spatial plans executed in the `sim` actuator on the object's mesh, through the same host loop
// as `graspkit run` (execute_plan with the config's actuator stage): configs/spatial_auto.yaml's
// rounded box, and the five YCB scans with their masses (skipped by name when the folder is
// absent). The actuator stage starts the fingers open (`start: approach`) with the object standing
// on the table, closes them, holds, and lifts 5 cm.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "../../support/sanitizer.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {
namespace {

struct SpatialRun {
  PlanResult plan;
  ExecutionResult exec;
  double plan_s = 0.0, exec_s = 0.0;
};

double spatial_exec_field(const ExecutionReport& r, const std::string& key) {
  for (const auto& [k, v] : r.fields) {
    if (k == key && std::holds_alternative<double>(v)) return std::get<double>(v);
  }
  ADD_FAILURE() << "no numeric field " << key;
  return 0.0;
}
bool spatial_exec_flag(const ExecutionReport& r, const std::string& key) {
  for (const auto& [k, v] : r.fields) {
    if (k == key && std::holds_alternative<bool>(v)) return std::get<bool>(v);
  }
  ADD_FAILURE() << "no boolean field " << key;
  return false;
}

// Shorter phases than the config's for CI (the grasp settles within ~0.3 s of closing).
SpatialRun run_spatial_auto(std::vector<std::string> overrides) {
  overrides.push_back("execution.duration=0.5");
  overrides.push_back("stages.actuator.with.hold_time=0.5");
  overrides.push_back("stages.actuator.with.lift_hold=0.2");
  overrides.push_back("stages.actuator.with.write_csv=false");
  const Config config =
      Config::load_file(std::string(GRASPKIT_SOURCE_DIR) + "/configs/spatial_auto.yaml", overrides);
  const PluginLoader loader(loader_options(config));
  const Pipeline pipeline(config, loader);
  SpatialRun out;
  auto t0 = std::chrono::steady_clock::now();
  out.plan = pipeline.plan();
  out.plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!out.plan.feasible) return out;
  EXPECT_TRUE(pipeline.actuator()) << "configs/spatial_auto.yaml has no actuator stage";
  if (!pipeline.actuator()) return out;
  t0 = std::chrono::steady_clock::now();
  out.exec =
      execute_plan(out.plan, *pipeline.actuator(), "sim", execution_options(config), {}, "test");
  out.exec_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// max_lift_error_m: 1 mm for the shipped box; the scans' rows take the simulator's own held
// tolerance (5 mm), which the mustard bottle meets with 3.5 mm.
void expect_held_through_the_lift(const SpatialRun& r, double max_lift_error_m = 1e-3) {
  ASSERT_TRUE(r.exec.executed) << r.exec.reason;
  const ExecutionReport& rep = r.exec.report;
  EXPECT_EQ(rep.status, StageStatus::kOk) << rep.reason;
  EXPECT_TRUE(spatial_exec_flag(rep, "held")) << rep.reason;
  EXPECT_FALSE(spatial_exec_flag(rep, "lost"));
  EXPECT_EQ(spatial_exec_field(rep, "contacts_at_end"), 3.0);
  // The object rose with the hand: within max_lift_error_m of its 5 cm path.
  EXPECT_LT(spatial_exec_field(rep, "lift_error_m"), max_lift_error_m);
}

TEST(SpatialExecution, RoundedBoxIsHeldThroughTheLift) {
  const SpatialRun r = run_spatial_auto({});
  ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
  expect_held_through_the_lift(r);
  // A soft-finger plan runs on contacts with torsional friction: every contact carries a moment
  // in the lift, within its limit surface (the closing twists every contact onto it: the friction
  // use reaches 1, docs/simulation.md "Torsion").
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    EXPECT_GT(spatial_exec_field(r.exec.report, "max_torsion_nm_" + k), 1e-3);
    EXPECT_LE(spatial_exec_field(r.exec.report, "max_torsion_use_" + k), 1.0 + 1e-9);
    EXPECT_LE(spatial_exec_field(r.exec.report, "max_friction_use_" + k), 1.0 + 1e-9);
  }
  std::printf("[ spatial  ] rounded box: plan %.2f s, sim %.2f s; %s\n", r.plan_s, r.exec_s,
              r.exec.report.reason.c_str());
}

// The shove (issue 19): closing from open (`approach_posture: open`, the only approach before the
// pre-grasp) the fingers touch one after another, and the first one pushes the light object
// along the table before the grasp closes; from the pre-grasp (the default for spatial grasps)
// they touch together and squeeze it where it stands. On the 50 g rounded box closing over
// 0.5 s (as here), from open: the last finger touches 28 ms after the first, by then the box has
// moved 0.18 mm and turned 4.0 mrad, and it ends 1.7 mm and 0.028 rad from the plan's pose; from
// the pre-grasp: all within one step, 6 um (its weight settling into the table), and it ends
// 8 um and 1.4e-4 rad from the plan's pose.
void expect_closed_together(const SpatialRun& r) {
  const ExecutionReport& rep = r.exec.report;
  EXPECT_TRUE(spatial_exec_flag(rep, "closed")) << rep.reason;
  EXPECT_LT(spatial_exec_field(rep, "touch_spread_s"), 0.005);
  EXPECT_LT(spatial_exec_field(rep, "closing_slide_m"), 1e-4);
  EXPECT_LT(spatial_exec_field(rep, "closing_rotation_rad"), 1e-3);
}

TEST(SpatialExecution, FingersClosingFromOpenPushTheBoxButNotFromThePregrasp) {
  const SpatialRun open = run_spatial_auto({"stages.actuator.with.approach_posture=open"});
  ASSERT_TRUE(open.plan.feasible) << open.plan.reason;
  ASSERT_TRUE(open.exec.executed) << open.exec.reason;
  const ExecutionReport& o = open.exec.report;
  std::printf(
      "[ spatial  ] rounded box from open: spread %.4f s, closing %.3g m %.3g rad, final "
      "%.3g m %.3g rad\n",
      spatial_exec_field(o, "touch_spread_s"), spatial_exec_field(o, "closing_slide_m"),
      spatial_exec_field(o, "closing_rotation_rad"),
      spatial_exec_field(o, "final_position_error_m"),
      spatial_exec_field(o, "final_rotation_error_rad"));
  EXPECT_GT(spatial_exec_field(o, "touch_spread_s"), 0.02);
  EXPECT_GT(spatial_exec_field(o, "closing_rotation_rad"), 3e-3);
  EXPECT_GT(spatial_exec_field(o, "final_position_error_m"), 1e-3);

  const SpatialRun pre = run_spatial_auto({});
  ASSERT_TRUE(pre.exec.executed) << pre.exec.reason;
  const ExecutionReport& p = pre.exec.report;
  expect_held_through_the_lift(pre);
  expect_closed_together(pre);
  EXPECT_LT(spatial_exec_field(p, "final_position_error_m"), 1e-4);
  EXPECT_LT(spatial_exec_field(p, "final_rotation_error_rad"), 1e-3);
}

// What each scan gives today with configs/spatial_auto.yaml (docs/spatial.md, "Execution").
enum class SpatialYcbOutcome {
  kHeld,      // planned, reached without collision, held through the lift
  kSlid,      // planned, reached and closed, but it slid more than 5 mm in the hand in the lift
  kTooHeavy,  // the weight exceeds what the friction cones allow at f_max
};
struct SpatialYcb {
  const char* file;
  double mass_kg;  // the YCB object list
  SpatialYcbOutcome expected;
};
// The cracker box and the mustard bottle are reached since the selector checks two-against-one
// tuples first, away from samples of unreachable ones, and scores further batches while none is
// reachable (docs/spatial.md, "Reaching"): both pinched across their thin sides. The plans are
// soft-finger plans (torsion about the contact normals), and the simulator's contacts carry the
// same torsional friction (docs/simulation.md, "Torsion"): all four light scans are held. On point
// contacts (SimOptions::torsional_friction false, the simulator before) the cracker box slid 14 mm
// down the fingers in the lift and the mug 5.6 mm. The mustard bottle, the heaviest one held, is
// ~3.5 mm below the hand's path at the top of the lift, inside the 5 mm tolerance; the drill is too
// heavy. The mug's closing from the pre-grasp is not shoved (MugIsNotShovedBeforeTheGraspCloses).
const SpatialYcb kSpatialYcb[] = {{"cracker_box.obj", 0.411, SpatialYcbOutcome::kHeld},
                                  {"mustard_bottle.stl", 0.603, SpatialYcbOutcome::kHeld},
                                  {"mug.obj", 0.118, SpatialYcbOutcome::kHeld},
                                  {"banana.ply", 0.066, SpatialYcbOutcome::kHeld},
                                  {"power_drill.stl", 0.895, SpatialYcbOutcome::kTooHeavy}};
void PrintTo(const SpatialYcb& y, std::ostream* os) { *os << y.file << ", " << y.mass_kg << " kg"; }

class SpatialYcbExecution : public ::testing::TestWithParam<SpatialYcb> {};

// What each scan gives: held through the lift, reached and closed but slid out of the hand's 5 mm
// in the lift, or infeasible with the limit named (the weight against what the friction cones
// allow at f_max). The palm budget (30 s; the config's is 10 s) is far above what any scan needs
// (the searches end by themselves, the mustard bottle's after ~2.5 s CPU, up to 9 s wall under a
// load of 10), so the outcome does not depend on the machine's speed.
TEST_P(SpatialYcbExecution, HeldThroughTheLiftOrTheLimitNamed) {
  const std::filesystem::path dir = GRASPKIT_OBJECTS_DIR;
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "object meshes folder not found: " << dir;
  if (test::kSanitized) {
    GTEST_SKIP()
        << "the five 16k-triangle scans' plans take seconds each under ASan; the mesh "
           "contact path is covered there by SpatialExecution.RoundedBoxIsHeldThroughTheLift "
           "and ContactGeometry.MeshTreeGivesTheLoopsAnswerOnAYcbScan";
  }
  const SpatialYcb& o = GetParam();
  const SpatialRun r =
      run_spatial_auto({"object.mesh.file=" + (dir / o.file).string(),
                        "object.mass=" + std::to_string(o.mass_kg), "hand.search_time_limit=30"});
  std::printf("[ ycb exec ] %-18s %.3f kg: %s; plan %.2f s, sim %.2f s%s%s\n", o.file, o.mass_kg,
              !r.plan.feasible                                              ? "infeasible"
              : r.exec.executed && spatial_exec_flag(r.exec.report, "held") ? "held"
                                                                            : "not held",
              r.plan_s, r.exec_s, r.plan.feasible ? "" : ": ", r.plan.reason.c_str());
  if (r.plan.feasible && r.exec.executed) {
    std::printf("[ ycb exec ] %-18s lift error %.3g m, max slip %.3g m\n", o.file,
                spatial_exec_field(r.exec.report, "lift_error_m"),
                spatial_exec_field(r.exec.report, "max_slip_m"));
  }
  switch (o.expected) {
    case SpatialYcbOutcome::kTooHeavy:
      ASSERT_FALSE(r.plan.feasible);
      EXPECT_THAT(r.plan.reason, ::testing::HasSubstr("exceeds"));
      return;
    case SpatialYcbOutcome::kSlid:
      ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
      ASSERT_TRUE(r.plan.collision && r.plan.collision->collision_free);
      ASSERT_TRUE(r.exec.executed) << r.exec.reason;
      EXPECT_TRUE(spatial_exec_flag(r.exec.report, "closed"));
      EXPECT_FALSE(spatial_exec_flag(r.exec.report, "held"));
      EXPECT_FALSE(spatial_exec_flag(r.exec.report, "lost"));
      EXPECT_EQ(spatial_exec_field(r.exec.report, "contacts_at_end"), 3.0);
      EXPECT_GT(spatial_exec_field(r.exec.report, "lift_error_m"), 5e-3);
      EXPECT_THAT(r.exec.report.reason, ::testing::HasSubstr("from where the hand carried it"));
      return;
    case SpatialYcbOutcome::kHeld:
      ASSERT_TRUE(r.plan.feasible) << r.plan.reason;
      ASSERT_TRUE(r.plan.collision && r.plan.collision->collision_free);
      expect_held_through_the_lift(r, 5e-3);
      return;
  }
}

// The mug (118 g), the case of issue 19: from open, finger 2 (inside the cup) touched first and
// shoved the mug ~35 mm along the table before fingers 1 and 3 arrived, and it was lost; from the
// pre-grasp all three touch within a few ms and the mug moves < 0.1 mm before the grasp closes.
TEST(SpatialExecution, MugIsNotShovedBeforeTheGraspCloses) {
  const std::filesystem::path dir = GRASPKIT_OBJECTS_DIR;
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "object meshes folder not found: " << dir;
  if (test::kSanitized) GTEST_SKIP() << "two plans on a 16k-triangle scan (see the scans above)";
  const std::vector<std::string> mug = {"object.mesh.file=" + (dir / "mug.obj").string(),
                                        "object.mass=0.118", "hand.search_time_limit=30"};
  std::vector<std::string> from_open = mug;
  from_open.push_back("stages.actuator.with.approach_posture=open");
  const SpatialRun open = run_spatial_auto(from_open);
  ASSERT_TRUE(open.plan.feasible) << open.plan.reason;
  ASSERT_TRUE(open.exec.executed) << open.exec.reason;
  const ExecutionReport& o = open.exec.report;
  EXPECT_FALSE(spatial_exec_flag(o, "closed"));
  EXPECT_GT(spatial_exec_field(o, "closing_slide_m"), 0.02);
  EXPECT_TRUE(spatial_exec_flag(o, "lost"));

  const SpatialRun pre = run_spatial_auto(mug);
  ASSERT_TRUE(pre.exec.executed) << pre.exec.reason;
  std::printf(
      "[ spatial  ] mug: from open slid %.3g m before closing (%s); from the pre-grasp "
      "%.3g m, spread %.4f s, lift error %.3g m\n",
      spatial_exec_field(o, "closing_slide_m"), o.reason.c_str(),
      spatial_exec_field(pre.exec.report, "closing_slide_m"),
      spatial_exec_field(pre.exec.report, "touch_spread_s"),
      spatial_exec_field(pre.exec.report, "lift_error_m"));
  expect_closed_together(pre);
  // Closed where it stood, and still in all three fingers at the end (the lift itself: the
  // Scans row, held).
  EXPECT_FALSE(spatial_exec_flag(pre.exec.report, "lost"));
  EXPECT_EQ(spatial_exec_field(pre.exec.report, "contacts_at_end"), 3.0);
}

INSTANTIATE_TEST_SUITE_P(Scans, SpatialYcbExecution, ::testing::ValuesIn(kSpatialYcb),
                         [](const ::testing::TestParamInfo<SpatialYcb>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace graspkit
