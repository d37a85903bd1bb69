// Every host check trips on a plugin that breaks it (tests/fixtures/plugins/contract_breakers.cpp):
// the paper's config with one stage replaced by a contract_* plugin and its `breaks:` mode gives
// a plan that is not feasible, the stage's status failed, and a reason naming the plugin, its
// library and the rule. `breaks: none` keeps the contract and the plan stays feasible.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "graspkit/execution/execution.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

struct BrokenStage {
  const char* stage;
  const char* plugin;
  const char* breaks;
  const char* condition;  // what the reason must say after the plugin's name
};

constexpr BrokenStage kBrokenStages[] = {
    {"contacts", "contract_contacts", "off_object", "candidate 1: contact 2 at"},
    {"contacts", "contract_contacts", "nan_point", "contact 1 point (nan,"},
    {"contacts", "contract_contacts", "long_normal", "contact 3 normal has length 1.1, not 1"},
    {"contacts", "contract_contacts", "missing_contact",
     "candidate 1 has 2 contacts for the hand's 3 fingers"},
    {"contacts", "contract_contacts", "labels", "has 1 labels for 3 contacts"},
    {"forces", "contract_forces", "negative", "contact 2 normal force -0.5 N is negative"},
    {"forces", "contract_forces", "nan", "contact 1 normal force nan N is not finite"},
    {"forces", "contract_forces", "short", "normal_n has 2 entries for 3 contacts"},
    {"forces", "contract_forces", "above_f_max", "contact 3 normal force 6 N is above f_max = 5 N"},
    {"forces", "contract_forces", "outside_cone", "contact 1 is outside its friction cone"},
    {"forces", "contract_forces", "unbalanced", "the forces are not in equilibrium"},
    {"forces", "contract_forces", "vector", "contact 1 force_O_n"},
    {"index", "contract_index", "nan", "primary scalar score = nan is not finite"},
    {"index", "contract_index", "inf", "primary scalar score = inf is not finite"},
    {"index", "contract_index", "no_primary", "names no primary scalar"},
    {"index", "contract_index", "short_per_contact", "per-contact 'share' has 2 values for 3"},
    // Against its declaration (kOutputs, IndexEvaluator 1.2):
    {"index", "contract_index", "undeclared_scalar",
     "reports scalar 'bonus', which its outputs (kOutputs) do not declare"},
    {"index", "contract_index", "undeclared_per_contact",
     "reports per-contact 'extra', which its outputs (kOutputs) do not declare"},
    {"index", "contract_index", "other_primary",
     "names 'spare' as its primary scalar, but declares 'score' as the primary"},
    {"ik", "contract_ik", "fk", "finger 1: forward kinematics of the returned angles"},
    {"ik", "contract_ik", "limits", "finger 1 joint 'f1_flexion1' angle"},
    {"ik", "contract_ik", "size", "returned 8 joint angles for a hand with 9 joints"},
    {"ik", "contract_ik", "unreachable", "status ok, but finger 3 is marked unreachable"},
};

Config paper_with(const std::string& stage, const std::string& plugin, const std::string& breaks,
                  std::vector<std::string> overrides = {}) {
  overrides.push_back("stages." + stage + "={plugin: " + plugin + ", with: {breaks: " + breaks +
                      "}}");
  return Config::load_file(GRASPKIT_SOURCE_DIR "/configs/paper_pentagon.yaml", overrides);
}

// The paper config names no plugin_paths: one loader, with the fixture folder, serves every case.
const PluginLoader& fixture_loader() {
  static const PluginLoader loader([] {
    LoaderOptions options;
    options.config_paths.push_back(GRASPKIT_FIXTURE_CONTRACT_DIR);
    return options;
  }());
  return loader;
}

StageStatus stage_status(const PlanResult& plan, const std::string& stage) {
  if (stage == "contacts") return plan.selection.status;
  if (stage == "forces") return plan.forces.status;
  if (stage == "index") return plan.index ? plan.index->status : StageStatus::kOk;
  return plan.ik ? plan.ik->status : StageStatus::kOk;
}

TEST(ContractPlugins, EveryBrokenRuleFailsThePlanNamingThePlugin) {
  for (const BrokenStage& b : kBrokenStages) {
    SCOPED_TRACE(std::string(b.plugin) + " breaks " + b.breaks);
    const Config config = paper_with(b.stage, b.plugin, b.breaks);
    const PlanResult plan = Pipeline(config, fixture_loader()).plan();
    EXPECT_FALSE(plan.feasible);
    EXPECT_EQ(stage_status(plan, b.stage), StageStatus::kFailed);
    EXPECT_THAT(plan.reason, HasSubstr(std::string(b.stage) + " plugin '" + b.plugin +
                                       "' (graspkit_fixture_contract.so): "));
    EXPECT_THAT(plan.reason, HasSubstr(b.condition));
  }
}

TEST(ContractPlugins, KeepingTheContractPlansAsBefore) {
  for (const char* stage : {"contacts", "forces", "index"}) {
    SCOPED_TRACE(stage);
    const std::string plugin = std::string("contract_") + stage;
    // Edge midpoints are out of the hand's reach at the paper's palm pose: planned without it.
    const Config config =
        paper_with(stage, plugin, "none", {"hand=null", "stages.ik=null", "stages.actuator=null"});
    const PlanResult plan = Pipeline(config, fixture_loader()).plan();
    EXPECT_TRUE(plan.feasible) << plan.reason;
  }
}

// contract_index declares its outputs: the plan carries them (the stage's StageInfo), the table
// and the JSON print each value with its unit, and the JSON's index.units/primary_better say
// what was declared. contact_margin's psi, also declared, is "m rad".
TEST(ContractPlugins, DeclaredOutputsGiveTheUnitsOfTheReport) {
  const Config config = paper_with("index", "contract_index", "none",
                                   {"hand=null", "stages.ik=null", "stages.actuator=null"});
  const PlanResult plan = Pipeline(config, fixture_loader()).plan();
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const auto index = std::find_if(plan.stages.begin(), plan.stages.end(),
                                  [](const StageInfo& s) { return s.stage == "index"; });
  ASSERT_NE(index, plan.stages.end());
  ASSERT_EQ(index->outputs.size(), 3u);
  EXPECT_EQ(index->outputs[0].name, "score");
  EXPECT_TRUE(index->outputs[0].primary);
  EXPECT_EQ(index->outputs[0].better, Better::kSmaller);
  const std::string table = plan_table(plan);
  EXPECT_THAT(table, HasSubstr("index  score = 1 [N]\n"));
  EXPECT_THAT(table, HasSubstr("  share [1]  1 1 1\n"));
  const auto json = nlohmann::json::parse(plan_json(plan, "test"));
  EXPECT_EQ(json["index"]["units"], nlohmann::json({{"score", "N"}, {"share", "1"}}));
  EXPECT_EQ(json["index"]["primary_better"], "smaller");

  const PlanResult psi =
      Pipeline(Config::load_file(GRASPKIT_SOURCE_DIR "/configs/paper_pentagon.yaml",
                                 {"hand=null", "stages.ik=null", "stages.actuator=null"}),
               fixture_loader())
          .plan();
  ASSERT_TRUE(psi.feasible) << psi.reason;
  EXPECT_THAT(plan_table(psi), HasSubstr("index  psi = 0.00184069 [m rad]  psi_finger = 2 [1]"));
}

// A ranking by the declared primary takes its direction when `order:` is not given: score is
// smaller-is-better, so the selector ranks by -score, as with `order: min`; `order: max` still
// overrides it. The constant score 1 N gives candidate scores of exactly -1 and +1.
TEST(ContractPlugins, RankOrderDefaultsToTheDeclaredDirection) {
  const auto ranked = [](std::vector<std::string> overrides) {
    overrides.insert(overrides.end(), {"hand=null", "stages.ik=null", "stages.actuator=null",
                                       "stages.contacts.rank.index={plugin: contract_index}",
                                       "stages.contacts.rank.scalar=score"});
    return Pipeline(Config::load_file(GRASPKIT_SOURCE_DIR "/configs/pentagon_auto.yaml", overrides),
                    fixture_loader())
        .plan();
  };
  const PlanResult by_default = ranked({});
  ASSERT_TRUE(by_default.feasible) << by_default.reason;
  EXPECT_EQ(by_default.selection.score_name, "-score (order: min; pinv_polygon + contract_index)");
  EXPECT_EQ(by_default.selection.candidates.front().score, -1.0);
  const PlanResult max = ranked({"stages.contacts.rank.order=max"});
  ASSERT_TRUE(max.feasible) << max.reason;
  EXPECT_EQ(max.selection.score_name, "score (pinv_polygon + contract_index)");
  EXPECT_EQ(max.selection.candidates.front().score, 1.0);
  // contact_margin declares psi larger-is-better: the default ranking is unchanged.
  const PlanResult psi =
      Pipeline(Config::load_file(GRASPKIT_SOURCE_DIR "/configs/pentagon_auto.yaml",
                                 {"hand=null", "stages.ik=null", "stages.actuator=null"}),
               fixture_loader())
          .plan();
  ASSERT_TRUE(psi.feasible) << psi.reason;
  EXPECT_EQ(psi.selection.score_name, "psi (pinv_polygon + contact_margin)");
}

TEST(ContractPlugins, AnActuatorReportThatBreaksTheContractFailsTheExecution) {
  struct BrokenReport {
    const char* breaks;
    const char* condition;
  };
  for (const BrokenReport& b : {BrokenReport{"none", ""},
                                BrokenReport{"nan", "'final_position_error_m' = nan is not finite"},
                                BrokenReport{"unnamed", "report field 3 has no name"},
                                BrokenReport{"twice", "report field 'converged' appears twice"}}) {
    SCOPED_TRACE(b.breaks);
    const Config config = paper_with("actuator", "contract_actuator", b.breaks);
    const Pipeline pipeline(config, fixture_loader());
    const PlanResult plan = pipeline.plan();
    ASSERT_TRUE(plan.feasible) << plan.reason;
    const ExecutionResult run = execute_plan(plan, *pipeline.actuator(), "contract_actuator",
                                             execution_options(config), {}, "test");
    if (std::string(b.breaks) == "none") {
      EXPECT_EQ(run.status, StageStatus::kOk) << run.reason;
      continue;
    }
    EXPECT_EQ(run.status, StageStatus::kFailed);
    EXPECT_THAT(run.reason,
                HasSubstr("actuator plugin 'contract_actuator' (graspkit_fixture_contract.so): "));
    EXPECT_THAT(run.reason, HasSubstr(b.condition));
  }
}

}  // namespace
}  // namespace graspkit
