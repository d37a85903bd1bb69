// core/surface_selection.hpp (the surface_sampler selector) on a box: every kept tuple is
// force-closed and its planned forces balance the weight to 1e-9, the drop counts add up, a seed
// gives the same tuples, and an object too heavy for the cones gets the reason with both numbers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "../../support/sanitizer.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/planning/load_capacity.hpp"
#include "graspkit/planning/spatial_plan.hpp"
#include "graspkit/planning/surface_selection.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using V3 = Eigen::Vector3d;

// A 40 x 30 x 80 mm box standing on z = 0, gravity on, soft torsion.
GraspProblem box_problem(double mass_kg) {
  GraspProblem p;
  p.model = GraspModel::kSpatial;
  p.prism.polygon_O_m = {{-0.020, -0.015}, {0.020, -0.015}, {0.020, 0.015}, {-0.020, 0.015}};
  p.prism.height_m = 0.080;
  p.object_mass_kg = mass_kg;
  p.p_OBcm_m = V3(0, 0, 0.040);
  return p;
}

SurfaceSelectionSettings small_settings() {
  SurfaceSelectionSettings s;
  s.samples = test::kSanitized ? 40 : 80;
  s.max_scored = test::kSanitized ? 30 : 100;
  s.top_k = 5;
  return s;
}

// The host's score as the pipeline builds it from min_force, here called directly: larger is
// better, so the negative total normal force.
SelectionContext min_force_context(const GraspProblem& problem) {
  SelectionContext context;
  context.score_name = "-sum n (min_force)";
  context.score = [problem](const ContactSet& set, std::string* why) {
    const ForcePlan plan =
        distribute_spatial(problem, set, 0.01, mechanics::SpatialObjective::kMinForce, false, "mf");
    if (plan.status != StageStatus::kOk) {
      if (why) *why = plan.reason;
      return std::nan("");
    }
    return -plan.diagnostics.at("total_normal_force_n");
  };
  return context;
}

std::size_t tuple_drops(const ContactSelection& sel) {
  std::size_t n = 0;
  for (const auto& [reason, count] : sel.dropped) {
    if (reason.rfind("sample: ", 0) != 0) n += count;
  }
  return n;
}

TEST(SurfaceSelection, KeptTuplesAreForceClosedAndTheirForcesBalanceTheWeight) {
  const GraspProblem problem = box_problem(0.05);
  const ContactSelection sel =
      select_on_surface(problem, min_force_context(problem), small_settings());
  ASSERT_EQ(sel.status, StageStatus::kOk) << sel.reason;
  ASSERT_EQ(sel.candidates.size(), 5u);
  EXPECT_EQ(tuple_drops(sel) + sel.candidates.size(), sel.considered);
  const double dr_max = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
  const double lever = mechanics::torsion_lever_m(problem.fingertip.radius_m, dr_max);
  mechanics::SpatialEpsilonParams eps;
  eps.friction_coefficient = problem.friction;
  eps.torque_scale_m = 0.05;
  double previous = HUGE_VAL;
  for (const ContactSet& set : sel.candidates) {
    ASSERT_EQ(set.contacts.size(), 3u);
    EXPECT_LE(set.score, previous);  // best first
    previous = set.score;
    std::vector<V3> p, n;
    for (const Contact& c : set.contacts) {
      p.push_back(c.p_OC);
      n.push_back(c.n_hat_O);
      // On the box's surface (one coordinate on a face) with the face's inward normal.
      const V3 half(0.020, 0.015, 0.040);
      const V3 q = c.p_OC - V3(0, 0, 0.040);
      const double on_face = (half - q.cwiseAbs()).cwiseAbs().minCoeff();
      EXPECT_LT(on_face, 1e-12);
      EXPECT_NEAR(c.n_hat_O.cwiseAbs().maxCoeff(), 1.0, 1e-12);
      EXPECT_LT(c.n_hat_O.dot(q), 0.0);
    }
    const std::vector<double> levers(3, lever);
    const mechanics::SpatialEpsilonResult e = mechanics::epsilon_l1_spatial(p, n, levers, eps);
    ASSERT_TRUE(e.ok);
    EXPECT_GT(e.epsilon, 0.0);
    const ForcePlan plan =
        distribute_spatial(problem, set, 0.01, mechanics::SpatialObjective::kMinForce, false, "mf");
    ASSERT_EQ(plan.status, StageStatus::kOk) << plan.reason;
    EXPECT_LE(plan.diagnostics.at("equilibrium_residual_rel"), 1e-9);
    EXPECT_LE(plan.diagnostics.at("cone_violation_n"), 0.0);
    EXPECT_NEAR(plan.diagnostics.at("weight_n"), 0.05 * 9.81, 1e-12);
  }
}

TEST(SurfaceSelection, ASeedGivesTheSameTuplesAndAnotherSeedOthers) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  const ContactSelection a = select_on_surface(problem, {}, s);
  const ContactSelection b = select_on_surface(problem, {}, s);
  s.seed = 2;
  const ContactSelection c = select_on_surface(problem, {}, s);
  ASSERT_EQ(a.status, StageStatus::kOk) << a.reason;
  ASSERT_EQ(c.status, StageStatus::kOk) << c.reason;
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  EXPECT_EQ(a.dropped, b.dropped);
  for (std::size_t k = 0; k < a.candidates.size(); ++k) {
    EXPECT_EQ(a.candidates[k].score, b.candidates[k].score);
    for (std::size_t f = 0; f < 3; ++f) {
      EXPECT_EQ(a.candidates[k].contacts[f].p_OC, b.candidates[k].contacts[f].p_OC);
    }
  }
  EXPECT_NE(a.candidates[0].contacts[0].p_OC, c.candidates[0].contacts[0].p_OC);
  // Without a host score the selector ranks by its own closure test's epsilon.
  EXPECT_THAT(a.score_name, HasSubstr("epsilon_l1"));
  EXPECT_EQ(a.candidates[0].score, a.candidates[0].scores.at("epsilon_l1_closure_test"));
}

TEST(SurfaceSelection, EdgesAndTheSupportPlaneKeepTheFingertipOnOneFace) {
  const GraspProblem problem = box_problem(0.05);
  const SurfaceSamples s = sample_surface_candidates(problem, small_settings());
  ASSERT_FALSE(s.candidates.empty());
  const double margin = contact_disc_radius_at_f_max(problem);
  // sqrt(dr (2 r - dr)), dr = sqrt(5 / 4.2e5) = 3.4503 mm: sqrt(3.4503 x 20.5497) = 8.4204 mm.
  EXPECT_NEAR(margin, std::sqrt(std::sqrt(5 / 4.2e5) * (0.024 - std::sqrt(5 / 4.2e5))), 1e-15);
  EXPECT_NEAR(margin, 8.4204e-3, 1e-7);
  for (const SurfaceCandidate& c : s.candidates) {
    const V3 q = c.p_OC - V3(0, 0, 0.040);
    const V3 gap = V3(0.020, 0.015, 0.040) - q.cwiseAbs();  // distance to each pair of faces
    // On one face, and at least ~edge_margin from the others (whole triangles are tested, so
    // the disc stays off every other face: the gap to an edge is > margin minus nothing).
    int on = 0;
    for (int k = 0; k < 3; ++k) {
      if (gap[k] < 1e-12) {
        ++on;
      } else {
        EXPECT_GT(gap[k], margin * 0.999) << c.p_OC.transpose();
      }
    }
    EXPECT_EQ(on, 1);
    // The fingertip sphere at the contact stays above the table.
    EXPECT_GE((c.p_OC - problem.fingertip.radius_m * c.n_hat).z(), problem.fingertip.radius_m);
  }
  EXPECT_GT(s.dropped.at("sample: edge or tight curve within edge_margin"), 0u);
}

TEST(SurfaceSelection, TooHeavyForTheConesNamesTheWeightAndTheBound) {
  // 1 kg: 9.81 N. The side faces' normals are horizontal: each contact lifts at most
  // mu f_max = 2.5 N; the top's point down and lift nothing; the base is on the table. Three
  // contacts: 7.5 N.
  const GraspProblem problem = box_problem(1.0);
  const ContactSelection sel = select_on_surface(problem, {}, small_settings());
  EXPECT_EQ(sel.status, StageStatus::kInfeasible);
  EXPECT_THAT(sel.reason, HasSubstr("weight 9.81 N exceeds the largest vertical force the "
                                    "friction cones allow at f_max: 7.50 N"));
}

TEST(SurfaceSelection, HeavyButWithinTheConesNamesWhatTheTuplesCanHold) {
  // 0.7 kg = 6.87 N < 7.5 N: the cones alone allow it, the moments decide.
  const GraspProblem problem = box_problem(0.7);
  const ContactSelection sel =
      select_on_surface(problem, min_force_context(problem), small_settings());
  if (sel.status == StageStatus::kOk) {
    GTEST_SKIP() << "a tuple holds 6.87 N; nothing to explain";  // not expected on this box
  }
  EXPECT_THAT(sel.reason, HasSubstr("weight 6.87 N exceeds the largest load"));
  EXPECT_THAT(sel.reason, HasSubstr("the cones alone would lift at most 7.50 N"));
}

TEST(SurfaceSelection, LoadCapacityBracketsTheHoldableWeight) {
  // Two opposite side contacts and one on an adjacent side, at mid-height.
  GraspProblem problem = box_problem(2.0);
  ContactSet set;
  set.contacts = {{V3(-0.020, 0.0, 0.040), V3::UnitX()},
                  {V3(0.020, 0.0, 0.040), -V3::UnitX()},
                  {V3(0.0, -0.015, 0.040), V3::UnitY()}};
  const LoadCapacity c = load_capacity(problem, set, 14);
  ASSERT_TRUE(c.ok);
  EXPECT_LT(c.holdable_n, c.infeasible_n);
  EXPECT_LE(c.infeasible_n - c.holdable_n, 2.0 * 9.81 / (1 << 14) * 1.0001);
  // Each side: the holdable load is held, the other not (the solver's own verdict).
  auto holds = [&](double weight_n) {
    GraspProblem q = problem;
    q.object_mass_kg = weight_n / 9.81;
    return distribute_spatial(q, set, 0.01, mechanics::SpatialObjective::kMinForce, false, "mf")
               .status == StageStatus::kOk;
  };
  EXPECT_TRUE(holds(c.holdable_n));
  EXPECT_FALSE(holds(c.infeasible_n));
  // At most the cones' bound: 3 contacts x mu f_max.
  EXPECT_LE(c.holdable_n, 7.5);
}

TEST(SurfaceSelection, TheTimeLimitStopsTheExaminationAndCountsWhatIsLeft) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  s.time_limit_s = 1e-9;  // already over when the examination starts
  const ContactSelection sel = select_on_surface(problem, min_force_context(problem), s);
  EXPECT_EQ(sel.status, StageStatus::kInfeasible);
  ASSERT_TRUE(sel.dropped.contains("not examined (time_limit)"));
  EXPECT_EQ(tuple_drops(sel), sel.considered);
}

TEST(SurfaceSelection, PlanarProblemsAndOtherFingerCountsAreRefused) {
  GraspProblem planar = box_problem(0.05);
  planar.model = GraspModel::kPlanar;
  const ContactSelection a = select_on_surface(planar, {}, small_settings());
  EXPECT_EQ(a.status, StageStatus::kInfeasible);
  EXPECT_THAT(a.reason, HasSubstr("surface_sampler chooses contacts on a solid's surface for "
                                  "spatial problems"));
  GraspProblem four = box_problem(0.05);
  four.finger_count = 4;
  const ContactSelection b = select_on_surface(four, {}, small_settings());
  EXPECT_THAT(b.reason, HasSubstr("two or three contacts; the problem has 4 fingers"));
}

TEST(SurfaceSelection, TwoFingersNeedTorsionToClose) {
  GraspProblem problem = box_problem(0.05);
  problem.finger_count = 2;
  const ContactSelection soft = select_on_surface(problem, {}, small_settings());
  ASSERT_EQ(soft.status, StageStatus::kOk) << soft.reason;
  EXPECT_EQ(soft.candidates.front().contacts.size(), 2u);
  // Point contacts cannot resist a moment about the line through two contacts.
  problem.torsion = TorsionModel::kNone;
  const ContactSelection point = select_on_surface(problem, {}, small_settings());
  EXPECT_EQ(point.status, StageStatus::kInfeasible);
  EXPECT_GT(point.dropped.at("not force closure (6-D epsilon 0)"), 0u);
}

// The span bounds of the reference hand (configs/hands/reference_hand.urdf) by hand: each
// finger's base lies 45 mm from the palm centre, 120 deg apart, and its fingertip centre at most
// 15 + 65 + 50 mm (the joint offsets after the first, and the tip mount) plus the 1 mm slack
// from that base; so two tips are at most 45 sqrt(3) + 2 x 131 mm apart, and every tip lies
// within 45 + 131 mm of the palm centre (the bases' centroid).
TEST(SurfaceSelection, TheHandSpanIsWhatTheReachSpheresAllow) {
  const kinematics::HandLoadResult loaded = kinematics::load_hand(
      std::string(GRASPKIT_SOURCE_DIR) + "/configs/hands/reference_hand.yaml");
  const HandSpan span = hand_span_bounds(loaded.hand, 1e-3);
  const double reach = 0.015 + 0.065 + 0.050 + 1e-3;
  EXPECT_NEAR(span.span_m, 0.045 * std::sqrt(3.0) + 2.0 * reach, 1e-9);
  EXPECT_NEAR(span.reach_m, 0.045 + reach, 1e-9);
}

// The span test drops exactly the tuples whose fingertip-centre lower bounds exceed the span:
// with a span too small for the box's across-the-box tuples, every kept tuple fits, the drops
// are counted, and each dropped tuple (the same selection without the test) had a pair too far
// apart; with the reference hand's span (0.340 m, more than the box's 98 mm diagonal plus two
// tips) nothing is dropped and the selection is unchanged.
TEST(SurfaceSelection, TheSpanTestDropsOnlyTuplesBeyondTheHandsSpan) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  s.samples = 40;
  s.max_scored = 1000000;  // every survivor scored: the kept sets can be compared
  s.top_k = 100000;
  s.min_separation_m = 0.0;
  const ContactSelection off = select_on_surface(problem, {}, s);
  ASSERT_EQ(off.status, StageStatus::kOk) << off.reason;
  const double r = problem.fingertip.radius_m;
  const double dr = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
  auto widest = [&](const ContactSet& set) {  // the largest |q_i - q_j|, q = p - r n
    double d = 0.0;
    for (std::size_t i = 0; i < set.contacts.size(); ++i) {
      for (std::size_t j = i + 1; j < set.contacts.size(); ++j) {
        const V3 qi = set.contacts[i].p_OC - r * set.contacts[i].n_hat_O;
        const V3 qj = set.contacts[j].p_OC - r * set.contacts[j].n_hat_O;
        d = std::max(d, (qi - qj).norm());
      }
    }
    return d;
  };
  // The box's tuples are 30-40 mm plus two tips across; 60 mm drops the widest ones.
  s.hand_span_m = 0.060 - 2.0 * dr;
  const ContactSelection on = select_on_surface(problem, {}, s);
  ASSERT_EQ(on.status, StageStatus::kOk) << on.reason;
  std::size_t dropped = 0;
  for (const auto& [reason, n] : on.dropped) {
    if (reason.rfind("span: fingertips farther apart", 0) == 0) dropped += n;
  }
  std::size_t too_wide = 0;  // among the kept tuples without the test
  for (const ContactSet& set : off.candidates) too_wide += widest(set) > 0.060 ? 1 : 0;
  EXPECT_GT(too_wide, 0u);
  EXPECT_EQ(off.candidates.size() - on.candidates.size(), too_wide);
  // Tuples that failed the 6-D epsilon or the score are among the dropped too.
  EXPECT_GE(dropped, too_wide);
  EXPECT_EQ(on.considered, off.considered);
  for (const ContactSet& set : on.candidates) EXPECT_LE(widest(set), 0.060 + 1e-12);

  s.hand_span_m = 0.045 * std::sqrt(3.0) + 2.0 * 0.131;
  s.hand_reach_m = 0.045 + 0.131;
  const ContactSelection hand = select_on_surface(problem, {}, s);
  ASSERT_EQ(hand.candidates.size(), off.candidates.size());
  EXPECT_EQ(hand.dropped, off.dropped);
  for (std::size_t k = 0; k < hand.candidates.size(); ++k) {
    EXPECT_EQ(hand.candidates[k].contacts[0].p_OC, off.candidates[k].contacts[0].p_OC);
  }
}

// The enclosing-ball half of the test: three fingertips at the corners of an equilateral
// triangle of side d fit a ball of radius d / sqrt(3), so a reach just below that drops the
// tuple and one just above keeps it (the pairwise test alone, at span d, keeps both).
TEST(SurfaceSelection, TheReachTestUsesTheSmallestEnclosingBall) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  const ContactSelection off = select_on_surface(problem, {}, s);
  ASSERT_EQ(off.status, StageStatus::kOk) << off.reason;
  const double r = problem.fingertip.radius_m;
  const double dr = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
  // The best candidate's q_i = p_i - r n_i and their smallest enclosing ball, computed here
  // from the circumcentre (or the longest side's midpoint when the triangle is not acute).
  const ContactSet& best = off.candidates.front();
  std::array<V3, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = best.contacts[i].p_OC - r * best.contacts[i].n_hat_O;
  const V3 a = q[1] - q[0], b = q[2] - q[0];
  const V3 axb = a.cross(b);
  const V3 centre = q[0] + (b.squaredNorm() * axb.cross(a) + a.squaredNorm() * b.cross(axb)) /
                               (2.0 * axb.squaredNorm());
  double radius = (centre - q[0]).norm();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const V3 mid = 0.5 * (q[i] + q[j]);
      const double half = 0.5 * (q[i] - q[j]).norm();
      const int o = 3 - i - j;
      if ((q[o] - mid).norm() <= half + 1e-12) radius = std::min(radius, half);
    }
  }
  s.hand_reach_m = radius - dr + 1e-6;
  SurfaceSelectionSettings tight = s;
  tight.hand_reach_m = radius - dr - 1e-6;
  const ContactSelection keep = select_on_surface(problem, {}, s);
  const ContactSelection drop = select_on_surface(problem, {}, tight);
  auto has_best = [&](const ContactSelection& sel) {
    return std::any_of(sel.candidates.begin(), sel.candidates.end(), [&](const ContactSet& c) {
      for (int i = 0; i < 3; ++i) {
        if (c.contacts[i].p_OC != best.contacts[i].p_OC) return false;
      }
      return true;
    });
  };
  EXPECT_TRUE(has_best(keep));
  EXPECT_FALSE(has_best(drop));
  std::size_t dropped = 0;
  for (const auto& [reason, n] : drop.dropped) {
    if (reason.rfind("span: fingertips outside any ball", 0) == 0) dropped += n;
  }
  EXPECT_GT(dropped, 0u);
}

// The contacts of one candidate, for comparing what the host was asked about.
std::vector<V3> candidate_points(const ContactSet& set) {
  std::vector<V3> p;
  for (const Contact& c : set.contacts) p.push_back(c.p_OC);
  return p;
}

// The largest eigenvalue of (1/k) sum n n^T: 1 when every normal lies along one axis.
double normals_axis(const ContactSet& set) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const Contact& c : set.contacts) M += c.n_hat_O * c.n_hat_O.transpose();
  M /= static_cast<double>(set.contacts.size());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvalues().maxCoeff();
}

// Step 4's order of the host's reachability checks. A host that refuses every tuple holding the
// first checked tuple's first contact: after that one failure no further check holds it while
// tuples without it are pending (the per-sample count of failed checks), so exactly one check
// holds it and the second candidate checked is kept.
TEST(SurfaceSelection, ReachabilityChecksAvoidTheSamplesOfUnreachableTuples) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  s.top_k = 1;
  s.reach_axis = 0.0;  // the score order and the failure counts only
  SelectionContext context = min_force_context(problem);
  std::vector<std::vector<V3>> asked;
  context.reachable = [&](const ContactSet& set, std::string* why) {
    asked.push_back(candidate_points(set));
    const V3 bad = asked.front().front();
    for (const V3& p : asked.back()) {
      if (p == bad) {
        if (why) *why = "palm: refused by the test";
        return false;
      }
    }
    return true;
  };
  const ContactSelection sel = select_on_surface(problem, context, s);
  ASSERT_EQ(sel.status, StageStatus::kOk) << sel.reason;
  ASSERT_EQ(asked.size(), 2u);
  for (const V3& p : asked[1]) EXPECT_NE(p, asked[0].front());
  EXPECT_EQ(sel.dropped.at("unreachable: palm: refused by the test"), 1u);
  EXPECT_EQ(candidate_points(sel.candidates.front()), asked[1]);

  // The same host without the steering would have asked about the next best scores in order:
  // the first ones after the refused tuple share its contact (the top tuples of the box differ
  // by one sample), which is what the steering skips.
  std::size_t in_score_order = 0;  // checks a score-order search makes before a kept one
  SurfaceSelectionSettings all = s;
  all.top_k = 100000;
  all.min_separation_m = 0.0;
  const ContactSelection ranked = select_on_surface(problem, min_force_context(problem), all);
  for (const ContactSet& set : ranked.candidates) {
    ++in_score_order;
    const std::vector<V3> p = candidate_points(set);
    if (std::find(p.begin(), p.end(), asked[0].front()) == p.end()) break;
  }
  EXPECT_GE(in_score_order, 2u);
}

// While no checked tuple is reachable, the next max_scored tuples are scored and checked
// (reach_batches); without further batches the selection ends with the unreachable count.
TEST(SurfaceSelection, FurtherBatchesAreScoredWhileNoTupleIsReachable) {
  const GraspProblem problem = box_problem(0.05);
  SurfaceSelectionSettings s = small_settings();
  s.max_scored = 10;
  s.top_k = 1;
  s.reach_axis = 0.0;
  std::size_t calls = 0;
  SelectionContext context = min_force_context(problem);
  context.reachable = [&](const ContactSet&, std::string* why) {
    ++calls;
    if (calls <= 12) {  // more than one batch of 10 scored tuples can hold
      if (why) *why = "palm: refused by the test";
      return false;
    }
    return true;
  };
  const ContactSelection sel = select_on_surface(problem, context, s);
  ASSERT_EQ(sel.status, StageStatus::kOk) << sel.reason;
  EXPECT_EQ(calls, 13u);
  EXPECT_GE(sel.dropped.at("scored in further batches (reach_batches)"), 1u);
  EXPECT_EQ(sel.dropped.at("unreachable: palm: refused by the test"), 12u);

  calls = 0;
  s.reach_batches = 0;
  const ContactSelection one = select_on_surface(problem, context, s);
  EXPECT_EQ(one.status, StageStatus::kInfeasible);
  EXPECT_LE(calls, 10u);
  EXPECT_EQ(one.dropped.count("scored in further batches (reach_batches)"), 0u);
  EXPECT_THAT(one.reason, HasSubstr("unreachable: palm: refused by the test"));
}

// reach_axis: every tuple whose normals' largest eigenvalue (computed here) is at least the
// bound is checked before any below it; a host refusing everything sees the whole order.
TEST(SurfaceSelection, TuplesOnOneAxisAreCheckedFirst) {
  // An octagonal column (faces 45 deg apart, 22 mm wide): its tuples include two-against-one
  // pinches across opposite faces (eigenvalue 1) and tripods on faces 90-135 deg apart (below
  // 0.9). The box has only the former.
  GraspProblem problem = box_problem(0.05);
  problem.prism.polygon_O_m.clear();
  for (int i = 0; i < 8; ++i) {
    const double a = (i + 0.5) * std::numbers::pi / 4;
    problem.prism.polygon_O_m.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a));
  }
  SurfaceSelectionSettings s = small_settings();
  s.reach_batches = 0;
  s.reach_patience = 0;
  s.reach_axis = 0.9;
  s.min_separation_m = 0.0;
  std::vector<double> axis;
  SelectionContext context = min_force_context(problem);
  context.reachable = [&](const ContactSet& set, std::string* why) {
    axis.push_back(normals_axis(set));
    if (why) *why = "palm: refused by the test";
    return false;
  };
  (void)select_on_surface(problem, context, s);
  ASSERT_FALSE(axis.empty());
  std::size_t on = 0, off = 0;
  bool seen_off = false;
  for (const double a : axis) {
    if (a >= 0.9 - 1e-12) {
      ++on;
      EXPECT_FALSE(seen_off) << "an on-axis tuple checked after an off-axis one";
    } else {
      ++off;
      seen_off = true;
    }
  }
  EXPECT_GT(on, 0u);
  EXPECT_GT(off, 0u);
}

}  // namespace
}  // namespace graspkit
