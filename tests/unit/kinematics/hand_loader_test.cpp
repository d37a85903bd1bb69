// load_hand on the reference hand (configs/hands/reference_hand.yaml, docs/hand.md) and on
// broken copies of it: every error names the file and the key, link or joint.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit::kinematics {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kHandDir = fs::path(KINEMATICS_REPO_DIR) / "configs" / "hands";
const fs::path kHandYaml = kHandDir / "reference_hand.yaml";

// Documented dimensions (docs/hand.md), m and rad.
constexpr double kBaseRadius = 0.045;
constexpr double kKnuckle = 0.015;
constexpr double kProximal = 0.065;
constexpr double kDistal = 0.050;
// Exactly as written in the URDF: numbers parsed from text, so compare to 1e-12.
constexpr double kTol = 1e-12;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture text not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(ReferenceHand, HasThreeFingersOfThreeRevoluteJoints) {
  const HandLoadResult r = load_hand(kHandYaml);
  EXPECT_EQ(r.hand.name, "reference_hand");
  EXPECT_EQ(r.palm_link, "palm");
  ASSERT_EQ(r.hand.fingers.size(), 3u);
  ASSERT_EQ(r.hand.q_preferred_rad.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const FingerModel& f = r.hand.fingers[i];
    const std::string p = "f" + std::to_string(i + 1);
    EXPECT_EQ(f.name, p);
    ASSERT_EQ(f.joints.size(), 3u) << p;
    EXPECT_EQ(f.joints[0].name, p + "_abduction");
    EXPECT_EQ(f.joints[1].name, p + "_flexion1");
    EXPECT_EQ(f.joints[2].name, p + "_flexion2");
    // Limits.
    EXPECT_NEAR(f.joints[0].lower_rad, -0.785398, kTol);
    EXPECT_NEAR(f.joints[0].upper_rad, 0.785398, kTol);
    EXPECT_NEAR(f.joints[1].lower_rad, -0.610865, kTol);
    EXPECT_NEAR(f.joints[1].upper_rad, 1.570796, kTol);
    EXPECT_NEAR(f.joints[2].lower_rad, -0.349066, kTol);
    EXPECT_NEAR(f.joints[2].upper_rad, 1.919862, kTol);
    // Axes: abduction about the palm normal, flexions about -y.
    EXPECT_TRUE(f.joints[0].axis_J.isApprox(Eigen::Vector3d::UnitZ(), kTol)) << p;
    EXPECT_TRUE(f.joints[1].axis_J.isApprox(-Eigen::Vector3d::UnitY(), kTol)) << p;
    EXPECT_TRUE(f.joints[2].axis_J.isApprox(-Eigen::Vector3d::UnitY(), kTol)) << p;
    // The base on the palm circle, x radial (the fixed palm->base joint composed in).
    const double theta = i * 2 * std::numbers::pi / 3;
    const Eigen::Vector3d base(kBaseRadius * std::cos(theta), kBaseRadius * std::sin(theta), 0);
    // 1e-9: the URDF writes the base position and yaw to 9 and 12 digits.
    EXPECT_LT((f.joints[0].X_PJ.translation() - base).norm(), 1e-9) << p;
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((f.joints[0].X_PJ.linear() - Rz).norm(), 1e-9) << p;
    EXPECT_LT((f.joints[1].X_PJ.translation() - Eigen::Vector3d(0, 0, kKnuckle)).norm(), kTol);
    EXPECT_LT((f.joints[2].X_PJ.translation() - Eigen::Vector3d(0, 0, kProximal)).norm(), kTol);
    EXPECT_TRUE(f.joints[1].X_PJ.linear().isIdentity(kTol));
    // The fixed tip joint is composed into p_LF.
    EXPECT_LT((f.p_LF - Eigen::Vector3d(0, 0, kDistal)).norm(), kTol) << p;
    EXPECT_DOUBLE_EQ(f.tip_radius_m, 0.012);
    EXPECT_DOUBLE_EQ(f.tip_stiffness_n_per_m2, 4.2e5);
    EXPECT_THAT(r.hand.q_preferred_rad[i], ::testing::ElementsAre(0.0, -0.2, 0.9));
    EXPECT_THAT(r.joint_child_links[i],
                ::testing::ElementsAre(p + "_knuckle_link", p + "_proximal_link",
                                       p + "_distal_link"));
  }
}

TEST(ReferenceHand, ServoData) {
  const HandLoadResult r = load_hand(kHandYaml);
  EXPECT_EQ(r.servo_model.model, "DRS-0201");
  EXPECT_NEAR(r.servo_model.counts_per_rad, 180 / (std::numbers::pi * 0.325), 1e-4);
  EXPECT_EQ(r.servo_model.center_count, 512);
  ASSERT_EQ(r.servos.size(), 3u);
  int expected_id = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(r.servos[i].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const ServoConfig& s = r.servos[i][k];
      EXPECT_EQ(s.id, expected_id++);
      EXPECT_EQ(s.joint, r.hand.fingers[i].joints[k].name);
      EXPECT_EQ(s.offset_rad, 0.0);
      EXPECT_EQ(s.direction, k == 2 ? -1 : 1);
      EXPECT_DOUBLE_EQ(s.lower_rad, r.hand.fingers[i].joints[k].lower_rad);
      EXPECT_DOUBLE_EQ(s.upper_rad, r.hand.fingers[i].joints[k].upper_rad);
      // The limits fit the DRS-0201's count range around the centre.
      EXPECT_GE(r.servo_model.center_count + s.lower_rad * r.servo_model.counts_per_rad,
                r.servo_model.min_count);
      EXPECT_LE(r.servo_model.center_count + s.upper_rad * r.servo_model.counts_per_rad,
                r.servo_model.max_count);
    }
  }
}

TEST(ReferenceHand, CollisionShapes) {
  const HandLoadResult r = load_hand(kHandYaml);
  EXPECT_TRUE(r.warnings.empty());
  // Palm cylinder + per finger knuckle, proximal, distal cylinders and the tip sphere.
  ASSERT_EQ(r.collision.size(), 1u + 3u * 4u);
  int tips = 0;
  for (const CollisionShape& s : r.collision) {
    if (s.link == "palm") {
      EXPECT_EQ(s.finger, -1);
      EXPECT_EQ(s.kind, CollisionShape::Kind::kCylinder);
      EXPECT_NEAR(s.radius_m, 0.06, kTol);
      EXPECT_LT((s.a_J - Eigen::Vector3d(0, 0, -0.02)).norm(), kTol);
      EXPECT_LT((s.b_J - Eigen::Vector3d(0, 0, 0)).norm(), kTol);
    } else if (s.link.ends_with("_tip_link")) {
      ++tips;
      EXPECT_EQ(s.kind, CollisionShape::Kind::kSphere);
      EXPECT_DOUBLE_EQ(s.radius_m, 0.012);
      EXPECT_EQ(s.joint, 2);  // moved by flexion2, through the fixed tip joint
      EXPECT_LT((s.a_J - Eigen::Vector3d(0, 0, kDistal)).norm(), kTol);
      EXPECT_LT((s.a_L - Eigen::Vector3d::Zero()).norm(), kTol);
    } else if (s.link.ends_with("_proximal_link")) {
      EXPECT_EQ(s.kind, CollisionShape::Kind::kCylinder);
      EXPECT_EQ(s.joint, 1);
      EXPECT_LT((s.a_J - Eigen::Vector3d(0, 0, 0)).norm(), kTol);
      EXPECT_LT((s.b_J - Eigen::Vector3d(0, 0, kProximal)).norm(), kTol);
      EXPECT_DOUBLE_EQ(s.radius_m, 0.008);
    }
    if (s.link != "palm") {
      EXPECT_EQ(s.link.substr(0, 2), "f" + std::to_string(s.finger + 1)) << s.link;
    }
  }
  EXPECT_EQ(tips, 3);
}

// Broken copies of the reference hand in a fresh folder.
class BrokenHand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("graspkit_hand_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    urdf_ = read(kHandDir / "reference_hand.urdf");
    yaml_ = read(kHandYaml);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes both and returns load_hand's message ("" if it did not throw).
  std::string load_error() {
    write(dir_ / "reference_hand.urdf", urdf_);
    write(dir_ / "hand.yaml", yaml_);
    try {
      (void)load_hand(dir_ / "hand.yaml");
    } catch (const HandLoadError& e) {
      return e.what();
    }
    return "";
  }
  std::string yaml_file() const { return (dir_ / "hand.yaml").string(); }
  std::string urdf_file() const { return (dir_ / "reference_hand.urdf").string(); }

  fs::path dir_;
  std::string urdf_, yaml_;
};

TEST_F(BrokenHand, CopyLoads) { EXPECT_EQ(load_error(), ""); }

TEST_F(BrokenHand, MissingYamlFile) {
  try {
    (void)load_hand(dir_ / "nowhere.yaml");
    FAIL() << "no exception";
  } catch (const HandLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nowhere.yaml"));
  }
}

TEST_F(BrokenHand, MissingUrdfFile) {
  yaml_ = replace(yaml_, "urdf: reference_hand.urdf", "urdf: missing_hand.urdf");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr((dir_ / "missing_hand.urdf").string()));
  EXPECT_THAT(msg, HasSubstr("cannot open"));
  EXPECT_THAT(msg, HasSubstr(yaml_file()));
}

TEST_F(BrokenHand, BadXml) {
  urdf_ = replace(urdf_, "</robot>", "");  // unterminated root element
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(urdf_file()));
  EXPECT_THAT(msg, HasSubstr("not a valid URDF"));
  // urdfdom's own reason, captured from console_bridge (not printed to stderr).
  EXPECT_THAT(msg, ::testing::Not(HasSubstr("gave no reason")));
}

TEST_F(BrokenHand, BadUrdfJointParent) {
  urdf_ = replace(urdf_, "<parent link=\"f2_base_link\"/>", "<parent link=\"f2_nothing\"/>");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(urdf_file()));
  EXPECT_THAT(msg, HasSubstr("f2_nothing"));
}

TEST_F(BrokenHand, ChainNamesMissingLink) {
  yaml_ = replace(yaml_, "tip_link: f2_tip_link", "tip_link: f2_tip_lnk");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(urdf_file()));
  EXPECT_THAT(msg, HasSubstr("no link 'f2_tip_lnk'"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'f2_tip_link'"));
  EXPECT_THAT(msg, HasSubstr("fingers[1].tip_link"));
  EXPECT_THAT(msg, HasSubstr(yaml_file()));
}

TEST_F(BrokenHand, PrismaticJointInChain) {
  urdf_ = replace(urdf_, "<joint name=\"f1_flexion2\" type=\"revolute\">",
                  "<joint name=\"f1_flexion2\" type=\"prismatic\">");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(urdf_file()));
  EXPECT_THAT(msg, HasSubstr("joint 'f1_flexion2'"));
  EXPECT_THAT(msg, HasSubstr("prismatic"));
  EXPECT_THAT(msg, HasSubstr("finger 'f1'"));
}

TEST_F(BrokenHand, ContinuousJointInChain) {
  urdf_ = replace(urdf_, "<joint name=\"f3_abduction\" type=\"revolute\">",
                  "<joint name=\"f3_abduction\" type=\"continuous\">");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr("joint 'f3_abduction'"));
  EXPECT_THAT(msg, HasSubstr("continuous"));
}

TEST_F(BrokenHand, ZeroAxis) {
  urdf_ = replace(urdf_, "<origin xyz=\"0 0 0.065\" rpy=\"0 0 0\"/><axis xyz=\"0 -1 0\"/>",
                  "<origin xyz=\"0 0 0.065\" rpy=\"0 0 0\"/><axis xyz=\"0 0 0\"/>");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(urdf_file()));
  EXPECT_THAT(msg, HasSubstr("f1_flexion2"));
  EXPECT_THAT(msg, HasSubstr("zero length"));
}

TEST_F(BrokenHand, ChainIsNotAPath) {
  yaml_ = replace(yaml_, "base_link: f1_base_link", "base_link: f2_base_link");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr("'f2_base_link' is not an ancestor of link 'f1_tip_link'"));
}

TEST_F(BrokenHand, YamlKeyTypo) {
  yaml_ = replace(yaml_, "    tip_radius: 0.012\n    tip_stiffness: 4.2e+5\n    preferred_posture: "
                         "[0.0, -0.2, 0.9]\n    servos:\n      - {joint: f2",
                  "    tip_radious: 0.012\n    tip_stiffness: 4.2e+5\n    preferred_posture: "
                  "[0.0, -0.2, 0.9]\n    servos:\n      - {joint: f2");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(yaml_file() + ":"));  // file:line:column
  EXPECT_THAT(msg, HasSubstr("fingers[1].tip_radious: unknown key"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'tip_radius'"));
  // The line of the typo: count it in the text.
  const std::size_t pos = yaml_.find("tip_radious");
  const long line = 1 + std::count(yaml_.begin(), yaml_.begin() + static_cast<long>(pos), '\n');
  EXPECT_THAT(msg, HasSubstr(yaml_file() + ":" + std::to_string(line) + ":5:"));
}

TEST_F(BrokenHand, ServoJointMismatch) {
  yaml_ = replace(yaml_, "{joint: f1_flexion1, id: 2", "{joint: f1_flexion2, id: 2");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr("fingers[0].servos[1].joint"));
  EXPECT_THAT(msg, HasSubstr("'f1_flexion1'"));
}

TEST_F(BrokenHand, DuplicateServoId) {
  yaml_ = replace(yaml_, "id: 9,", "id: 1,");
  EXPECT_THAT(load_error(), HasSubstr("servo id 1 is used twice"));
}

TEST_F(BrokenHand, PosturePastLimit) {
  yaml_ = replace(yaml_, "preferred_posture: [0.0, -0.2, 0.9]", "preferred_posture: [0.0, -0.2, 2.5]");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr("fingers[0].preferred_posture[2]"));
  EXPECT_THAT(msg, HasSubstr("f1_flexion2"));
}

TEST_F(BrokenHand, MissingRequiredKey) {
  yaml_ = replace(yaml_, "    base_link: f3_base_link\n", "");
  EXPECT_THAT(load_error(), HasSubstr("fingers[2].base_link: is required"));
}

TEST_F(BrokenHand, YamlSyntax) {
  yaml_ = replace(yaml_, "palm_link: palm", "palm_link: [palm");
  const std::string msg = load_error();
  EXPECT_THAT(msg, HasSubstr(yaml_file() + ":"));
}

}  // namespace
}  // namespace graspkit::kinematics
