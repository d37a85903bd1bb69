// make_selection_context (core/pipeline/src/contact_ranking.cpp): reachable takes the ranking
// distributor's forces from score when it checks the candidate that score planned last (as the
// triple search does for each further finger order) instead of planning it again, and answers
// exactly as a context that never scored it.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../../support/paper_example.hpp"
#include "../../support/plugin_defaults.hpp"
#include "graspkit/pipeline/contact_ranking.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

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

}  // namespace
}  // namespace graspkit
