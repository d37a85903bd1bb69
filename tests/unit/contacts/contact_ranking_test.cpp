// make_selection_context (core/pipeline/src/contact_ranking.cpp): reachable takes the ranking
// distributor's forces from score when it checks the candidate that score planned last (as the
// triple search does for each further finger order) instead of planning it again, and answers
// exactly as a context that never scored it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "../../support/paper_example.hpp"
#include "../../support/plugin_defaults.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/pipeline/contact_ranking.hpp"
#include "graspkit/pipeline/palm_placement.hpp"

namespace graspkit {
namespace {

const std::string kConfigs = std::string(GRASPKIT_SOURCE_DIR) + "/configs/";

// pinv_polygon, counting its calls.
class CountingForces final : public ForceDistributor {
 public:
  explicit CountingForces(std::shared_ptr<ForceDistributor> inner) : inner_(std::move(inner)) {}
  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    ++calls;
    return inner_->distribute(problem, contacts);
  }
  int calls = 0;

 private:
  std::shared_ptr<ForceDistributor> inner_;
};

struct Stages {
  GraspProblem problem;
  std::shared_ptr<CountingForces> forces;
  std::shared_ptr<RankingStages> ranking;
  std::shared_ptr<ReachabilityStages> reach;
};

// configs/pentagon_auto.yaml's ranking and palm pose, IK without the collision check.
Stages stages() {
  static const PluginLoader loader{LoaderOptions{}};
  Stages s;
  s.problem = problem_from_config(Config::load_file(kConfigs + "pentagon_auto.yaml", {}));
  s.forces =
      std::make_shared<CountingForces>(test::make_plugin<ForceDistributor>(loader, "pinv_polygon"));
  s.ranking = std::make_shared<RankingStages>();
  s.ranking->forces = s.forces;
  s.ranking->forces_stage.plugin = "pinv_polygon";
  s.ranking->index =
      test::make_plugin<IndexEvaluator>(loader, "contact_margin", {{"samples", std::int64_t{0}}});
  s.ranking->index_stage.plugin = "contact_margin";
  s.reach = std::make_shared<ReachabilityStages>();
  s.reach->hand = std::make_shared<const HandModel>(
      kinematics::load_hand(kConfigs + "hands/reference_hand.yaml").hand);
  s.reach->ik = test::make_plugin<IkSolver>(loader, "analytic");
  s.reach->X_OH = palm_down_pose({0.0, 0.0, 0.145}, -0.8726646259971648);
  return s;
}

ContactSet paper_set(const std::array<int, 3>& order) {
  const auto printed = test::paper_contacts();
  ContactSet set;
  for (const int i : order) {
    set.contacts.push_back({Eigen::Vector3d(printed.p_OC[i].x(), printed.p_OC[i].y(), 0.028),
                            Eigen::Vector3d(printed.n_hat[i].x(), printed.n_hat[i].y(), 0.0)});
  }
  return set;
}

TEST(SelectionContext, ReachableReusesTheForcesOfTheScoredCandidate) {
  Stages s = stages();
  const SelectionContext context = make_selection_context(s.problem, s.ranking, s.reach);
  const ContactSet paper = paper_set({0, 1, 2});
  std::string why;
  EXPECT_GT(context.score(paper, &why), 0.0) << why;
  EXPECT_EQ(s.forces->calls, 1);
  EXPECT_TRUE(context.reachable(paper, &why)) << why;
  EXPECT_EQ(s.forces->calls, 1);  // the plan from score
  // Another finger order is another candidate: not scored, so planned here.
  const ContactSet turned = paper_set({1, 2, 0});
  std::string why_turned;
  const bool turned_reachable = context.reachable(turned, &why_turned);
  EXPECT_FALSE(turned_reachable);  // finger 1 at finger 2's contact: out of reach
  EXPECT_FALSE(why_turned.empty());
  EXPECT_EQ(s.forces->calls, 2);
  // Scored, then checked (the triple search's further finger orders): one plan, same answer.
  EXPECT_GT(context.score(turned, &why), 0.0) << why;
  std::string why_again;
  EXPECT_EQ(context.reachable(turned, &why_again), turned_reachable);
  EXPECT_EQ(why_again, why_turned);
  EXPECT_EQ(s.forces->calls, 3);

  // The same answers from a context that never scored (each reachable plans for itself).
  Stages fresh = stages();
  const SelectionContext unscored =
      make_selection_context(fresh.problem, fresh.ranking, fresh.reach);
  std::string why_fresh;
  EXPECT_TRUE(unscored.reachable(paper, &why_fresh)) << why_fresh;
  EXPECT_EQ(unscored.reachable(turned, &why_fresh), turned_reachable);
  EXPECT_EQ(why_fresh, why_turned);
  EXPECT_EQ(fresh.forces->calls, 2);
}

// Without reachability there is nothing to keep: score plans every call.
TEST(SelectionContext, WithoutAHandScorePlansEveryCall) {
  Stages s = stages();
  const SelectionContext context = make_selection_context(s.problem, s.ranking, nullptr);
  EXPECT_FALSE(context.reachable);
  const ContactSet paper = paper_set({0, 1, 2});
  EXPECT_EQ(context.score(paper, nullptr), context.score(paper, nullptr));
  EXPECT_EQ(s.forces->calls, 2);
}

// rank.order: min ranks the least scalar first (configs/pentagon_auto.yaml ranks 10 triples by
// psi). The candidates' psi, recomputed here with pinv_polygon + contact_margin, rise down the
// list with order: min and fall with the default order: max, and the two lists start at opposite
// ends: the least psi of the min list is below every psi of the max list.
std::vector<double> ranked_psi_of_pentagon_auto(const std::vector<std::string>& overrides,
                                                std::string& score_name) {
  const PluginLoader loader{LoaderOptions{}};
  const Config config = Config::load_file(kConfigs + "pentagon_auto.yaml", overrides);
  const PlanResult plan = Pipeline(config, loader).plan();
  EXPECT_EQ(plan.selection.status, StageStatus::kOk) << plan.selection.reason;
  score_name = plan.selection.score_name;
  const auto forces = test::make_plugin<ForceDistributor>(loader, "pinv_polygon");
  const auto margin =
      test::make_plugin<IndexEvaluator>(loader, "contact_margin", {{"samples", std::int64_t{0}}});
  std::vector<double> psi;
  for (const ContactSet& set : plan.selection.candidates) {
    const ForcePlan f = forces->distribute(plan.problem, set);
    psi.push_back(margin->evaluate(plan.problem, set, f).scalars.at("psi"));
  }
  return psi;
}

TEST(RankOrder, MinRanksTheLeastScalarFirst) {
  std::string max_name, min_name;
  const std::vector<double> by_max = ranked_psi_of_pentagon_auto({}, max_name);
  const std::vector<double> by_min =
      ranked_psi_of_pentagon_auto({"stages.contacts.rank.order=min"}, min_name);
  ASSERT_GE(by_max.size(), 2u);
  ASSERT_GE(by_min.size(), 2u);
  EXPECT_EQ(max_name, "psi (pinv_polygon + contact_margin)");
  EXPECT_EQ(min_name, "-psi (order: min; pinv_polygon + contact_margin)");
  for (std::size_t k = 1; k < by_max.size(); ++k) EXPECT_GE(by_max[k - 1], by_max[k]) << k;
  for (std::size_t k = 1; k < by_min.size(); ++k) EXPECT_LE(by_min[k - 1], by_min[k]) << k;
  EXPECT_LT(by_min.front(), *std::min_element(by_max.begin(), by_max.end()));
}

TEST(RankOrder, AnythingButMaxOrMinIsRefusedNamingTheKey) {
  const PluginLoader loader{LoaderOptions{}};
  const Config config =
      Config::load_file(kConfigs + "pentagon_auto.yaml", {"stages.contacts.rank.order=least"});
  try {
    Pipeline pipeline(config, loader);
    ADD_FAILURE() << "order: least was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stages.contacts.rank.order"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("expected max"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit
