// Joint <-> servo mapping. Reference numbers: docs/hand.md and herkulex.md's model table.
//
// docs/hand.md maps the reference hand's limits to counts 374..650, 404..789 and 174..574: the
// nearest counts. Three of those lie just outside the joint limits (count 404 is -0.6126 rad,
// below -0.610865), so the driver rounds inwards there. Exact counts, 512 + d q 176.2947:
//   abduction  373.54 .. 650.46 -> 374 .. 650 (nearest is inside)
//   flexion1   404.31 .. 788.92 -> 405 .. 788 (nearest 404 and 789 are outside)
//   flexion2   573.54 .. 173.54 -> 573 .. 174 (d = -1; nearest 574 is outside)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graspkit/herkulex/servo_map.hpp"

namespace hx = graspkit::herkulex;

namespace {

hx::JointServo joint(double lower, double upper, int direction, double offset = 0.0,
                     const char* model = "DRS-0201") {
  hx::JointServo j;
  j.joint = "f1_test";
  j.id = 4;
  j.lower_rad = lower;
  j.upper_rad = upper;
  j.direction = direction;
  j.offset_rad = offset;
  j.model = *hx::model_by_name(model);
  j.min_count = j.model.default_min_count;
  j.max_count = j.model.default_max_count;
  return j;
}

}  // namespace

TEST(HerkulexMapping, ModelTable) {
  // 180 / (pi * 0.325) = 176.2947 (docs/hand.md); 180 / (pi * 0.163) = 351.5078
  EXPECT_NEAR(hx::model_by_name("DRS-0101")->counts_per_rad(), 176.2947, 1e-4);
  EXPECT_NEAR(hx::model_by_name("DRS-0601")->counts_per_rad(), 351.5078, 1e-4);
  EXPECT_EQ(hx::model_by_name("DRS-0401")->center_count, 1024);
  EXPECT_EQ(hx::model_by_name("DRS-0401")->position_mask, 0x07FF);
  EXPECT_FALSE(hx::model_by_name("DRS-9999"));
  EXPECT_EQ(hx::model_name(0x02, 0x01), "DRS-0201");
  EXPECT_EQ(hx::model_name(0x06, 0x01), "DRS-0601");
  EXPECT_EQ(hx::model_numbers("DRS-0401")->first, 0x04);
  EXPECT_TRUE(hx::same_scale(*hx::model_by_name("DRS-0101"), *hx::model_by_name("DRS-0201")));
  EXPECT_FALSE(hx::same_scale(*hx::model_by_name("DRS-0201"), *hx::model_by_name("DRS-0401")));
}

TEST(HerkulexMapping, ReferenceHandLimitsInCounts) {
  struct Case {
    const char* name;
    double lower, upper;
    int direction;
    int count_lower, count_upper;  // see the top of this file
  };
  const Case cases[] = {
      {"abduction", -0.785398, 0.785398, 1, 374, 650},
      {"flexion1", -0.610865, 1.570796, 1, 405, 788},
      {"flexion2 (mirrored)", -0.349066, 1.919862, -1, 573, 174},
  };
  for (const auto& c : cases) {
    const auto j = joint(c.lower, c.upper, c.direction);
    EXPECT_EQ(j.command_count(c.lower), c.count_lower) << c.name;
    EXPECT_EQ(j.command_count(c.upper), c.count_upper) << c.name;
    // Rounded inwards: the commanded count never maps outside the joint's limits.
    EXPECT_GE(j.angle(j.command_count(c.lower)), c.lower) << c.name;
    EXPECT_LE(j.angle(j.command_count(c.upper)), c.upper) << c.name;
  }
}

TEST(HerkulexMapping, RoundTripWithinHalfACount) {
  const auto j = joint(-1.0, 1.0, -1, 0.1);
  const double half_count = 0.5 / j.model.counts_per_rad();
  for (double q = -0.9; q <= 0.9; q += 0.0137) {
    EXPECT_NEAR(j.angle(j.command_count(q)), q, half_count + 1e-12) << q;
  }
  // The offset is the joint angle at the centre count.
  EXPECT_EQ(j.command_count(0.1), 512);
  EXPECT_DOUBLE_EQ(j.angle(512), 0.1);
}

TEST(HerkulexMapping, OtherModelScale) {
  const auto j = joint(-0.5, 0.5, 1, 0.0, "DRS-0601");
  // 1024 + 0.25 * 351.5109 = 1111.88 -> 1112
  EXPECT_EQ(j.command_count(0.25), 1112);
}

TEST(HerkulexMapping, RefuseOrClamp) {
  const auto j = joint(-0.785398, 0.785398, 1);
  auto r = hx::check_limits(j, 0.9, hx::LimitPolicy::kRefuse);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.message.find("f1_test"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("upper limit 0.785398"), std::string::npos) << r.message;
  r = hx::check_limits(j, -0.9, hx::LimitPolicy::kClamp);
  EXPECT_FALSE(r.refused);
  EXPECT_TRUE(r.clamped);
  EXPECT_DOUBLE_EQ(r.q_rad, -0.785398);
  EXPECT_NE(r.message.find("lower limit"), std::string::npos) << r.message;
  r = hx::check_limits(j, 0.3, hx::LimitPolicy::kRefuse);
  EXPECT_FALSE(r.refused || r.clamped);
  EXPECT_DOUBLE_EQ(r.q_rad, 0.3);
  EXPECT_TRUE(hx::check_limits(j, std::nan(""), hx::LimitPolicy::kClamp).refused);
}

TEST(HerkulexMapping, CountLimitsTighterThanJointLimits) {
  auto j = joint(-2.0, 2.0, 1);
  j.min_count = 400;
  j.max_count = 600;
  // Count 600 is 88 counts above the centre: 88 / 176.2947 = 0.49917 rad.
  EXPECT_NEAR(j.highest_rad(), 88 / 176.2947, 1e-6);
  EXPECT_TRUE(hx::check_limits(j, 0.6, hx::LimitPolicy::kRefuse).refused);
  EXPECT_EQ(j.command_count(j.highest_rad()), 600);
}
