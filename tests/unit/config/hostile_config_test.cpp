// Hostile but fair configs (issue 14): each case crashed, hung or was silently misread before;
// each is now one clear error naming the place.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>

#include "../../support/temp_dir.hpp"
#include "graspkit/config/config.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/config/problem_config.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string load_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Config::load_string(yaml, "h.yaml", "/tmp", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

std::string problem_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    problem_from_config(Config::load_string(yaml, "h.yaml", "/tmp", overrides));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

std::string file_error(const std::filesystem::path& file) {
  try {
    Config::load_file(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for " << file;
  return "";
}

const char* kPrism = "object: {prism: {height: 0.1, polygon: [[0, 0], [0.05, 0], [0, 0.05]]}}\n";

// Was a stack overflow (segfault) in the duplicate-key walk, which followed the alias forever.
TEST(HostileConfig, SelfReferentialAliasIsAnError) {
  EXPECT_THAT(load_error("loop: &a [*a]\n"),
              AllOf(StartsWith("h.yaml:1:"), HasSubstr("alias refers to a node that contains it")));
  EXPECT_THAT(load_error("a: &m {b: [1, {c: *m}]}\n"), HasSubstr("self-referential alias"));
  EXPECT_THAT(load_error("{}", {"x=&a [*a]"}),
              AllOf(StartsWith("--set x=&a [*a]"), HasSubstr("self-referential alias")));
}

// "Billion laughs": 6 levels of 10 aliases are 10^6 nodes to every walk (was minutes).
TEST(HostileConfig, AliasBombIsRefusedQuickly) {
  std::string yaml = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 6; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    yaml += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) yaml += (k ? ", " : "") + prev;
    yaml += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(load_error(yaml), HasSubstr("aliases expand to more than 100000 nodes"));
  // A bound loose enough for a loaded CI machine under ASan; the bomb itself took minutes.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

// yaml-cpp's parser recurses once per level with no limit: 100000 brackets overflowed the stack.
TEST(HostileConfig, DeepNestingIsRefusedBeforeParsing) {
  EXPECT_THAT(
      load_error("a: " + std::string(100000, '[')),
      AllOf(StartsWith("h.yaml:1:204:"), HasSubstr("brackets nest deeper than 200 levels")));
  std::string dashes;
  for (int i = 0; i < 50000; ++i) dashes += "- ";
  EXPECT_THAT(load_error(dashes + "x\n"), HasSubstr("indentation and '- ' entries nest deeper"));
  // Brackets inside quotes and comments do not count; ordinary nesting is fine.
  EXPECT_NO_THROW(Config::load_string(
      "a: '" + std::string(500, '[') + "'\n# " + std::string(500, '{') + "\nb: [[[1]]]\n", "h.yaml",
      "/tmp"));
}

TEST(HostileConfig, OrdinaryAliasesStillWork) {
  const Config c = Config::load_string("a: &x {k: 1}\nb: *x\nc: [*x, *x]\n", "h.yaml", "/tmp");
  EXPECT_EQ(c.root()["b"]["k"].as<int>(), 1);
  EXPECT_EQ(c.root()["c"][1]["k"].as<int>(), 1);
}

TEST(HostileConfig, SecondDocumentIsAnError) {
  EXPECT_THAT(load_error("grasp: {friction: 0.3}\n---\ngrasp: {friction: 0.9}\n"),
              AllOf(StartsWith("h.yaml:2:1:"), HasSubstr("a second document starts here")));
  EXPECT_THAT(load_error("a: 1\n---\n"), HasSubstr("second document"));
  // One document with explicit markers is fine.
  EXPECT_NO_THROW(Config::load_string("---\na: 1\n...\n", "h.yaml", "/tmp"));
}

TEST(HostileConfig, QuotedOrStrTaggedNumbersAreStrings) {
  EXPECT_THAT(problem_error("grasp: {friction: '0.5'}\n"),
              AllOf(StartsWith("h.yaml:1:19: grasp.friction: expected a number, got the string"),
                    HasSubstr("quoted or !!str")));
  EXPECT_THAT(problem_error("grasp: {friction: !!str 0.5}\n"), HasSubstr("got the string '0.5'"));
  EXPECT_THAT(problem_error("grasp: {friction: \"0.5\"}\n"), HasSubstr("got the string"));
  EXPECT_THAT(problem_error("grasp: {}\n", {"grasp.friction='0.5'"}),
              StartsWith("--set grasp.friction='0.5': grasp.friction: expected a number"));
}

TEST(HostileConfig, EmptySetValueIsAnError) {
  EXPECT_THAT(load_error("{}", {"grasp.friction="}),
              StartsWith("--set grasp.friction=: no value after '='"));
  EXPECT_THAT(load_error("{}", {"grasp.friction=  "}), HasSubstr("no value after '='"));
  EXPECT_NO_THROW(Config::load_string("{}", "h.yaml", "/tmp", {"grasp.friction=null"}));
}

// `.inf` passed every open range; the JSON then held null, and an infinite prism height
// skipped the collision check with `feasible: true`.
TEST(HostileConfig, NonFiniteNumbersAreRejectedWhereARangeIsDeclared) {
  for (const std::string key : {"fingertip.stiffness", "grasp.f_max", "grasp.contact_height",
                                "object.mass", "object.prism.height"}) {
    for (const std::string value : {".inf", "-.inf", ".nan"}) {
      SCOPED_TRACE(key + "=" + value);
      EXPECT_THAT(problem_error(kPrism, {key + "=" + value}),
                  AnyOf(HasSubstr(key + ": expected a finite number, got '" + value + "'"),
                        HasSubstr(key + ": expected a number, got '" + value + "'")));
    }
  }
  // Inside a matrix (the polygon bypasses any range but not the number check).
  EXPECT_THAT(
      problem_error("object: {prism: {height: 0.1, polygon: [[0, 0], [.inf, 0], [0, 1]]}}\n"),
      HasSubstr("object.prism.polygon: expected a finite number, got '.inf'"));
}

TEST(HostileConfig, SelfIntersectingPolygonsAreRejected) {
  // A pentagram: every vertex turns left by 144 deg, the outline winds around twice.
  const std::string star =
      "object: {prism: {height: 0.1, polygon: [[0.05, 0], [-0.0405, 0.0294], [0.0155, -0.0476], "
      "[0.0155, 0.0476], [-0.0405, -0.0294]]}}\n";
  EXPECT_THAT(problem_error(star),
              HasSubstr("object.prism.polygon: the polygon crosses itself: its outline winds "
                        "around 2 times"));
  // A convex pentagon listed twice.
  const std::string twice =
      "object: {prism: {height: 0.1, polygon: [[0.05, 0], [0.0155, 0.0476], [-0.0405, 0.0294], "
      "[-0.0405, -0.0294], [0.0155, -0.0476], [0.05, 0], [0.0155, 0.0476], [-0.0405, 0.0294], "
      "[-0.0405, -0.0294], [0.0155, -0.0476]]}}\n";
  EXPECT_THAT(problem_error(twice), HasSubstr("winds around 2 times"));
  // The same pentagon once is fine.
  EXPECT_NO_THROW(problem_from_config(Config::load_string(
      "object: {prism: {height: 0.1, polygon: [[0.05, 0], [0.0155, 0.0476], [-0.0405, 0.0294], "
      "[-0.0405, -0.0294], [0.0155, -0.0476]]}}\n",
      "h.yaml", "/tmp")));
}

TEST(HostileConfig, MassWithoutShapeIsAnError) {
  EXPECT_THAT(problem_error("object: {mass: 0.2}\n"),
              AllOf(StartsWith("h.yaml:1:16: object.mass: an object with a mass needs a shape")));
}

TEST(HostileConfig, ConfigFileMustBeARegularFileOfBoundedSize) {
  test::TempDir dir;
  EXPECT_THAT(file_error(dir.path()), HasSubstr("is a folder, not a config file"));
  EXPECT_THAT(file_error("/dev/zero"), HasSubstr("/dev/zero: is not a regular file"));
  const auto fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO blocks until a writer comes: the check must come before the open.
  EXPECT_THAT(file_error(fifo), HasSubstr("is not a regular file (a device, FIFO or socket)"));
  const auto big = dir / "big.yaml";
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (std::uintmax_t written = 0; written <= kMaxConfigBytes; written += line.size())
      out << line;
  }
  EXPECT_THAT(file_error(big), HasSubstr("larger than 16 MiB"));
  EXPECT_THAT(file_error(dir / "missing.yaml"), HasSubstr("cannot open config file"));
}

}  // namespace
}  // namespace graspkit
