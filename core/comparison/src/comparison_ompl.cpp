// A comparison as an OMPL benchmark log (ompl_log.hpp): one experiment, a planner per variant, a
// run per problem. Planner Arena then shows, per variant, the distribution over the problem set
// of what OMPL shows over repeated runs (docs/ompl-log.md, "Mapping from graspkit compare").
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cmath>

#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/comparison/ompl_log.hpp"
#include "graspkit/core/version.hpp"

namespace graspkit {
namespace {

// Run property names are words of [A-Za-z0-9_]; measure and stage names may have '.' and '-'.
std::string column_name(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (!out.empty() && std::isdigit(static_cast<unsigned char>(out.front()))) out = "_" + out;
  return out;
}

std::optional<std::string> real(double v) {
  if (std::isnan(v)) return std::nullopt;
  return fmt::format("{}", v);  // shortest round trip
}

std::string host_name() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "unknown";
  std::string host(name.data());
  for (char& c : host) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return host;
}

std::string setup_text(const ComparisonResult& r) {
  const auto& spec = r.spec;
  std::string s =
      fmt::format("graspkit compare {} ({} variants x {} problems, {} repeats)\n",
                  spec.file.string(), spec.variants.size(), spec.problems.size(), spec.repeats);
  for (const auto& v : spec.variants) {
    s += "variant " + v.name + ":";
    for (const auto& o : v.overrides) s += " " + o;
    s += "\n";
  }
  for (const auto& m : spec.measures) s += "measure " + m.name + ": " + m.plugin + "\n";
  s += "a run is one problem; time is the median plan time over the repeats\n";
  return s;
}

// "0" / "1" is the grammar's BOOLEAN.
std::string flag(bool b) { return b ? "1" : "0"; }

// solved: the whole pipeline; infeasible: the planner found no forces; unreachable: planned, but
// the hand stages (IK, collision) failed.
enum StatusIndex { kSolved = 0, kInfeasible = 1, kUnreachable = 2, kError = 3 };

}  // namespace

std::string comparison_ompl_log(const ComparisonResult& r) {
  const auto& spec = r.spec;
  OmplExperiment e;
  e.library_name = "graspkit";
  e.library_version = kVersion;
  e.name = column_name(spec.name);
  e.host = host_name();
  // started_utc is "YYYY-MM-DDTHH:MM:SSZ"; OMPL writes "%F %T".
  e.start_time = r.started_utc.size() >= 19
                     ? r.started_utc.substr(0, 10) + " " + r.started_utc.substr(11, 8)
                     : r.started_utc;
  e.setup = setup_text(r);
  e.seed = static_cast<std::uint64_t>(spec.simulate.seed);
  e.total_time_s = r.elapsed_s;
  e.run_count = r.interrupted ? 0 : spec.problems.size();
  e.parameters = {{"problems", "INTEGER", std::to_string(spec.problems.size())},
                  {"repeats", "INTEGER", std::to_string(spec.repeats)},
                  {"threads", "INTEGER", std::to_string(r.threads)},
                  {"simulated_trials", "INTEGER", std::to_string(spec.simulate.samples)}};
  e.enums = {{"status", {"solved", "infeasible", "unreachable", "error"}}};

  // Columns shared by every planner: the measures' scalars seen in any cell, the sweep, times.
  std::vector<std::vector<std::string>> scalars(spec.measures.size());
  std::size_t forces = 0;
  for (const CellResult& c : r.cells) {
    forces = std::max(forces, c.normal_n.size());
    for (std::size_t m = 0; m < c.measures.size(); ++m) {
      for (const auto& [name, value] : c.measures[m].scalars) {
        if (std::find(scalars[m].begin(), scalars[m].end(), name) == scalars[m].end())
          scalars[m].push_back(name);
      }
    }
  }
  const std::vector<std::string> stages = r.timed_stages();
  std::vector<OmplProperty> properties = {{"time", "REAL"},
                                          {"solved", "BOOLEAN"},
                                          {"feasible", "BOOLEAN"},
                                          {"status", "ENUM"},
                                          {"problem", "STRING"}};
  for (std::size_t i = 0; i < forces; ++i)
    properties.push_back({fmt::format("normal_force_{}", i + 1), "REAL"});
  for (std::size_t m = 0; m < scalars.size(); ++m) {
    for (const auto& s : scalars[m])
      properties.push_back({column_name(spec.measures[m].name + "_" + s), "REAL"});
  }
  for (double t : spec.sweep.translations_m) {
    properties.push_back({column_name(fmt::format("kept_at_{:g}_mm", t * 1e3)), "REAL"});
  }
  if (spec.simulate.samples > 0) {
    properties.push_back({"sim_runs", "INTEGER"});
    properties.push_back({"sim_hold_rate", "REAL"});
  }
  for (const std::string& stage : stages) {
    if (stage != "total") properties.push_back({column_name("time_" + stage), "REAL"});
  }

  for (std::size_t v = 0; v < spec.variants.size(); ++v) {
    OmplPlanner planner;
    planner.name = column_name(spec.variants[v].name);
    planner.properties = properties;
    for (std::size_t k = 0; k < spec.variants[v].overrides.size(); ++k) {
      std::string value = spec.variants[v].overrides[k];
      // Values have no whitespace in the grammar; YAML flow text reads the same without it.
      std::erase_if(value, [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
      std::erase(value, ';');
      if (!value.empty()) planner.common.emplace_back(fmt::format("override {}", k + 1), value);
    }
    for (std::size_t p = 0; p < spec.problems.size(); ++p) {
      const CellResult& c = r.cell(p, v);
      if (!c.done) continue;
      double total = std::nan("");
      for (const auto& [stage, s] : c.time_s) {
        if (stage == "total") total = s;
      }
      const int status = !c.error.empty() ? kError
                         : c.feasible     ? kSolved
                         : c.planned      ? kUnreachable
                                          : kInfeasible;
      std::vector<std::optional<std::string>> run = {real(total), flag(c.planned), flag(c.feasible),
                                                     std::to_string(status),
                                                     column_name(spec.problems[p].name)};
      for (std::size_t i = 0; i < forces; ++i) {
        run.push_back(i < c.normal_n.size() ? real(c.normal_n[i]) : std::nullopt);
      }
      for (std::size_t m = 0; m < scalars.size(); ++m) {
        for (const auto& s : scalars[m]) {
          std::optional<std::string> value;
          if (m < c.measures.size()) {
            const auto it = c.measures[m].scalars.find(s);
            if (it != c.measures[m].scalars.end()) value = real(it->second);
          }
          run.push_back(value);
        }
      }
      for (std::size_t k = 0; k < spec.sweep.translations_m.size(); ++k) {
        run.push_back(k < c.kept_sweep.size() ? real(c.kept_sweep[k]) : std::nullopt);
      }
      if (spec.simulate.samples > 0) {
        run.push_back(std::to_string(c.sim_runs));
        run.push_back(c.sim_runs
                          ? real(static_cast<double>(c.sim_held) / static_cast<double>(c.sim_runs))
                          : std::nullopt);
      }
      for (const std::string& stage : stages) {
        if (stage == "total") continue;
        std::optional<std::string> value;
        for (const auto& [name, s] : c.time_s) {
          if (name == stage) value = real(s);
        }
        run.push_back(value);
      }
      planner.runs.push_back(std::move(run));
    }
    if (planner.runs.empty()) continue;  // interrupted before this variant ran anywhere
    e.planners.push_back(std::move(planner));
  }
  if (e.planners.empty()) return "";
  return ompl_benchmark_log(e);
}

}  // namespace graspkit
