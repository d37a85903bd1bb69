// Building a pipeline from a config: sections, stages and plugins, with exact locations.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/config/problem_config.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Fixture plugins are found through plugin_paths, relative to the config's folder.
std::string with_fixtures(const std::string& body) {
  return "plugin_paths: [" + std::string(GRASPKIT_FIXTURE_PLUGIN_DIR) + "]\n" + body;
}

const char* kStages =
    "stages:\n"
    "  contacts: {plugin: fixed, with: {points: [[0.01, 0], [-0.01, 0]], normals: [[-1, 0], [1, 0]]}}\n"
    "  forces: {plugin: echo_forces, with: {gain: 2}}\n";

Config load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return Config::load_string(yaml, "c.yaml", "/tmp", overrides);
}

template <class Error>
std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    const Config config = load(yaml, overrides);
    const PluginLoader loader(loader_options(config));
    Pipeline pipeline(config, loader);
    pipeline.plan();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << yaml;
  return "";
}

TEST(PipelineConfig, RunsAConfiguredPipeline) {
  const Config config = load(with_fixtures(kStages));
  const PluginLoader loader(loader_options(config));
  const PlanResult result = Pipeline(config, loader).plan();
  ASSERT_TRUE(result.feasible) << result.reason;
  ASSERT_EQ(result.forces.normal_n.size(), 2u);
  EXPECT_EQ(result.forces.normal_n[0], 2.0);
  // Eq. 9 by hand: dr = sqrt(2 / 4.2e5) = 2.18218e-3 m; target = p - (r - dr) n
  //   = 0.01 - (0.012 - 0.00218218) * (-1) = 0.01981782 m.
  EXPECT_NEAR(result.fingertip_targets_O[0].x(), 0.01 + (0.012 - std::sqrt(2.0 / 4.2e5)), 1e-15);
  EXPECT_NEAR(result.deformation_m[0], 2.1821789e-3, 1e-9);
  EXPECT_EQ(result.stages.size(), 2u);
  EXPECT_EQ(result.stages[1].params.get_double("gain"), 2.0);
}

TEST(PipelineConfig, UnknownSectionSuggests) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(std::string("grsp: {}\n") + kStages)),
              StartsWith("c.yaml:2:1: grsp: unknown section (did you mean 'grasp'?)"));
}

TEST(PipelineConfig, ProblemKeysAreCheckedLikePluginParameters) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(std::string("grasp: {friction: -1}\n") + kStages)),
              StartsWith("c.yaml:2:19: grasp.friction: value -1 is out of range [0, 10]"));
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(std::string("fingertip: {raduis: 1}\n") + kStages)),
              HasSubstr("fingertip.raduis: unknown key (did you mean 'radius'?)"));
}

TEST(PipelineConfig, PolygonMustBeConvexAndCounterClockwise) {
  const std::string clockwise = "object: {prism: {height: 0.1, polygon: [[0, 0], [0, 1], [1, 1], [1, 0]]}}\n";
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(clockwise + kStages)),
              HasSubstr("object.prism.polygon[1]: the polygon must be convex and counter-clockwise"));
  const std::string short_row = "object: {prism: {height: 0.1, polygon: [[0, 0], [1], [1, 1]]}}\n";
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(short_row + kStages)),
              HasSubstr("object.prism.polygon[1]: a vertex is [x, y] (2 numbers), got 1"));
}

TEST(PipelineConfig, UnknownStageSuggests) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(std::string(kStages) + "  indx: {plugin: x}\n")),
              StartsWith("c.yaml:5:3: stages.indx: unknown stage (did you mean 'index'?)"));
}

TEST(PipelineConfig, MissingRequiredStage) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures("stages:\n  forces: {plugin: echo_forces}\n")),
              HasSubstr("stages.contacts: missing required stage (a graspkit.ContactSelector plugin)"));
}

TEST(PipelineConfig, UnknownPluginIsAPluginErrorWithTheConfigLocation) {
  const std::string message = error_of<PluginError>(
      with_fixtures(std::string(kStages) + "  index: {plugin: echo_forcs}\n"));
  EXPECT_THAT(message, StartsWith("c.yaml:5:19: stages.index.plugin: no plugin named 'echo_forcs' "
                                  "(did you mean 'echo_forces'?)"));
}

TEST(PipelineConfig, PluginOfTheWrongInterfaceForTheStage) {
  EXPECT_THAT(error_of<PluginError>(with_fixtures(std::string(kStages) + "  index: {plugin: fixed}\n")),
              HasSubstr("'fixed' is a graspkit.ContactSelector, but stage 'index' needs a "
                        "graspkit.IndexEvaluator (available: throws_on_call"));
}

TEST(PipelineConfig, PluginParameterErrorsPointIntoWith) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(kStages), {"stages.forces.with.gain=11"}),
              StartsWith("--set stages.forces.with.gain=11: stages.forces.with.gain: value 11 is "
                         "out of range [0, 10] N"));
  EXPECT_THAT(
      error_of<ConfigError>(with_fixtures(
          "stages:\n  contacts: {plugin: shape_checked, with: {corner: [1, 2, 3]}}\n"
          "  forces: {plugin: echo_forces}\n")),
      StartsWith("c.yaml:3:52: stages.contacts.with.corner: needs exactly 2 numbers"));
}

TEST(PipelineConfig, FixedContactsRejectMismatchedRows) {
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(kStages), {"stages.contacts.with.normals=[[1, 0]]"}),
              HasSubstr("stages.contacts.with.normals: has 1 rows but points has 2"));
  EXPECT_THAT(error_of<ConfigError>(with_fixtures(kStages),
                                    {"stages.contacts.with.normals=[[0, 0], [1, 0]]"}),
              HasSubstr("stages.contacts.with.normals: row 0 has zero length"));
}

TEST(PipelineConfig, PluginThatThrowsDuringAStageIsNamed) {
  EXPECT_THAT(error_of<PluginError>(with_fixtures(std::string(kStages) + "  index: {plugin: throws_on_call}\n")),
              HasSubstr("plugin 'throws_on_call' (stage index) threw: boom from evaluate"));
}

TEST(PipelineConfig, InfeasibleContactsAreAResultNotAnError) {
  const Config config = load(with_fixtures(
      "stages:\n  contacts: {plugin: needs_label, with: {label: nope}}\n"
      "  forces: {plugin: echo_forces}\n"));
  const PluginLoader loader(loader_options(config));
  const PlanResult result = Pipeline(config, loader).plan();
  EXPECT_FALSE(result.feasible);
  EXPECT_EQ(result.reason, "contacts: label nope");
}

}  // namespace
}  // namespace graspkit
