#pragma once
// Writer for OMPL's benchmark log format, so that graspkit results can be loaded by OMPL's
// scripts/ompl_benchmark_statistics.py into a database that Planner Arena reads.
//
// Grammar: OMPL documentation "How to Benchmark Planners", section "The benchmark logfile
// format" (https://ompl.kavrakilab.org/benchmark.html, doc/markdown/benchmark.md in the
// ompl/ompl repository; the EBNF is unchanged across its stored versions). We write the modern
// form that OMPL 1.5/1.6 Benchmark::saveResultsToStream writes and readBenchmarkLog reads: the
// version line, experiment properties, CPU info, "runs per planner" and enums; no progress
// properties.
// docs/ompl-log.md lists every rule the writer enforces and why.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace graspkit {

// A per-run column. `type` is spelled as OMPL spells it: BOOLEAN, INTEGER, REAL (the EBNF's
// property_type), ENUM (what OMPL writes for "status") or STRING (the post-run-event convention
// on the same page). `name` is words of [A-Za-z0-9_] separated by single spaces.
struct OmplProperty {
  std::string name;
  std::string type;
};

// An experiment property ("name TYPE = value"): BOOLEAN, INTEGER or REAL, since the grammar
// gives it a num value.
struct OmplParameter {
  std::string name;
  std::string type;
  std::string value;
};

// An enumerated type: an ENUM property with the same name stores indices into `values`.
struct OmplEnum {
  std::string name;
  std::vector<std::string> values;
};

struct OmplPlanner {
  std::string name;
  std::vector<std::pair<std::string, std::string>> common;    // planner settings, "name = value"
  std::vector<OmplProperty> properties;                       // the columns of `runs`
  std::vector<std::vector<std::optional<std::string>>> runs;  // nullopt: no value in that run
};

struct OmplExperiment {
  std::string library_name;     // version line: "<library_name> version <library_version>"
  std::string library_version;  // e.g. graspkit::kVersion
  std::string name;
  std::vector<OmplParameter> parameters;
  std::string host;
  std::string start_time;  // OMPL writes "%F %T" local time, e.g. "2024-05-01 13:45:00"
  std::string setup;       // multi-line; a missing final newline is added
  std::optional<std::string> cpu_info;  // multi-line; nullopt omits the block
  std::uint64_t seed = 0;
  double time_limit_s = 0;
  double memory_limit_mb = 0;
  std::size_t run_count = 0;  // runs of each planner; 0 is OMPL's "as many as fit in the time"
  double total_time_s = 0;
  std::vector<OmplEnum> enums;
  std::vector<OmplPlanner> planners;
};

// The log text. Throws std::invalid_argument naming the offending field when the experiment
// cannot be written so that the grammar, and ompl_benchmark_statistics.py, read back exactly
// these fields.
std::string ompl_benchmark_log(const OmplExperiment& e);

}  // namespace graspkit
