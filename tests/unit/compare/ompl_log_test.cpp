// The OMPL benchmark log writer, checked by a parser of its own written from the EBNF in OMPL's
// "How to Benchmark Planners" (section "The benchmark logfile format"), not from the writer: a
// line-oriented state machine that tells each line by its shape, so every count line is checked
// against the lines that really follow it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspkit/comparison/ompl_log.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> split(std::string_view s, std::string_view sep) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t at = s.find(sep, start);
    out.emplace_back(s.substr(start, at - start));
    if (at == std::string_view::npos) return out;
    start = at + sep.size();
  }
}

std::optional<std::string> after(std::string_view line, std::string_view prefix) {
  if (!line.starts_with(prefix)) return std::nullopt;
  return std::string(line.substr(prefix.size()));
}

std::optional<std::string> before(std::string_view line, std::string_view suffix) {
  if (!line.ends_with(suffix)) return std::nullopt;
  return std::string(line.substr(0, line.size() - suffix.size()));
}

bool is_token(std::string_view s) {
  return !s.empty() && s.find_first_of(" \t") == std::string_view::npos;
}

bool is_type(std::string_view t) {
  return t == "BOOLEAN" || t == "INTEGER" || t == "REAL" || t == "ENUM" || t == "STRING";
}

template <typename T>
std::optional<T> number(std::string_view s) {
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "<int><suffix>", e.g. "3 runs".
std::optional<std::size_t> count_line(std::string_view line, std::string_view suffix) {
  const auto head = before(line, suffix);
  return head ? number<std::size_t>(*head) : std::nullopt;
}

class LogParser {
 public:
  OmplExperiment parse(const std::string& text) {
    if (text.empty() || text.back() != '\n') throw ParseError("the last line has no EOL");
    const std::vector<std::string> lines = split(text.substr(0, text.size() - 1), "\n");
    line_no_ = 1;
    while (line_no_ <= lines.size()) {
      if (step(lines[line_no_ - 1])) ++line_no_;
    }
    if (state_ != State::kPlannerName) expected("more lines: the file ends inside a section");
    close_count(planner_count_, e_.planners.size(), 1, "planners");
    return e_;
  }

 private:
  enum class State {
    kVersion,
    kExperiment,
    kParameterCount,
    kParameters,
    kHost,
    kDate,
    kSetupOpen,
    kSetupBody,
    kCpuOpen,
    kCpuBody,
    kSeed,
    kTimeLimit,
    kMemoryLimit,
    kRunsPerPlanner,
    kTotalTime,
    kEnumCount,
    kEnums,
    kPlannerCount,
    kPlannerName,
    kCommonCount,
    kCommon,
    kPropertyCount,
    kProperties,
    kRunCount,
    kRuns,
    kPlannerEnd,
  };

  [[noreturn]] void expected(const std::string& what) const {
    throw ParseError("line " + std::to_string(line_no_) + ": expected " + what);
  }

  void close_count(std::size_t declared, std::size_t seen, std::size_t at_least,
                   const std::string& what) const {
    if (declared != seen) {
      expected(std::to_string(declared) + " " + what + " as declared, found " +
               std::to_string(seen));
    }
    if (seen < at_least) expected("at least " + std::to_string(at_least) + " " + what);
  }

  template <typename T>
  T header_number(std::string_view line, std::string_view suffix, const std::string& what) {
    const auto head = before(line, suffix);
    const auto v = head ? number<T>(*head) : std::nullopt;
    if (!v) expected(what);
    return *v;
  }

  OmplPlanner& planner() { return e_.planners.back(); }

  // Returns whether the line was consumed; a section that ends hands the line to the next.
  bool step(const std::string& line) {
    switch (state_) {
      case State::kVersion: {
        state_ = State::kExperiment;
        const auto words = split(line, " ");
        if (words.size() != 3 || words[1] != "version") return false;
        e_.library_name = words[0];
        e_.library_version = words[2];
        return true;
      }
      case State::kExperiment: {
        const auto name = after(line, "Experiment ");
        if (!name || !is_token(*name)) expected("\"Experiment <name>\"");
        e_.name = *name;
        state_ = State::kParameterCount;
        return true;
      }
      case State::kParameterCount:
        if (const auto n = count_line(line, " experiment properties")) {
          declared_ = *n;
          state_ = State::kParameters;
          return true;
        }
        state_ = State::kHost;
        return false;
      case State::kParameters: {
        const auto sides = split(line, " = ");
        const auto words = split(sides[0], " ");
        if (sides.size() == 2 && words.size() == 2 && is_token(words[0]) && is_type(words[1])) {
          e_.parameters.push_back({words[0], words[1], sides[1]});
          return true;
        }
        close_count(declared_, e_.parameters.size(), 1, "experiment properties");
        state_ = State::kHost;
        return false;
      }
      case State::kHost: {
        const auto host = after(line, "Running on ");
        if (!host || !is_token(*host)) expected("\"Running on <host>\"");
        e_.host = *host;
        state_ = State::kDate;
        return true;
      }
      case State::kDate: {
        const auto date = after(line, "Starting at ");
        if (!date || date->empty()) expected("\"Starting at <date>\"");
        e_.start_time = *date;
        state_ = State::kSetupOpen;
        return true;
      }
      case State::kSetupOpen:
        if (line != "<<<|") expected("\"<<<|\" opening the setup");
        state_ = State::kSetupBody;
        return true;
      case State::kSetupBody:
        return multiline_body(line, e_.setup, State::kCpuOpen);
      case State::kCpuOpen:
        if (line == "<<<|") {
          e_.cpu_info.emplace();
          state_ = State::kCpuBody;
          return true;
        }
        state_ = State::kSeed;
        return false;
      case State::kCpuBody:
        return multiline_body(line, *e_.cpu_info, State::kSeed);
      case State::kSeed:
        e_.seed = header_number<std::uint64_t>(line, " is the random seed",
                                               "\"<int> is the random seed\"");
        state_ = State::kTimeLimit;
        return true;
      case State::kTimeLimit:
        e_.time_limit_s =
            header_number<double>(line, " seconds per run", "\"<float> seconds per run\"");
        state_ = State::kMemoryLimit;
        return true;
      case State::kMemoryLimit:
        e_.memory_limit_mb = header_number<double>(line, " MB per run", "\"<float> MB per run\"");
        state_ = State::kRunsPerPlanner;
        return true;
      case State::kRunsPerPlanner:
        state_ = State::kTotalTime;
        if (const auto n = count_line(line, " runs per planner")) {
          e_.run_count = *n;
          return true;
        }
        return false;
      case State::kTotalTime:
        e_.total_time_s = header_number<double>(line, " seconds spent to collect the data",
                                                "\"<float> seconds spent to collect the data\"");
        state_ = State::kEnumCount;
        return true;
      case State::kEnumCount:
        if (const auto n = count_line(line, " enum type")) {
          declared_ = *n;
          state_ = State::kEnums;
          return true;
        }
        state_ = State::kPlannerCount;
        return false;
      case State::kEnums: {
        auto parts = split(line, "|");
        if (parts.size() >= 2 && is_token(parts[0])) {
          const std::string name = parts[0];
          parts.erase(parts.begin());
          e_.enums.push_back({name, parts});
          return true;
        }
        close_count(declared_, e_.enums.size(), 1, "enums");
        state_ = State::kPlannerCount;
        return false;
      }
      case State::kPlannerCount: {
        const auto n = count_line(line, " planners");
        if (!n) expected("\"<int> planners\"");
        planner_count_ = *n;
        state_ = State::kPlannerName;
        return true;
      }
      case State::kPlannerName:
        if (!is_token(line)) expected("a planner name");
        e_.planners.push_back({line, {}, {}, {}});
        state_ = State::kCommonCount;
        return true;
      case State::kCommonCount: {
        const auto n = count_line(line, " common properties");
        if (!n) expected("\"<int> common properties\"");
        declared_ = *n;
        state_ = State::kCommon;
        return true;
      }
      case State::kCommon: {
        const std::size_t at = line.find(" = ");
        if (at != std::string::npos && at > 0) {
          planner().common.emplace_back(line.substr(0, at), line.substr(at + 3));
          return true;
        }
        close_count(declared_, planner().common.size(), 0, "common properties");
        state_ = State::kPropertyCount;
        return false;
      }
      case State::kPropertyCount: {
        const auto n = count_line(line, " properties for each run");
        if (!n) expected("\"<int> properties for each run\"");
        declared_ = *n;
        state_ = State::kProperties;
        return true;
      }
      case State::kProperties: {
        const std::size_t space = line.rfind(' ');
        if (space != std::string::npos && space > 0 && is_type(line.substr(space + 1))) {
          planner().properties.push_back({line.substr(0, space), line.substr(space + 1)});
          return true;
        }
        close_count(declared_, planner().properties.size(), 1, "properties for each run");
        state_ = State::kRunCount;
        return false;
      }
      case State::kRunCount: {
        const auto n = count_line(line, " runs");
        if (!n) expected("\"<int> runs\"");
        declared_ = *n;
        state_ = State::kRuns;
        return true;
      }
      case State::kRuns:
        if (const auto data = before(line, "; ")) {
          std::vector<std::optional<std::string>> row;
          for (const std::string& v : split(*data, "; ")) {
            row.push_back(v.empty() ? std::nullopt : std::optional<std::string>(v));
          }
          if (row.size() != planner().properties.size()) {
            expected(std::to_string(planner().properties.size()) + " values in the run");
          }
          planner().runs.push_back(row);
          return true;
        }
        close_count(declared_, planner().runs.size(), 1, "runs");
        state_ = State::kPlannerEnd;
        return false;
      case State::kPlannerEnd:
        if (line != ".") expected("\".\" ending the planner");
        state_ = State::kPlannerName;
        return true;
    }
    return false;
  }

  bool multiline_body(const std::string& line, std::string& text, State next) {
    if (line != "|>>>") {
      text += line + "\n";
      return true;
    }
    if (text.empty()) expected("at least one line before \"|>>>\"");
    state_ = next;
    return true;
  }

  State state_ = State::kVersion;
  std::size_t line_no_ = 0;
  std::size_t declared_ = 0;
  std::size_t planner_count_ = 0;
  OmplExperiment e_;
};

OmplExperiment parse(const std::string& text) { return LogParser().parse(text); }

OmplExperiment sample_experiment() {
  OmplExperiment e;
  e.library_name = "graspkit";
  e.library_version = "0.4.0";
  e.name = "pentagon_grasps";
  e.parameters = {{"num_fingers", "INTEGER", "3"},
                  {"friction", "REAL", "0.35"},
                  {"closed_chain", "BOOLEAN", "1"}};
  e.host = "lab-pc";
  e.start_time = "2024-05-01 13:45:00";
  e.setup = "object: pentagon.stl\nfriction: 0.35\n\n\tindented: yes\n<<<| not a delimiter here\n";
  e.cpu_info = "model name: Test CPU @ 2.0GHz\ncores: 2\n";
  e.seed = 18446744073709551615ULL;
  e.time_limit_s = 1.0 / 3.0;  // 16 significant digits: %g's six would not read back
  e.memory_limit_mb = 0.1;
  e.run_count = 3;
  e.total_time_s = 12.5;
  e.enums = {{"status", {"Exact solution", "Timeout", "Crash"}}};
  OmplPlanner max_psi{"max_psi",
                      {{"contacts", "force_closure"}, {"palm search", "auto"}},
                      {{"time", "REAL"},
                       {"solved", "BOOLEAN"},
                       {"iterations", "INTEGER"},
                       {"status", "ENUM"},
                       {"failure", "STRING"},
                       {"grasp quality", "REAL"}},
                      {}};
  max_psi.runs = {{"0.25", "1", "12", "0", std::nullopt, "1e-06"},
                  {"1.5", "0", "-4", "1", "no force closure", std::nullopt},
                  {"inf", std::nullopt, std::nullopt, "2", "planner crashed", "nan"}};
  OmplPlanner fixed{"fixed_palm", {}, {{"time", "REAL"}, {"solved", "BOOLEAN"}}, {}};
  fixed.runs = {{"0.125", "1"}, {std::nullopt, std::nullopt}, {".5", "0"}};
  e.planners = {max_psi, fixed};
  return e;
}

void expect_same(const OmplExperiment& got, const OmplExperiment& want) {
  EXPECT_EQ(got.library_name, want.library_name);
  EXPECT_EQ(got.library_version, want.library_version);
  EXPECT_EQ(got.name, want.name);
  ASSERT_EQ(got.parameters.size(), want.parameters.size());
  for (std::size_t i = 0; i < want.parameters.size(); ++i) {
    EXPECT_EQ(got.parameters[i].name, want.parameters[i].name);
    EXPECT_EQ(got.parameters[i].type, want.parameters[i].type);
    EXPECT_EQ(got.parameters[i].value, want.parameters[i].value);
  }
  EXPECT_EQ(got.host, want.host);
  EXPECT_EQ(got.start_time, want.start_time);
  EXPECT_EQ(got.setup, want.setup);
  EXPECT_EQ(got.cpu_info, want.cpu_info);
  EXPECT_EQ(got.seed, want.seed);
  EXPECT_EQ(got.time_limit_s, want.time_limit_s);  // exact: the text must round-trip
  EXPECT_EQ(got.memory_limit_mb, want.memory_limit_mb);
  EXPECT_EQ(got.run_count, want.run_count);
  EXPECT_EQ(got.total_time_s, want.total_time_s);
  ASSERT_EQ(got.enums.size(), want.enums.size());
  for (std::size_t i = 0; i < want.enums.size(); ++i) {
    EXPECT_EQ(got.enums[i].name, want.enums[i].name);
    EXPECT_EQ(got.enums[i].values, want.enums[i].values);
  }
  ASSERT_EQ(got.planners.size(), want.planners.size());
  for (std::size_t i = 0; i < want.planners.size(); ++i) {
    const OmplPlanner& g = got.planners[i];
    const OmplPlanner& w = want.planners[i];
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.common, w.common);
    ASSERT_EQ(g.properties.size(), w.properties.size()) << w.name;
    for (std::size_t k = 0; k < w.properties.size(); ++k) {
      EXPECT_EQ(g.properties[k].name, w.properties[k].name);
      EXPECT_EQ(g.properties[k].type, w.properties[k].type);
    }
    EXPECT_EQ(g.runs, w.runs) << w.name;
  }
}

TEST(OmplLog, TwoPlannersWithMissingValuesReadBackExactly) {
  const OmplExperiment e = sample_experiment();
  expect_same(parse(ompl_benchmark_log(e)), e);
}

TEST(OmplLog, OptionalBlocksAreLeftOutWhenEmpty) {
  OmplExperiment e = sample_experiment();
  e.parameters.clear();
  e.cpu_info.reset();
  e.enums.clear();
  e.planners[0].properties[3].type = "INTEGER";  // status, without its enum
  const std::string log = ompl_benchmark_log(e);
  EXPECT_THAT(log, Not(HasSubstr("experiment properties")));
  EXPECT_THAT(log, Not(HasSubstr("enum type")));
  expect_same(parse(log), e);
}

TEST(OmplLog, SetupWithoutFinalNewlineGetsOne) {
  OmplExperiment e = sample_experiment();
  e.setup = "one\ntwo";
  e.cpu_info = "single line";
  const OmplExperiment got = parse(ompl_benchmark_log(e));
  EXPECT_EQ(got.setup, "one\ntwo\n");
  EXPECT_EQ(got.cpu_info, "single line\n");
}

TEST(OmplLog, RunCountZeroAllowsDifferentRunsPerPlanner) {
  OmplExperiment e = sample_experiment();
  e.run_count = 0;  // OMPL's "as many runs as fit in the time limit"
  e.planners[1].runs.pop_back();
  expect_same(parse(ompl_benchmark_log(e)), e);
}

TEST(OmplLog, HeaderNumbersReadBackAsTheSameDouble) {
  for (const double v :
       {0.1 + 0.2, 2.0 / 3.0, 1e-300, 1.7976931348623157e308, 123456789.125, 0.0}) {
    OmplExperiment e = sample_experiment();
    e.time_limit_s = v;
    e.memory_limit_mb = v;
    e.total_time_s = v;
    const OmplExperiment got = parse(ompl_benchmark_log(e));
    EXPECT_EQ(got.time_limit_s, v);
    EXPECT_EQ(got.memory_limit_mb, v);
    EXPECT_EQ(got.total_time_s, v);
  }
}

TEST(OmplLog, ExactTextOfASmallExperiment) {
  OmplExperiment e;
  e.library_name = "graspkit";
  e.library_version = "0.1.0";
  e.name = "tiny";
  e.host = "host1";
  e.start_time = "2024-05-01 13:45:00";
  e.setup = "setup line\n";
  e.seed = 7;
  e.time_limit_s = 2.5;
  e.memory_limit_mb = 1024;
  e.run_count = 2;
  e.total_time_s = 0.75;
  e.planners = {{"p1", {}, {{"time", "REAL"}, {"solved", "BOOLEAN"}}, {{"0.5", "1"}, {{}, "0"}}}};
  EXPECT_EQ(ompl_benchmark_log(e),
            "graspkit version 0.1.0\n"
            "Experiment tiny\n"
            "Running on host1\n"
            "Starting at 2024-05-01 13:45:00\n"
            "<<<|\n"
            "setup line\n"
            "|>>>\n"
            "7 is the random seed\n"
            "2.5 seconds per run\n"
            "1024 MB per run\n"
            "2 runs per planner\n"
            "0.75 seconds spent to collect the data\n"
            "1 planners\n"
            "p1\n"
            "0 common properties\n"
            "2 properties for each run\n"
            "time REAL\n"
            "solved BOOLEAN\n"
            "2 runs\n"
            "0.5; 1; \n"
            "; 0; \n"
            ".\n");
}

// The parser's count checks can fail: a log whose count lines lie is rejected.
TEST(OmplLogParser, RejectsCountsThatDisagreeWithWhatFollows) {
  const std::string log = ompl_benchmark_log(sample_experiment());
  ASSERT_NO_THROW(parse(log));
  const std::vector<std::pair<std::string, std::string>> lies{
      {"3 experiment properties\n", "2 experiment properties\n"},
      {"1 enum type\n", "2 enum type\n"},
      {"2 planners\n", "3 planners\n"},
      {"2 common properties\n", "1 common properties\n"},
      {"6 properties for each run\n", "7 properties for each run\n"},
      {"3 runs\n", "2 runs\n"},
  };
  for (const auto& [honest, lie] : lies) {
    std::string bad = log;
    const std::size_t at = bad.find(honest);
    ASSERT_NE(at, std::string::npos) << honest;
    bad.replace(at, honest.size(), lie);
    EXPECT_THROW(parse(bad), ParseError) << lie;
  }
}

TEST(OmplLogParser, RejectsLinesOutOfShape) {
  const std::string log = ompl_benchmark_log(sample_experiment());
  const std::vector<std::pair<std::string, std::string>> edits{
      {"0.125; 1; \n", "0.125; 1;\n"},  // no "; " after the last value
      {"0.125; 1; \n", "0.125; \n"},    // a value short
      {"time REAL\n", "time FLOAT\n"},  // not a property type
      {"Running on lab-pc\n", "Running on lab pc\n"},
      {".\nfixed_palm\n", "fixed_palm\n"},  // planner not ended by "."
      {"cores: 2\n|>>>\n", "cores: 2\n"},   // CPU info never closed
  };
  for (const auto& [good, bad_text] : edits) {
    std::string bad = log;
    const std::size_t at = bad.find(good);
    ASSERT_NE(at, std::string::npos) << good;
    bad.replace(at, good.size(), bad_text);
    EXPECT_THROW(parse(bad), ParseError) << bad_text;
  }
  EXPECT_THROW(parse(log.substr(0, log.size() - 1)), ParseError);  // no final EOL
}

struct BadInput {
  std::string test_name;
  std::function<void(OmplExperiment&)> edit;
  std::string message;
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.test_name; }

class OmplLogRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(OmplLogRejects, WithAClearMessage) {
  OmplExperiment e = sample_experiment();
  ASSERT_NO_THROW(ompl_benchmark_log(e));
  GetParam().edit(e);
  try {
    ompl_benchmark_log(e);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& err) {
    EXPECT_THAT(err.what(), HasSubstr(GetParam().message));
  }
}

OmplPlanner& first(OmplExperiment& e) { return e.planners[0]; }
std::optional<std::string>& cell(OmplExperiment& e, std::size_t run, std::size_t column) {
  return e.planners[0].runs[run][column];
}

const BadInput kBadInputs[] = {
    // preamble
    {"EmptyLibraryName", [](auto& e) { e.library_name = ""; }, "library name is empty"},
    {"VersionWithSpace", [](auto& e) { e.library_version = "0.4 beta"; }, "contains whitespace"},
    {"EmptyExperimentName", [](auto& e) { e.name = ""; }, "experiment name is empty"},
    {"ExperimentNameWithNewline", [](auto& e) { e.name = "a\nb"; },
     "\"a\\nb\" contains whitespace"},
    {"HostWithSpace", [](auto& e) { e.host = "lab pc"; }, "host \"lab pc\" contains whitespace"},
    {"EmptyStartTime", [](auto& e) { e.start_time = ""; }, "start time"},
    {"StartTimeDoubleSpace", [](auto& e) { e.start_time = "2024-05-01  13:45"; }, "start time"},
    {"StartTimeNewline", [](auto& e) { e.start_time = "2024\n"; }, "start time"},
    {"EmptySetup", [](auto& e) { e.setup = ""; }, "setup is empty"},
    {"SetupCarriageReturn", [](auto& e) { e.setup = "a\r\nb\n"; }, "setup contains a control"},
    {"SetupClosingLine", [](auto& e) { e.setup = "a\n|>>> early\n"; }, "line starting with |>>>"},
    {"EmptyCpuInfo", [](auto& e) { e.cpu_info = ""; }, "CPU info is empty"},
    {"NanTimeLimit", [](auto& e) { e.time_limit_s = std::nan(""); }, "time limit must be"},
    {"NegativeMemoryLimit", [](auto& e) { e.memory_limit_mb = -1; }, "memory limit must be"},
    {"InfiniteTotalTime", [](auto& e) { e.total_time_s = std::numeric_limits<double>::infinity(); },
     "total time must be"},
    // experiment properties
    {"ParameterNameWithSpace", [](auto& e) { e.parameters[0].name = "num fingers"; },
     "must match [A-Za-z_]"},
    {"ParameterNameBuiltIn", [](auto& e) { e.parameters[0].name = "Seed"; }, "built-in column"},
    {"ParameterTwice", [](auto& e) { e.parameters[1].name = "NUM_FINGERS"; }, "used twice"},
    {"ParameterUnknownType", [](auto& e) { e.parameters[0].type = "int"; }, "is not BOOLEAN"},
    {"ParameterStringType", [](auto& e) { e.parameters[0].type = "STRING"; }, "is not BOOLEAN"},
    {"ParameterNan", [](auto& e) { e.parameters[1].value = "nan"; }, "is not a REAL number"},
    {"ParameterIntegerFraction", [](auto& e) { e.parameters[0].value = "2.5"; },
     "is not a INTEGER number"},
    {"ParameterBooleanWord", [](auto& e) { e.parameters[2].value = "true"; },
     "is not a BOOLEAN number"},
    // enums
    {"EnumNameWithSpace", [](auto& e) { e.enums[0].name = "run status"; }, "must match"},
    {"EnumTwice", [](auto& e) { e.enums.push_back(e.enums[0]); }, "used twice"},
    {"EnumWithoutValues", [](auto& e) { e.enums[0].values.clear(); }, "has no values"},
    {"EnumValueWithBar", [](auto& e) { e.enums[0].values[1] = "Time|out"; }, "'|'"},
    {"EnumValueEmpty", [](auto& e) { e.enums[0].values[1] = ""; }, "is empty"},
    // planners
    {"NoPlanners", [](auto& e) { e.planners.clear(); }, "no planners"},
    {"EmptyPlannerName", [](auto& e) { first(e).name = ""; }, "planner name is empty"},
    {"PlannerNameWithSpace", [](auto& e) { first(e).name = "max psi"; }, "contains whitespace"},
    {"PlannerNameControl", [](auto& e) { first(e).name = "a\x01"; },
     "\"a\\x01\" contains whitespace"},
    {"PlannerTwice", [](auto& e) { e.planners[1].name = "max_psi"; }, "listed twice"},
    {"CommonNameWithEquals", [](auto& e) { first(e).common[0].first = "a=b"; },
     "common property \"a=b\""},
    {"CommonNameWithNewline", [](auto& e) { first(e).common[0].first = "a\nb"; },
     "common property \"a\\nb\""},
    {"CommonValueWithSpace", [](auto& e) { first(e).common[0].second = "force closure"; },
     "contains whitespace"},
    {"CommonValueEmpty", [](auto& e) { first(e).common[0].second = ""; }, "value is empty"},
    {"CommonValueSemicolon", [](auto& e) { first(e).common[0].second = "a;b"; }, "contains ';'"},
    {"NoProperties", [](auto& e) { first(e).properties.clear(); }, "has no run properties"},
    {"PropertyNameNewline", [](auto& e) { first(e).properties[0].name = "time\nREAL"; },
     "must be words"},
    {"PropertyNameDoubleSpace", [](auto& e) { first(e).properties[5].name = "grasp  quality"; },
     "must be words"},
    {"PropertyNameSemicolon", [](auto& e) { first(e).properties[0].name = "time;"; },
     "must be words"},
    {"PropertyNameDigitFirst", [](auto& e) { first(e).properties[0].name = "2nd time"; },
     "must be words"},
    {"PropertyBuiltIn", [](auto& e) { first(e).properties[0].name = "ID"; }, "built-in column"},
    {"PropertyTwice", [](auto& e) { first(e).properties[2].name = "Time"; }, "used twice"},
    {"PropertyTwiceBySpace", [](auto& e) { first(e).properties[0].name = "grasp_quality"; },
     "used twice"},
    {"PropertyUnknownType", [](auto& e) { first(e).properties[0].type = "FLOAT"; },
     "unknown type \"FLOAT\""},
    {"EnumPropertyWithoutEnum", [](auto& e) { e.enums[0].name = "outcome"; },
     "ENUM property without an enum named \"status\""},
    {"NoRuns", [](auto& e) { first(e).runs.clear(); }, "has no runs"},
    {"RunsDisagreeWithRunCount", [](auto& e) { e.run_count = 4; }, "but run_count is 4"},
    {"RowTooShort", [](auto& e) { first(e).runs[1].pop_back(); }, "run 1 has 5 values for 6"},
    {"RowTooLong", [](auto& e) { e.planners[1].runs[0].push_back("1"); },
     "run 0 has 3 values for 2"},
    {"EmptyValue", [](auto& e) { cell(e, 0, 0) = ""; }, "use std::nullopt"},
    {"ValueSemicolon", [](auto& e) { cell(e, 1, 4) = "no; closure"; }, "contains ';'"},
    {"ValueNewline", [](auto& e) { cell(e, 1, 4) = "no\nclosure"; }, "control character"},
    {"BooleanWord", [](auto& e) { cell(e, 0, 1) = "true"; }, "BOOLEAN value \"true\""},
    {"IntegerFraction", [](auto& e) { cell(e, 0, 2) = "1.5"; }, "INTEGER value \"1.5\""},
    {"RealWord", [](auto& e) { cell(e, 0, 0) = "fast"; }, "REAL value \"fast\""},
    {"RealMinusInf", [](auto& e) { cell(e, 0, 0) = "-inf"; }, "REAL value \"-inf\""},
    {"RealHex", [](auto& e) { cell(e, 0, 0) = "0x1p3"; }, "REAL value \"0x1p3\""},
    {"EnumIndexTooBig", [](auto& e) { cell(e, 0, 3) = "3"; }, "is not an index below 3"},
    {"EnumIndexNegative", [](auto& e) { cell(e, 0, 3) = "-1"; }, "is not an index below 3"},
    {"StringPadded", [](auto& e) { cell(e, 1, 4) = " padded"; }, "STRING value \" padded\""},
    {"StringNan", [](auto& e) { cell(e, 1, 4) = "nan"; }, "reads back as no value"},
};

INSTANTIATE_TEST_SUITE_P(Cases, OmplLogRejects, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return info.param.test_name; });

}  // namespace
}  // namespace graspkit
