// The scene data of graspkit view: hand frames and shapes, a plan's scene, the force scale, the
// run CSV reader and its downsampling, and the page's JSON escaping.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "csv_table.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "hand_geometry.hpp"
#include "page.hpp"
#include "plan_panel.hpp"
#include "plan_scene.hpp"
#include "run_scene.hpp"
#include "view_error.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

kinematics::HandLoadResult reference_hand() {
  return kinematics::load_hand(std::filesystem::path(GRASPKIT_SOURCE_DIR) /
                               "configs/hands/reference_hand.yaml");
}

Eigen::Vector3d apply12(const json& m, const json& p) {
  Eigen::Vector3d out;
  for (int r = 0; r < 3; ++r) {
    out(r) = m[4 * r].get<double>() * p[0].get<double>() +
             m[4 * r + 1].get<double>() * p[1].get<double>() +
             m[4 * r + 2].get<double>() * p[2].get<double>() + m[4 * r + 3].get<double>();
  }
  return out;
}

// A small planar plan document with the keys plan_json writes (docs/cli.md).
json minimal_plan() {
  return json::parse(R"({
    "feasible": true, "reason": "", "method_used": "max_psi", "config": "none.yaml",
    "contacts": {"points": [[0.01, 0.0, 0.02], [-0.01, 0.0, 0.02]],
                 "normals": [[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "labels": ["a", "b"]},
    "forces": {"normal": [2.0, 2.0], "tangential": [0.0, 0.0],
               "vectors": [[-2.0, 0.0, 0.0], [2.0, 0.0, 0.0]]},
    "deformation": [0.0022, 0.0022],
    "fingertip_targets": [[0.0198, 0.0, 0.02], [-0.0198, 0.0, 0.02]],
    "index": null, "joint_targets": null,
    "problem": {"fingertip": {"radius": 0.012, "stiffness": 420000.0},
                "grasp": {"friction": 0.5, "f_max": 5.0, "phi": 0.25, "contact_height": 0.02},
                "object": {"mass": 0.05, "polygon": [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01],
                                                     [-0.01, 0.01]], "height": 0.04}}})");
}

TEST(HandGeometry, FingertipsAtZeroJointsArePerTheDocumentedDimensions) {
  const auto hand = reference_hand();
  const std::vector<double> q(kinematics::joint_count(hand.hand), 0.0);
  const auto frames = hand_frames_O(hand, Eigen::Isometry3d::Identity(), q);
  ASSERT_EQ(frames.size(), 1 + 9u);  // H + 3 fingers x 3 joints
  const json shapes = hand_shapes_json(hand);
  ASSERT_EQ(shapes["tips"].size(), 3u);
  // docs/hand.md: at q = 0 a finger points along z: base on the 45 mm circle at 0/120/240 deg,
  // tip centre at d1 + L1 + L2 = 0.015 + 0.065 + 0.050 = 0.130 m above the palm face.
  for (int f = 0; f < 3; ++f) {
    const json& tip = shapes["tips"][f];
    const Eigen::Vector3d p =
        apply12(frame_json(frames[tip["frame"].get<std::size_t>()]), tip["c"]);
    const double a = f * 2.0 * M_PI / 3.0;
    EXPECT_NEAR(p.x(), 0.045 * std::cos(a), 1e-8) << "finger " << f + 1;  // 1e-8: the 1e-9 rounding
    EXPECT_NEAR(p.y(), 0.045 * std::sin(a), 1e-8) << "finger " << f + 1;
    EXPECT_NEAR(p.z(), 0.130, 1e-8) << "finger " << f + 1;
    EXPECT_DOUBLE_EQ(tip["radius"].get<double>(), 0.012);
  }
}

TEST(HandGeometry, ShapesLeaveOutTheFingertipSpheresAndPutThePalmInFrameZero) {
  const auto hand = reference_hand();
  const json shapes = hand_shapes_json(hand);
  // The URDF has palm + 3 x (knuckle, proximal, distal, tip); the tips are drawn as "tips".
  EXPECT_EQ(hand.collision.size(), 13u);
  ASSERT_EQ(shapes["shapes"].size(), 10u);
  int palms = 0;
  for (const json& s : shapes["shapes"]) {
    EXPECT_NE(s["kind"], "sphere") << s.dump();
    if (s["link"] == "palm") {
      ++palms;
      EXPECT_EQ(s["frame"], 0);  // fixed to H
    } else {
      EXPECT_GT(s["frame"], 0) << s.dump();  // moved by a joint
    }
  }
  EXPECT_EQ(palms, 1);
}

TEST(HandGeometry, RefusesAJointVectorOfTheWrongLength) {
  const auto hand = reference_hand();
  EXPECT_THROW(
      (void)hand_frames_O(hand, Eigen::Isometry3d::Identity(), std::vector<double>(8, 0.0)),
      std::invalid_argument);
}

TEST(PlanScene, ContactsObjectAndFallbackFingertips) {
  PlanSources sources;
  sources.plan = minimal_plan();
  const json scene = plan_scene(sources);
  EXPECT_EQ(scene["model"], "planar");
  EXPECT_EQ(scene["contacts"].size(), 2u);
  EXPECT_EQ(scene["contacts"][1]["label"], "b");
  EXPECT_EQ(scene["object"]["polygon"].size(), 4u);
  EXPECT_TRUE(scene["hand"].is_null());  // no hand: the page draws the tips at the targets
  // Extent 0.02 * sqrt(2) m, largest force 2 N: 0.8 * 0.0283 / 2 = 0.0113 m/N -> 0.01 m/N.
  EXPECT_DOUBLE_EQ(scene["force_scale_m_per_n"].get<double>(), 0.01);
  EXPECT_FALSE(scene["panel"].empty());
}

TEST(PlanScene, PassesTheSpatialKeysThrough) {
  PlanSources sources;
  sources.plan = minimal_plan();
  sources.plan["problem"]["grasp"]["model"] = "spatial";
  sources.plan["forces"]["torsion"] = {0.001, -0.002};
  sources.plan["forces"]["tangent_frames"] = json::parse("[[[0,1,0],[0,0,1]], [[0,1,0],[0,0,1]]]");
  sources.plan["forces"]["tangential"] = json::parse("[[0.1, 0.2], [0.3, 0.4]]");
  const json scene = plan_scene(sources);
  EXPECT_EQ(scene["model"], "spatial");
  EXPECT_DOUBLE_EQ(scene["contacts"][1]["torsion"].get<double>(), -0.002);
  EXPECT_EQ(scene["contacts"][0]["tangents"].size(), 2u);
  EXPECT_EQ(scene["contacts"][1]["ft"], json::parse("[0.3, 0.4]"));
}

// The index panel labels values with the units the plan's index.units declares and titles the
// panel with the primary's; a plan written before index.units shows no unit rather than a guess.
TEST(PlanPanel, IndexSectionUsesTheDeclaredUnits) {
  const auto index_section = [](const json& panel) {
    for (const json& section : panel) {
      if (section["title"].get<std::string>().rfind("Index", 0) == 0) return section;
    }
    return json();
  };
  json plan = minimal_plan();
  plan["index"] = json::parse(R"({"status": "ok", "reason": "", "primary": "kept_fraction",
      "kept_fraction": 0.5, "phi_rad": 0.25, "curves": {},
      "units": {"kept_fraction": "1", "phi_rad": "rad"}, "primary_better": "larger"})");
  json section = index_section(plan_panel(plan));
  ASSERT_FALSE(section.is_null());
  EXPECT_EQ(section["title"], "Index (kept_fraction in 1)");
  EXPECT_EQ(section["rows"][1][0], "kept_fraction [1]");
  EXPECT_EQ(section["rows"][2][0], "phi_rad [rad]");
  EXPECT_EQ(section["rows"].size(), 3u);  // units and primary_better are not rows
  plan["index"].erase("units");
  plan["index"].erase("primary_better");
  section = index_section(plan_panel(plan));
  EXPECT_EQ(section["title"], "Index");
  EXPECT_EQ(section["rows"][1][0], "kept_fraction");
}

TEST(PlanScene, RefusesADocumentThatIsNotAPlan) {
  PlanSources sources;
  sources.plan = json::parse(R"({"name": "something else"})");
  EXPECT_THROW((void)plan_scene(sources), ViewInputError);
}

TEST(ForceScale, LargestRoundValueThatFitsTheObject) {
  struct Case {
    double force, size, expected;
  } cases[] = {
      {2.0, 0.0283, 0.01},  // limit 0.0113
      {1.0, 0.05, 0.02},    // limit 0.04: 5e-2 too long, 2e-2 fits
      {0.1, 0.05, 0.2},     // limit 0.4
      {0.0, 0.05, 0.01},    // no force: the default
      {5.0, 0.0625, 0.01},  // limit exactly 0.01
  };
  for (const Case& c : cases) {
    EXPECT_DOUBLE_EQ(force_scale_m_per_n(c.force, c.size), c.expected) << c.force << " N";
  }
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(VIEW_TEST_DIR) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CsvTable, BadFieldNamesFileLineAndColumn) {
  const auto file = write("bad.csv", "t_s,x_m\n0,1\n0.1,abc\n");
  try {
    (void)read_csv_table(file);
    FAIL() << "no error";
  } catch (const ViewInputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: column 'x_m': not a number: 'abc'"),
              std::string::npos)
        << e.what();
  }
  const auto short_row = write("short.csv", "t_s,x_m\n0\n");
  EXPECT_THROW((void)read_csv_table(short_row), ViewInputError);
}

TEST(RunAnimation, KeepsEveryKthRowAndTheLast) {
  std::string csv =
      "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,hand_lift_m,fn_1_N,ft_1_N,dr_1_m,slip_1_m,"
      "contact_1\n";
  for (int k = 0; k < 10; ++k) csv += std::to_string(0.1 * k) + ",0,0,0,0,0,0,0,1,0,0.001,0,1\n";
  PlanSources sources;
  sources.plan = minimal_plan();
  const json run = run_animation(sources, {write("sim.csv", csv), {}}, 4);
  // 10 rows, at most 4 frames: stride 3 -> rows 0, 3, 6, 9.
  ASSERT_EQ(run["t"].size(), 4u);
  EXPECT_NEAR(run["t"][3].get<double>(), 0.9, 1e-12);
  EXPECT_EQ(run["fn"][0].size(), 1u);
  ASSERT_TRUE(run.contains("tips"));  // no hand model: the tips at their targets
  EXPECT_EQ(run["tips"][0].size(), 2u);
}

TEST(RunAnimation, MissingColumnIsNamed) {
  PlanSources sources;
  sources.plan = minimal_plan();
  try {
    (void)run_animation(sources, {write("nocol.csv", "t_s,x_m\n0,0\n"), {}});
    FAIL() << "no error";
  } catch (const ViewInputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'y_m'"), std::string::npos) << e.what();
  }
}

TEST(Page, JsonCannotCloseItsScriptElement) {
  const std::string text = script_safe_json(json{{"title", "</script><script>alert(1)"}});
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(json::parse(text)["title"], "</script><script>alert(1)");
}

}  // namespace
}  // namespace graspkit::view
