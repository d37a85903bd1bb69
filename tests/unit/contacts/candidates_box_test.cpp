// Candidate sampling along edges (edge_candidates.hpp) and the box model (box_model.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "graspkit/mechanics/box_model.hpp"
#include "graspkit/mechanics/edge_candidates.hpp"

namespace graspkit::mechanics {
namespace {

using V = Eigen::Vector2d;
const std::vector<V> kSquare = {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}};

// 40 mm edges, margin 1 mm + corner clearance 8 mm at both (90-degree) corners: usable 22 mm;
// spacing 2 mm gives floor(22 / 2) + 1 = 12 samples per edge, centred, the first 9 mm in.
TEST(EdgeCandidates, SpacingMarginsAndCornerClearance) {
  EdgeSampling s{0.002, 0.001, 0.35, 0.008};
  std::string why;
  const auto c = sample_edge_candidates(kSquare, s, &why);
  ASSERT_EQ(c.size(), 4u * 12u) << why;
  EXPECT_NEAR(c[0].s_m, 0.009, 1e-12);
  EXPECT_NEAR(c[11].s_m, 0.031, 1e-12);
  EXPECT_NEAR(c[0].end_clearance(), 0.009, 1e-12);
  EXPECT_EQ(c[0].n_hat, V(0, 1));  // bottom edge, normal into the square
  for (const auto& k : c) {
    EXPECT_GE(k.end_clearance(), 0.009 - 1e-12);
    EXPECT_NEAR(k.n_hat.norm(), 1.0, 1e-15);
  }
}

// A 64-gon (a sliced cylinder): vertices turn by 5.6 degrees, below the corner angle, so only
// the edge margin applies; with the clearance applied there would be no candidate at all.
TEST(EdgeCandidates, SmoothOutlinesHaveNoCorners) {
  std::vector<V> circle;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * std::numbers::pi * k / 64;
    circle.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a));
  }
  EdgeSampling s{0.002, 0.0002, 0.35, 0.008};
  std::string why;
  // 2.945 mm edges, 2.545 mm usable: floor(2.545 / 2) + 1 = 2 samples per edge.
  EXPECT_EQ(sample_edge_candidates(circle, s, &why).size(), 128u) << why;
  s.corner_angle_rad = 0.05;  // now every vertex is a corner
  EXPECT_TRUE(sample_edge_candidates(circle, s, &why).empty());
  EXPECT_FALSE(why.empty());
}

TEST(EdgeCandidates, ClockwiseOrDegenerateIsAReason) {
  std::vector<V> cw(kSquare.rbegin(), kSquare.rend());
  std::string why;
  EXPECT_TRUE(sample_edge_candidates(cw, {}, &why).empty());
  EXPECT_EQ(why, "the cross-section is not counter-clockwise");
}

// Contact disc half-width sqrt(dr (2 r - dr)): the paper's f_max = 5 N, k_e = 4.2e5 gives
// dr = 3.4503 mm and a = sqrt(3.4503 * 20.5497) mm = 8.4204 mm.
TEST(EdgeCandidates, ContactDiscHalfWidth) {
  const double dr = std::sqrt(5.0 / 4.2e5);
  EXPECT_NEAR(contact_disc_half_width(0.012, dr), 8.4204e-3, 1e-7);
  EXPECT_EQ(contact_disc_half_width(0.012, 0.0), 0.0);
  EXPECT_EQ(contact_disc_half_width(0.012, 0.02), 0.012);
}

// A 30 x 10 mm rectangle rotated by 0.3 rad, with one corner cut: the minimum-area box is the
// rectangle itself (the cut does not reach its sides).
TEST(BoxModel, MinimumAreaRectangleOfARotatedRectangle) {
  const Eigen::Rotation2Dd R(0.3);
  std::vector<V> poly = {R * V(-0.015, -0.005), R * V(0.015, -0.005), R * V(0.015, 0.003),
                         R * V(0.013, 0.005), R * V(-0.015, 0.005)};
  const BoundingRectangle box = min_area_rectangle(poly);
  EXPECT_NEAR(box.area(), 0.030 * 0.010, 1e-15);
  EXPECT_NEAR(std::abs(box.u_hat.dot(R * V(1, 0))), 1.0, 1e-12);
  EXPECT_NEAR(2 * box.half_u_m, 0.030, 1e-12);
  // The cut edge's normal (45 deg off both sides) is on no face at a 20-degree tolerance.
  const V cut_n = (R * V(-1, -1)).normalized();
  EXPECT_EQ(box_face_of(box, cut_n, 0.35), -1);
  EXPECT_EQ(box_face_of(box, R * V(0, -1), 0.35), 1);  // the +v side pushes towards -v
  EXPECT_EQ(box_face_of(box, R * V(1, 0), 0.35), 2);   // the -u side
}

// Candidates 0, 1 on face 0, 2, 3 on face 2, 4 on face 1, 5 on no face. one_versus_two: {0,2,3},
// {1,2,3}, {0,1,2}, {0,1,3} = 4; opposing_plus_side: one of {0,1} x one of {2,3} x {4} = 4.
TEST(BoxModel, PatternTriples) {
  const std::vector<int> face = {0, 0, 2, 2, 1, -1};
  EXPECT_EQ(box_pattern_triples(face, true, false).size(), 4u);
  EXPECT_EQ(box_pattern_triples(face, false, true).size(), 4u);
  const auto both = box_pattern_triples(face, true, true);
  EXPECT_EQ(both.size(), 8u);
  for (const auto& t : both) EXPECT_NE(t.candidate[2], 5);
}

}  // namespace
}  // namespace graspkit::mechanics
