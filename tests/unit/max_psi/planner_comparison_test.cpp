// All four force planners on the same problems, through their plugin interfaces with default
// parameters: the paper's example, 200 seeded random grasps (50 under AddressSanitizer), and
// grasps without force closure.
// Prints the Psi-gain table of docs/planners.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../../support/paper_example.hpp"
#include "../../support/random_grasps.hpp"
#include "../../support/sanitizer.hpp"
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"

namespace graspkit {
namespace {

const char* const kPlanners[] = {"pinv_polygon", "exact_max_psi", "nlopt_max_psi", "ipopt_max_psi"};
constexpr int kPinv = 0, kExact = 1;

// Random grasps: 200, the first 50 of the same seeded sequence under AddressSanitizer. Each grasp
// runs all four planners (Ipopt about 5 ms of it, ten times that under ASan), which made this the
// longest test of the asan run; ASan looks for memory errors, which 50 grasps exercise as 200 do,
// while the agreement statistics (and the printed Psi-gain table of docs/planners.md) come from the
// default build's 200. The force-closure threshold scales with the count (more than a quarter; 90
// of 200 are).
constexpr int kGrasps = test::kSanitized ? 50 : 200;

// The paper's closed-form optimum (finger 2 at f_max binds): 2 sin(0.25) sqrt(5 / 4.2e5) +
// 2 (0.25 - sin 0.25)(0.012 + 0.0137).
constexpr double kPaperPsi = 0.0018406860095823748;

std::shared_ptr<ForceDistributor> make(
    const PluginLoader& loader, const std::string& name,
    const std::vector<std::pair<std::string, ParamValue>>& set = {}) {
  Params params;
  for (const ParamInfo& p : loader.load_class(name).params) params.set(p.name, parse_default(p));
  for (const auto& [key, value] : set) params.set(key, value);
  return loader.create<ForceDistributor>(name, params);
}

ContactSet contact_set(const mechanics::PlanarContacts& c) {
  ContactSet set;
  for (int i = 0; i < 3; ++i) {
    set.contacts.push_back({Eigen::Vector3d(c.p_OC[i].x(), c.p_OC[i].y(), 0.0),
                            Eigen::Vector3d(c.n_hat[i].x(), c.n_hat[i].y(), 0.0)});
  }
  return set;
}

double psi_of(const GraspProblem& problem, const ContactSet& contacts, const ForcePlan& plan) {
  const MaxPsiSetup setup = max_psi_setup(problem, contacts, 1e-300);
  mechanics::ForceVector f;
  for (int i = 0; i < 3; ++i) {
    f(2 * i) = plan.normal_n[i];
    f(2 * i + 1) = plan.tangential_n[i];
  }
  return mechanics::psi_of(setup.problem, f);
}

class PlannerComparison : public ::testing::Test {
 protected:
  void SetUp() override {
    LoaderOptions options;
    options.use_environment = false;
    loader_ = std::make_unique<PluginLoader>(options);
    for (const char* name : kPlanners) planners_.push_back(make(*loader_, name));
  }
  std::unique_ptr<PluginLoader> loader_;
  std::vector<std::shared_ptr<ForceDistributor>> planners_;
  GraspProblem problem_;  // defaults: the paper's mu 0.5, f_max 5 N, phi 0.25, r 12 mm, k_e 4.2e5
};

TEST_F(PlannerComparison, PaperExampleEveryMaxPsiPlannerReachesEq16) {
  const ContactSet set = contact_set(test::paper_contacts());
  for (std::size_t k = 0; k < planners_.size(); ++k) {
    const ForcePlan plan = planners_[k]->distribute(problem_, set);
    ASSERT_EQ(plan.status, StageStatus::kOk) << kPlanners[k] << ": " << plan.reason;
    // Eq. 16 (pinv_polygon with Eq. 14) attains the optimum here, so all four reach it.
    EXPECT_GE(psi_of(problem_, set, plan), kPaperPsi * (1 - 1e-9)) << kPlanners[k];
  }
}

TEST_F(PlannerComparison, RandomGraspsAgreeAndNeverLoseToThePapersMethod) {
  const auto grasps = test::random_grasps(kGrasps, 424242);
  auto pinv_eq14_only = make(*loader_, "pinv_polygon", {{"fallback", std::string("none")}});
  std::vector<int> solved(planners_.size(), 0);
  int force_closure = 0, eq14_infeasible_but_optimal = 0;
  std::vector<double> gain_over_pinv;
  for (const auto& grasp : grasps) {
    const ContactSet set = contact_set(grasp);
    std::vector<ForcePlan> plans;
    for (auto& planner : planners_) plans.push_back(planner->distribute(problem_, set));
    for (std::size_t k = 0; k < plans.size(); ++k) solved[k] += plans[k].status == StageStatus::kOk;
    const bool exact_ok = plans[kExact].status == StageStatus::kOk;
    // Feasibility is a property of the problem (force closure), not of the solver.
    for (std::size_t k = 1; k < plans.size(); ++k) {
      EXPECT_EQ(plans[k].status == StageStatus::kOk, exact_ok)
          << kPlanners[k] << ": " << plans[k].reason << " / exact: " << plans[kExact].reason;
      if (plans[k].status != StageStatus::kOk) {
        EXPECT_FALSE(plans[k].reason.empty()) << kPlanners[k];
      }
    }
    if (!exact_ok) continue;
    ++force_closure;
    const double best = psi_of(problem_, set, plans[kExact]);
    for (std::size_t k = 1; k < plans.size(); ++k) {
      if (plans[k].status != StageStatus::kOk) continue;
      // Constraints to 1e-9 (fill_force_plan's check, reported in the diagnostics).
      EXPECT_LE(plans[k].diagnostics.at("equilibrium_residual_rel"), 1e-9) << kPlanners[k];
      EXPECT_LE(plans[k].diagnostics.at("friction_violation_n"), 1e-9 * 5.0) << kPlanners[k];
      EXPECT_LE(plans[k].diagnostics.at("bound_violation_n"), 1e-9 * 5.0) << kPlanners[k];
      // The same convex problem: the same optimal Psi to 1e-6 relative.
      EXPECT_NEAR(psi_of(problem_, set, plans[k]), best, 1e-6 * best) << kPlanners[k];
    }
    if (plans[kPinv].status == StageStatus::kOk) {
      const double paper = psi_of(problem_, set, plans[kPinv]);
      // pinv_polygon's plan is feasible for the max-Psi problem whenever its smallest n_i is at
      // least n_min (0.01 N), so the optimum cannot be below it.
      if (*std::min_element(plans[kPinv].normal_n.begin(), plans[kPinv].normal_n.end()) >= 0.01) {
        EXPECT_GE(best, paper * (1 - 1e-12));
      }
      gain_over_pinv.push_back(best / paper - 1);
    }
    if (pinv_eq14_only->distribute(problem_, set).status != StageStatus::kOk) {
      ++eq14_infeasible_but_optimal;
    }
  }
  std::sort(gain_over_pinv.begin(), gain_over_pinv.end());
  ASSERT_FALSE(gain_over_pinv.empty());
  std::printf("random grasps: %d, with force closure: %d\n", kGrasps, force_closure);
  for (std::size_t k = 0; k < planners_.size(); ++k) {
    std::printf("  %-14s solves %3d / %d (%.0f %% of the force-closure ones)\n", kPlanners[k],
                solved[k], kGrasps, 100.0 * solved[k] / force_closure);
  }
  std::printf(
      "  Psi gain of the optimum over pinv_polygon (defaults): median %.1f %%, min %.2g %%, "
      "max %.1f %% (n = %zu)\n",
      100 * gain_over_pinv[gain_over_pinv.size() / 2], 100 * gain_over_pinv.front(),
      100 * gain_over_pinv.back(), gain_over_pinv.size());
  std::printf("  Eq. 14 infeasible (pinv_polygon, fallback none) but an optimum exists: %d\n",
              eq14_infeasible_but_optimal);
  RecordProperty("force_closure", force_closure);
  RecordProperty("eq14_infeasible_but_optimal", eq14_infeasible_but_optimal);
  EXPECT_GT(eq14_infeasible_but_optimal, 0);
  EXPECT_GT(force_closure, kGrasps / 4);
}

TEST_F(PlannerComparison, NoForceClosureIsInfeasibleForAll) {
  mechanics::PlanarContacts one_side;  // three normals +y: nothing balances the y force
  one_side.p_OC = {Eigen::Vector2d(-0.02, 0), Eigen::Vector2d(0, 0), Eigen::Vector2d(0.02, 0)};
  one_side.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)};
  const ContactSet set = contact_set(one_side);
  for (std::size_t k = 0; k < planners_.size(); ++k) {
    const ForcePlan plan = planners_[k]->distribute(problem_, set);
    EXPECT_NE(plan.status, StageStatus::kOk) << kPlanners[k];
    EXPECT_FALSE(plan.reason.empty()) << kPlanners[k];
  }
}

}  // namespace
}  // namespace graspkit
