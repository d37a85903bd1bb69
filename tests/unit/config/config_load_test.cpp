// Loading YAML configs: syntax errors, duplicate keys and --set overrides, each with the exact
// place in the message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graspkit/config/config.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Config::load_string(yaml, "test.yaml", "/tmp", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

TEST(ConfigLoad, InvalidYamlNamesLineAndColumn) {
  EXPECT_THAT(error_of("grasp:\n  friction: [0.5\nstages: {}\n"), StartsWith("test.yaml:3:"));
  EXPECT_THAT(error_of("grasp:\n  friction: [0.5\nstages: {}\n"), HasSubstr("invalid YAML"));
}

TEST(ConfigLoad, UnterminatedQuoteIsAnError) {
  // yaml-cpp alone accepts this, swallowing the rest of the file into one string.
  EXPECT_EQ(error_of("grasp:\n  name: \"abc\nstages: {}\n"),
            "test.yaml:2:9: invalid YAML: this quoted string is never closed");
  EXPECT_THAT(error_of("a: [x, 'it''s\n"), StartsWith("test.yaml:1:8: invalid YAML"));
}

TEST(ConfigLoad, ApostrophesAndQuotesInsideValuesAreFine) {
  const Config config = Config::load_string(
      "# it's a comment\na: it's plain\nb: \"say \\\"hi\\\"\"\nc: 'don''t'\nd: x # don't\n",
      "t.yaml", "/tmp");
  EXPECT_EQ(config.root()["a"].as<std::string>(), "it's plain");
  EXPECT_EQ(config.root()["b"].as<std::string>(), "say \"hi\"");
  EXPECT_EQ(config.root()["c"].as<std::string>(), "don't");
  EXPECT_EQ(config.root()["d"].as<std::string>(), "x");
}

TEST(ConfigLoad, DuplicateKeyIsAnErrorAtTheSecondOccurrence) {
  const std::string message = error_of("grasp:\n  friction: 0.5\n  f_max: 5\n  friction: 0.7\n");
  EXPECT_THAT(message, StartsWith("test.yaml:4:3: grasp.friction: duplicate key"));
  EXPECT_THAT(message, HasSubstr("first defined at line 2"));
}

TEST(ConfigLoad, DuplicateKeyInsideAListIsFound) {
  EXPECT_THAT(error_of("plugin_paths: []\nstages:\n  x:\n    - {a: 1, a: 2}\n"),
              StartsWith("test.yaml:4:14: stages.x[0].a: duplicate key"));
}

TEST(ConfigLoad, TopLevelMustBeAMapping) {
  EXPECT_THAT(error_of("- a\n- b\n"), HasSubstr("must be a mapping"));
}

TEST(ConfigLoad, SetOverridesAnExistingKeyWithAYamlValue) {
  const Config config =
      Config::load_string("grasp:\n  friction: 0.5\n", "t.yaml", "/tmp", {"grasp.friction=0.7"});
  EXPECT_EQ(config.root()["grasp"]["friction"].as<double>(), 0.7);
}

TEST(ConfigLoad, SetCreatesMissingMappingsAndParsesStructuredValues) {
  const Config config = Config::load_string("grasp: {}\n", "t.yaml", "/tmp",
                                            {"stages.contacts.with.points=[[1, 2], [3, 4]]"});
  const YAML::Node points = config.root()["stages"]["contacts"]["with"]["points"];
  ASSERT_TRUE(points.IsSequence());
  EXPECT_EQ(points[1][0].as<double>(), 3.0);
}

TEST(ConfigLoad, SetIntoAScalarIsAnError) {
  EXPECT_THAT(error_of("grasp:\n  friction: 0.5\n", {"grasp.friction.x=1"}),
              HasSubstr("--set grasp.friction.x=1: 'grasp.friction' is not a mapping"));
}

TEST(ConfigLoad, SetWithoutEqualsIsAnError) {
  EXPECT_THAT(error_of("grasp: {}\n", {"grasp.friction"}),
              HasSubstr("--set grasp.friction: expected KEY=VALUE"));
}

TEST(ConfigLoad, SetWithBadYamlNamesTheOverride) {
  EXPECT_THAT(error_of("grasp: {}\n", {"grasp.friction=[1"}),
              StartsWith("--set grasp.friction=[1:"));
}

TEST(ConfigLoad, WhereNamesTheOverrideForOverriddenKeys) {
  const Config config =
      Config::load_string("grasp:\n  friction: 0.5\n  f_max: 5\n", "t.yaml", "/tmp",
                          {"grasp.friction=0.7"});
  EXPECT_EQ(config.where(config.root()["grasp"]["friction"], "grasp.friction"),
            "--set grasp.friction=0.7");
  EXPECT_EQ(config.where(config.root()["grasp"]["f_max"], "grasp.f_max"), "t.yaml:3:10");
}

TEST(ConfigLoad, RelativePathsResolveAgainstTheConfigFolder) {
  const Config config = Config::load_string("{}", "t.yaml", "/data/configs");
  EXPECT_EQ(config.resolve_path("../plugins"), "/data/plugins");
  EXPECT_EQ(config.resolve_path("/abs/x"), "/abs/x");
}

TEST(ConfigLoad, MissingFileIsAnError) {
  try {
    Config::load_file("/nonexistent/graspkit.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/graspkit.yaml: cannot open config file");
  }
}

}  // namespace
}  // namespace graspkit
