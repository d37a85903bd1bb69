// Every host check trips on a plugin that breaks it (tests/fixtures/plugins/contract_breakers.cpp):
// the paper's config with one stage replaced by a contract_* plugin and its `breaks:` mode gives
// a plan that is not feasible, the stage's status failed, and a reason naming the plugin, its
// library and the rule. `breaks: none` keeps the contract and the plan stays feasible.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "graspkit/execution/execution.hpp"
#include "graspkit/pipeline/pipeline.hpp"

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
