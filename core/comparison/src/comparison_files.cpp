// The results folder of a comparison: CSVs (one per measure, per stage time, the long cell table,
// the error sweep, the curves), the JSON summary and the OMPL benchmark log.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/util/atomic_file.hpp"

namespace graspkit {
namespace {

// The shortest text that reads back as the same double.
std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string join(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
  return out + "\n";
}

// problem, then one column per variant.
std::string wide_csv(const ComparisonResult& r, const std::vector<std::vector<double>>& values) {
  std::vector<std::string> header{"problem"};
  for (const auto& v : r.spec.variants) header.push_back(v.name);
  std::string out = join(header);
  for (std::size_t p = 0; p < values.size(); ++p) {
    std::vector<std::string> row{r.spec.problems[p].name};
    for (double v : values[p]) row.push_back(num(v));
    out += join(row);
  }
  return out;
}

// One row per done cell with every value but the times (so it is the same for any thread count).
// A measure's values as columns: its scalars, and each per-contact list as key_1, key_2, ...
std::map<std::string, double> measure_columns(const MeasureValue& m) {
  std::map<std::string, double> columns(m.scalars.begin(), m.scalars.end());
  for (const auto& [key, values] : m.per_contact) {
    for (std::size_t i = 0; i < values.size(); ++i)
      columns[fmt::format("{}_{}", key, i + 1)] = values[i];
  }
  return columns;
}

std::string cells_csv(const ComparisonResult& r) {
  std::size_t forces = 0;
  std::vector<std::set<std::string>> names(r.spec.measures.size());  // sorted, every cell's
  for (const CellResult& c : r.cells) {
    forces = std::max(forces, c.normal_n.size());
    for (std::size_t m = 0; m < c.measures.size(); ++m) {
      for (const auto& [name, value] : measure_columns(c.measures[m])) names[m].insert(name);
    }
  }
  std::vector<std::string> header{"problem",  "variant", "planned",    "reachable",
                                  "feasible", "reason",  "method_used"};
  for (std::size_t i = 0; i < forces; ++i) header.push_back(fmt::format("n{}_N", i + 1));
  for (std::size_t i = 0; i < forces; ++i) header.push_back(fmt::format("t{}_N", i + 1));
  for (std::size_t m = 0; m < names.size(); ++m) {
    header.push_back(r.spec.measures[m].name + ".status");
    for (const auto& name : names[m]) header.push_back(r.spec.measures[m].name + "." + name);
  }
  for (double t : r.spec.sweep.translations_m) header.push_back(fmt::format("kept_at_{:g}_m", t));
  const bool sim = r.spec.simulate.samples > 0;
  if (sim) header.insert(header.end(), {"sim_runs", "sim_held", "sim_lost", "sim_reason"});
  std::string out = join(header);
  for (std::size_t p = 0; p < r.spec.problems.size(); ++p) {
    for (std::size_t v = 0; v < r.spec.variants.size(); ++v) {
      const CellResult& c = r.cell(p, v);
      if (!c.done) continue;
      // reachable is empty without a hand (nothing to reach).
      const std::string reachable = c.reachable ? (*c.reachable ? "1" : "0") : "";
      std::vector<std::string> row{
          r.spec.problems[p].name, r.spec.variants[v].name, c.planned ? "1" : "0", reachable,
          c.feasible ? "1" : "0",  field(c.reason),         field(c.method_used)};
      for (std::size_t i = 0; i < forces; ++i) {
        row.push_back(i < c.normal_n.size() ? num(c.normal_n[i]) : "");
      }
      for (std::size_t i = 0; i < forces; ++i) {
        row.push_back(i < c.tangential_n.size() ? num(c.tangential_n[i]) : "");
      }
      for (std::size_t m = 0; m < names.size(); ++m) {
        const bool has = m < c.measures.size();
        row.push_back(has ? to_string(c.measures[m].status) : "");
        const auto columns = has ? measure_columns(c.measures[m]) : std::map<std::string, double>{};
        for (const auto& name : names[m]) {
          const auto it = columns.find(name);
          row.push_back(it != columns.end() ? num(it->second) : "");
        }
      }
      for (std::size_t k = 0; k < r.spec.sweep.translations_m.size(); ++k) {
        row.push_back(k < c.kept_sweep.size() ? num(c.kept_sweep[k]) : "");
      }
      if (sim) {
        row.insert(row.end(), {std::to_string(c.sim_runs), std::to_string(c.sim_held),
                               std::to_string(c.sim_lost), field(c.sim_reason)});
      }
      out += join(row);
    }
  }
  return out;
}

std::string sweep_csv(const ComparisonResult& r) {
  std::string out = join({"variant", "max_translation_m", "phi_rad", "problem", "kept_fraction"});
  for (std::size_t v = 0; v < r.spec.variants.size(); ++v) {
    for (std::size_t k = 0; k < r.spec.sweep.translations_m.size(); ++k) {
      for (std::size_t p = 0; p < r.spec.problems.size(); ++p) {
        const CellResult& c = r.cell(p, v);
        if (!c.done || k >= c.kept_sweep.size() || !std::isfinite(c.kept_sweep[k])) continue;
        out += join({r.spec.variants[v].name, num(r.spec.sweep.translations_m[k]),
                     num(c.sweep_phi_rad), r.spec.problems[p].name, num(c.kept_sweep[k])});
      }
    }
  }
  return out;
}

std::string curves_csv(const ComparisonResult& r) {
  std::string out = join({"problem", "variant", "finger", "theta_rad", "dr_m"});
  for (std::size_t p = 0; p < r.spec.problems.size(); ++p) {
    for (std::size_t v = 0; v < r.spec.variants.size(); ++v) {
      const CellResult& c = r.cell(p, v);
      if (!c.done || !c.curve) continue;
      for (std::size_t f = 0; f < c.curve->y.size(); ++f) {
        for (std::size_t i = 0; i < c.curve->x.size() && i < c.curve->y[f].size(); ++i) {
          out += join({r.spec.problems[p].name, r.spec.variants[v].name, std::to_string(f + 1),
                       num(c.curve->x[i]), num(c.curve->y[f][i])});
        }
      }
    }
  }
  return out;
}

}  // namespace

std::string comparison_ompl_log(const ComparisonResult& result);  // comparison_ompl.cpp

namespace {

namespace fs = std::filesystem;
constexpr const char* kMarker = ".graspkit-compare";
constexpr const char* kPlots = "plots";  // where `scripts/plot compare DIR` writes by default

// FNV-1a over the spec's identity (name, file, variants, problems): the marker says which
// experiment wrote the folder.
std::string spec_hash(const ComparisonSpec& spec) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const std::string& text) {
    for (unsigned char c : text + '\n') h = (h ^ c) * 1099511628211ULL;
  };
  add(spec.name);
  add(spec.file.string());
  for (const auto& v : spec.variants) {
    add(v.name);
    for (const auto& o : v.overrides) add(o);
  }
  for (const auto& p : spec.problems) {
    add(p.name);
    add(p.config.string());
    for (const auto& o : p.overrides) add(o);
  }
  return fmt::format("{:016x}", h);
}

// The files a marker lists (names inside the folder), or nothing without a marker.
std::optional<std::set<std::string>> marked_files(const fs::path& dir) {
  std::ifstream in(dir / kMarker);
  if (!in) return std::nullopt;
  std::set<std::string> names;
  std::string line;
  for (int header = 0; header < 2 && std::getline(in, line); ++header) {
  }
  while (std::getline(in, line)) {
    if (!line.empty() && line.find('/') == std::string::npos && line != "." && line != "..") {
      names.insert(line);
    }
  }
  return names;
}

bool is_plot_file(const fs::directory_entry& e) {
  const std::string ext = e.path().extension().string();
  return e.is_regular_file() && (ext == ".png" || ext == ".svg");
}

// What in `dir` graspkit did not write (at most a few names, for the message).
std::vector<std::string> foreign_entries(const fs::path& dir, const std::set<std::string>& ours) {
  std::vector<std::string> foreign;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == kMarker) continue;
    if (name == kPlots && entry.is_directory()) {
      for (const auto& plot : fs::directory_iterator(entry.path())) {
        if (!is_plot_file(plot))
          foreign.push_back(std::string(kPlots) + "/" + plot.path().filename().string());
      }
      continue;
    }
    if (!ours.count(name) || !entry.is_regular_file()) foreign.push_back(name);
  }
  return foreign;
}

}  // namespace

void check_results_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    const fs::path parent = fs::absolute(dir).parent_path();
    fs::create_directories(parent, ec);
    if (ec)
      throw std::runtime_error("--output " + dir.string() + ": cannot create " + parent.string() +
                               ": " + ec.message());
    return;
  }
  if (!fs::is_directory(dir))
    throw std::runtime_error("--output " + dir.string() + ": exists and is not a folder");
  if (fs::is_empty(dir)) return;
  const auto ours = marked_files(dir);
  if (!ours) {
    throw std::runtime_error("--output " + dir.string() +
                             ": exists and is not a graspkit compare "
                             "results folder (no " +
                             kMarker + "); give a new or empty folder");
  }
  if (const auto foreign = foreign_entries(dir, *ours); !foreign.empty()) {
    std::string list;
    for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 5) list += fmt::format(" and {} more", foreign.size() - 5);
    throw std::runtime_error("--output " + dir.string() +
                             ": an older results folder, but it also holds what graspkit did not "
                             "write (" +
                             list + "); move those away or give a new folder");
  }
}

std::vector<std::filesystem::path> write_comparison(const ComparisonResult& r,
                                                    const std::filesystem::path& dir) {
  check_results_dir(dir);
  // The files go to a sibling folder first, which then replaces `dir` in one rename: a reader
  // never sees a mix of this run's files and an older run's.
  const fs::path staging = fs::path(dir.string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging);
  fs::create_directories(staging);
  std::vector<fs::path> written;
  try {
    std::string marker = "graspkit compare results: the files below are graspkit's own\n";
    marker += "spec_hash " + spec_hash(r.spec) + "\n";
    auto write = [&](const std::string& name, const std::string& text) {
      write_file_atomically(staging / name, text);
      written.push_back(dir / name);
      marker += name + "\n";
    };
    write("cells.csv", cells_csv(r));
    for (std::size_t m = 0; m < r.spec.measures.size(); ++m) {
      write(r.spec.measures[m].name + ".csv", wide_csv(r, primary_values(r, m)));
    }
    // Success per problem and variant, 1 or 0 (empty: not done, or no hand to reach with).
    for (const char* outcome : {"planned", "reachable", "feasible"}) {
      write(std::string(outcome) + ".csv", wide_csv(r, success_values(r, outcome)));
    }
    if (r.spec.simulate.samples > 0) write("sim_hold_rate.csv", wide_csv(r, hold_rates(r)));
    for (const std::string& stage : r.timed_stages()) {
      write("time_" + stage + ".csv", wide_csv(r, stage_times(r, stage)));
    }
    if (!r.spec.sweep.translations_m.empty()) write("kept_vs_error.csv", sweep_csv(r));
    if (!r.spec.curves_problem.empty()) write("curves.csv", curves_csv(r));
    if (const std::string log = comparison_ompl_log(r); !log.empty()) write("benchmark.log", log);
    write("summary.json", comparison_json(r));
    write_file_atomically(staging / kMarker, marker);
    if (fs::exists(dir)) {
      // Checked again (the work took a while), then only what graspkit wrote is removed; the
      // folder itself goes only once empty.
      check_results_dir(dir);
      const auto ours = marked_files(dir).value_or(std::set<std::string>{});
      for (const std::string& name : ours) fs::remove(dir / name);
      if (fs::is_directory(dir / kPlots)) {
        for (const auto& plot : fs::directory_iterator(dir / kPlots)) {
          if (is_plot_file(plot)) fs::remove(plot.path());
        }
        fs::remove(dir / kPlots);
      }
      fs::remove(dir / kMarker);
      fs::remove(dir);  // throws if anything is left
    }
    fs::rename(staging, dir);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
  return written;
}

}  // namespace graspkit
