// Binding `with:` blocks to declared parameters: each kind of error names file:line:column and
// the key path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graspkit/host/param_binding.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr ParamDecl kDecls[] = {
    {.name = "gain",
     .type = ParamType::kDouble,
     .default_yaml = "1.0",
     .unit = "N",
     .min = 0.0,
     .max = 10.0},
    {.name = "mode", .type = ParamType::kString, .default_yaml = "plain", .choices = "plain|fancy"},
    {.name = "verbose", .type = ParamType::kBool, .default_yaml = "false"},
    {.name = "repeat", .type = ParamType::kInt, .default_yaml = "1", .min = 1, .max = 5},
    {.name = "points", .type = ParamType::kMatrix, .default_yaml = "[]"},
    {.name = "label", .type = ParamType::kString, .default_yaml = nullptr, .doc = "a name"},
};

Params bind(const std::string& yaml) {
  const Config config = Config::load_string(yaml, "p.yaml", "/tmp");
  return bind_params(param_infos(kDecls), config.root()["with"], config, "stages.x.with");
}

std::string error_of(const std::string& yaml) {
  try {
    bind(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

TEST(ParamBinding, DefaultsFillWhatIsNotGiven) {
  const Params p = bind("with:\n  label: a\n  gain: 2.5\n");
  EXPECT_EQ(p.get_double("gain"), 2.5);
  EXPECT_EQ(p.get_string("mode"), "plain");
  EXPECT_FALSE(p.get_bool("verbose"));
  EXPECT_EQ(p.get_int("repeat"), 1);
  EXPECT_TRUE(p.get_matrix("points").empty());
  EXPECT_EQ(p.get_string("label"), "a");
}

TEST(ParamBinding, UnknownKeySuggestsTheCloseName) {
  const std::string message = error_of("with:\n  label: a\n  gian: 2\n");
  EXPECT_THAT(message,
              StartsWith("p.yaml:3:3: stages.x.with.gian: unknown key (did you mean 'gain'?)"));
  EXPECT_THAT(message, HasSubstr("known: gain, mode, verbose, repeat, points, label"));
}

TEST(ParamBinding, WrongTypeNamesTheValue) {
  EXPECT_THAT(
      error_of("with:\n  label: a\n  verbose: maybe\n"),
      StartsWith("p.yaml:3:12: stages.x.with.verbose: expected true or false, got 'maybe'"));
  EXPECT_THAT(error_of("with:\n  label: a\n  gain: [1]\n"),
              StartsWith("p.yaml:3:9: stages.x.with.gain: expected a number, got a list"));
  EXPECT_THAT(error_of("with:\n  label: a\n  repeat: 2.5\n"),
              StartsWith("p.yaml:3:11: stages.x.with.repeat: expected an integer, got '2.5'"));
}

TEST(ParamBinding, OutOfRangeNamesTheRangeAndUnit) {
  EXPECT_THAT(error_of("with:\n  label: a\n  gain: 12\n"),
              StartsWith("p.yaml:3:9: stages.x.with.gain: value 12 is out of range [0, 10] N"));
  EXPECT_THAT(error_of("with:\n  label: a\n  repeat: 0\n"),
              StartsWith("p.yaml:3:11: stages.x.with.repeat: value 0 is out of range [1, 5]"));
}

TEST(ParamBinding, ChoicesAreEnforcedWithSuggestion) {
  EXPECT_THAT(error_of("with:\n  label: a\n  mode: fancie\n"),
              StartsWith("p.yaml:3:9: stages.x.with.mode: 'fancie' is not one of plain|fancy "
                         "(did you mean 'fancy'?)"));
}

TEST(ParamBinding, MatrixElementsAreLocatedExactly) {
  EXPECT_THAT(error_of("with:\n  label: a\n  points: [[1, 2], [3, x]]\n"),
              StartsWith("p.yaml:3:24: stages.x.with.points: expected a number, got 'x'"));
}

TEST(ParamBinding, MissingRequiredPointsAtTheBlock) {
  EXPECT_THAT(
      error_of("with:\n  gain: 1\n"),
      StartsWith("p.yaml:2:3: stages.x.with.label: missing required string parameter (a name)"));
}

TEST(ParamBinding, WithMustBeAMapping) {
  EXPECT_THAT(
      error_of("with: [1, 2]\n"),
      StartsWith("p.yaml:1:7: stages.x.with: expected a mapping of parameters, got a list"));
}

TEST(ParamBinding, DefaultsOfDeclarationsParse) {
  for (const ParamInfo& p : param_infos(kDecls)) {
    if (p.default_yaml) {
      EXPECT_NO_THROW(parse_default(p)) << p.name;
    }
  }
  ParamInfo broken = ParamInfo::from_decl(kDecls[0]);
  broken.default_yaml = "eleven";
  EXPECT_THROW(parse_default(broken), std::invalid_argument);
}

// concat_params and with_doc (graspkit/params.hpp) join tables in order and change one doc only,
// at compile time (the triple-based selectors' tables are built this way).
constexpr ParamDecl kFirst[] = {{.name = "a", .doc = "first"}};
constexpr auto kJoined = concat_params(
    kFirst, with_doc(std::to_array<ParamDecl>({{.name = "b"}, {.name = "c"}}), "c", "third"));
static_assert(kJoined.size() == 3);
static_assert(std::string_view(kJoined[0].name) == "a" &&
              std::string_view(kJoined[0].doc) == "first");
static_assert(std::string_view(kJoined[1].name) == "b" && std::string_view(kJoined[1].doc).empty());
static_assert(std::string_view(kJoined[2].name) == "c" &&
              std::string_view(kJoined[2].doc) == "third");

TEST(ParamBinding, JoinedTablesBindLikeOne) {
  const std::vector<ParamInfo> infos = param_infos(kJoined);
  ASSERT_EQ(infos.size(), 3u);
  EXPECT_EQ(infos[2].doc, "third");
  EXPECT_THROW((void)with_doc(std::to_array<ParamDecl>({{.name = "b"}}), "x", ""),
               std::invalid_argument);
}

}  // namespace
}  // namespace graspkit
