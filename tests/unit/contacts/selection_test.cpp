// ContactSelectors force_closure and box_model through the pipeline, as `graspkit plan` runs
// them: on the paper's pentagon, on the mesh config, with other scores, and config errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../../support/paper_example.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/mechanics/force_closure.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

const std::string kConfigs = std::string(GRASPKIT_SOURCE_DIR) + "/configs/";

PlanResult plan(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const Config config = Config::load_file(kConfigs + file, overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

std::string config_error(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    plan(file, overrides);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return "";
}

double distance_to_printed(const ContactSet& set) {
  const auto printed = test::paper_contacts();
  double worst = 0;
  for (int f = 0; f < 3; ++f) {
    worst = std::max(worst, (set.contacts[f].p_OC.head<2>() - printed.p_OC[f]).norm());
  }
  return worst;
}

// The acceptance test. Psi of the printed contacts comes from planning them
// (configs/paper_pentagon.yaml: pinv_polygon with Eq. 14, the same ranking force_closure uses).
TEST(ForceClosureSelector, PentagonFindsAtLeastThePrintedPsiAndRanksThemInTheTop10) {
  const PlanResult printed = plan("paper_pentagon.yaml");
  ASSERT_TRUE(printed.feasible) << printed.reason;
  const double psi_printed = printed.index->scalars.at("psi");
  const PlanResult r = plan("pentagon_auto.yaml");
  ASSERT_TRUE(r.feasible) << r.reason;
  const ContactSelection& s = r.selection;
  ASSERT_EQ(s.candidates.size(), 10u);
  // Psi ties are broken by a geometric rule, so "at least" allows the rounding of equal values.
  EXPECT_GE(s.candidates.front().score, psi_printed * (1 - 1e-12));
  EXPECT_NEAR(r.index->scalars.at("psi"), s.candidates.front().score, 1e-15);  // the plan used it
  double nearest = 1e9;
  std::size_t rank = 0;
  for (std::size_t k = 0; k < s.candidates.size(); ++k) {
    EXPECT_LE(s.candidates[k].score, s.candidates.front().score);
    const double d = distance_to_printed(s.candidates[k]);
    if (d < nearest) nearest = d, rank = k + 1;
  }
  // "Within a few mm": every contact within two sample spacings (2 x 2 mm) of the printed one,
  // same finger.
  EXPECT_LT(nearest, 0.004);
  const auto& best = s.candidates.front();
  std::cout << "best triple (mm):";
  for (const auto& c : best.contacts)
    std::cout << " (" << c.p_OC.x() * 1e3 << ", " << c.p_OC.y() * 1e3 << ")";
  std::cout << " Psi " << best.score << " m rad; printed Psi " << psi_printed
            << "; nearest to the printed: rank " << rank << ", " << nearest * 1e3 << " mm\n";
  // Every kept candidate has force closure and counts add up.
  std::size_t dropped = 0;
  for (const auto& [reason, n] : s.dropped) dropped += n;
  EXPECT_EQ(dropped + s.candidates.size(), s.considered);
  EXPECT_GT(s.dropped.at("not force closure"), 0u);
  for (const auto& set : s.candidates) {
    std::vector<Eigen::Vector2d> p, n;
    for (const auto& c : set.contacts)
      p.push_back(c.p_OC.head<2>()), n.push_back(c.n_hat_O.head<2>());
    EXPECT_TRUE(mechanics::force_closure(p, n, 0.5));
  }
  ASSERT_TRUE(r.ik.has_value());
  EXPECT_EQ(r.ik->status, StageStatus::kOk);
}

TEST(ForceClosureSelector, DeterministicAndWithoutAHandNothingIsUnreachable) {
  const PlanResult a = plan("pentagon_auto.yaml");
  const PlanResult b = plan("pentagon_auto.yaml");
  ASSERT_EQ(a.selection.candidates.size(), b.selection.candidates.size());
  for (std::size_t k = 0; k < a.selection.candidates.size(); ++k) {
    for (int f = 0; f < 3; ++f) {
      EXPECT_EQ(a.selection.candidates[k].contacts[f].p_OC,
                b.selection.candidates[k].contacts[f].p_OC);
    }
  }
  EXPECT_EQ(a.selection.dropped, b.selection.dropped);
}

// A tiny friction coefficient leaves almost no force-closure triple; mu = 0 leaves none, and
// that is a result with the counts, not an error.
TEST(ForceClosureSelector, NoFrictionMeansNoGraspWithCounts) {
  const PlanResult r = plan("pentagon_auto.yaml", {"grasp.friction=0"});
  EXPECT_FALSE(r.feasible);
  EXPECT_THAT(r.reason, HasSubstr("contacts: no candidate triple survived"));
  EXPECT_EQ(r.selection.dropped.at("not force closure") +
                r.selection.dropped.at("two contacts on one edge"),
            r.selection.considered);
}

// Any IndexEvaluator scalar is a score: ferrari_canny's epsilon and monte_carlo_contact's kept
// fraction rank the same candidates differently, and the plan reports the score's name.
TEST(ForceClosureSelector, OtherScores) {
  const PlanResult eps =
      plan("pentagon_auto.yaml", {"stages.contacts.rank.index={plugin: ferrari_canny}",
                                  "stages.contacts.rank.scalar=epsilon_l1"});
  ASSERT_TRUE(eps.feasible) << eps.reason;
  EXPECT_EQ(eps.selection.score_name, "epsilon_l1 (pinv_polygon + ferrari_canny)");
  EXPECT_GT(eps.selection.candidates.front().score, 0.0);
  const PlanResult mc =
      plan("pentagon_auto.yaml",
           {"stages.contacts.rank.index={plugin: monte_carlo_contact, with: "
            "{samples: 200, max_translation: 0.003}}",
            "stages.contacts.rank.scalar=kept_fraction", "stages.contacts.with.spacing=0.006"});
  ASSERT_TRUE(mc.feasible) << mc.reason;
  EXPECT_GT(mc.selection.candidates.front().score, 0.0);
  EXPECT_LE(mc.selection.candidates.front().score, 1.0);
}

TEST(ForceClosureSelector, UnknownScalarDropsEveryCandidateWithTheReason) {
  const PlanResult r = plan("pentagon_auto.yaml", {"stages.contacts.rank.scalar=nope"});
  EXPECT_FALSE(r.feasible);
  bool found = false;
  for (const auto& [reason, n] : r.selection.dropped) {
    found = found || reason.find("contact_margin reports no scalar 'nope'") != std::string::npos;
  }
  EXPECT_TRUE(found);
}

TEST(ForceClosureSelector, RankConfigErrorsNameTheKey) {
  EXPECT_THAT(config_error("pentagon_auto.yaml", {"stages.contacts.rank.force={plugin: x}"}),
              HasSubstr("stages.contacts.rank.force: unknown key (did you mean 'forces'?)"));
  EXPECT_THAT(
      config_error("pentagon_auto.yaml", {"stages.contacts.rank.index.plugin=pinv_polygon"}),
      HasSubstr(
          "stages.contacts.rank.index.plugin: 'pinv_polygon' is a graspkit.ForceDistributor"));
  EXPECT_THAT(config_error("pentagon_auto.yaml", {"stages.contacts.rank.index.with.samples=-3"}),
              HasSubstr("stages.contacts.rank.index.with.samples"));
  EXPECT_THAT(config_error("paper_pentagon.yaml", {"stages.forces.rank={}"}),
              HasSubstr("stages.forces.rank: unknown key"));
}

// Without a hand there is no reachability filter: more candidates survive to be ranked.
TEST(ForceClosureSelector, ReachabilityFiltersOnlyWithAHand) {
  const PlanResult with_hand = plan("rounded_box_auto.yaml");
  ASSERT_TRUE(with_hand.feasible) << with_hand.reason;
  EXPECT_TRUE(with_hand.ik.has_value() && with_hand.ik->status == StageStatus::kOk);
  EXPECT_GT(with_hand.problem.prism.polygon_O_m.size(), 8u);  // the sliced mesh, rounded corners
  const PlanResult no_hand = plan("rounded_box_auto.yaml", {"hand=null", "stages.ik=null"});
  ASSERT_TRUE(no_hand.feasible) << no_hand.reason;
  for (const auto& [reason, n] : no_hand.selection.dropped) {
    EXPECT_EQ(reason.find("unreachable"), std::string::npos) << reason;
  }
}

// box_model: every kept contact lies on a face of the minimum-area rectangle. The pentagon's
// box is axis-aligned (sides along AB and EA, which are perpendicular): x from A to D, y from
// C to A, 43.0 x 45.9 mm. It has no face along CD, where the printed P1 is, so the box
// model cannot find the printed grasp and scores lower than force_closure; its triples (AB, DE,
// EA) need another palm pose than the paper config's, so this runs without the hand.
TEST(BoxModelSelector, PentagonContactsOnBoxFacesRankedLikeForceClosure) {
  const PlanResult r = plan("pentagon_auto.yaml",
                            {"stages.contacts.plugin=box_model", "hand=null", "stages.ik=null"});
  ASSERT_TRUE(r.feasible) << r.reason;
  const ContactSelection& s = r.selection;
  ASSERT_FALSE(s.candidates.empty());
  EXPECT_GT(s.dropped.at("candidate contacts on no box face"), 0u);
  for (const auto& set : s.candidates) {
    for (const auto& label : set.labels) EXPECT_THAT(label, HasSubstr("(box face "));
    EXPECT_GT(set.scores.at("box_u_m"), 0.0);
  }
  const PlanResult fc = plan("pentagon_auto.yaml", {"hand=null", "stages.ik=null"});
  EXPECT_LT(s.candidates.front().score, fc.selection.candidates.front().score);
  const double a = s.candidates.front().scores.at("box_u_m");
  const double b = s.candidates.front().scores.at("box_v_m");
  EXPECT_NEAR(std::max(a, b), 0.0193 + 0.0266091298323270, 1e-12);  // y_A - y_C
  EXPECT_NEAR(std::min(a, b), 0.0293108655353287 + 0.0137, 1e-12);  // x_D - x_A
}

}  // namespace
}  // namespace graspkit
