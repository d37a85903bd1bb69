// The terminal table and the JSON summary of a comparison.
#include "graspkit/comparison/comparison_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "graspkit/core/version.hpp"

namespace graspkit {
namespace {

using nlohmann::json;

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-"; }

// Every row: a label, then one cell per variant.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string render() const {
    std::vector<std::size_t> width(header.size(), 0);
    auto widen = [&](const std::vector<std::string>& r) {
      for (std::size_t i = 0; i < r.size() && i < width.size(); ++i)
        width[i] = std::max(width[i], r[i].size());
    };
    widen(header);
    for (const auto& r : rows) widen(r);
    std::string out;
    auto line = [&](const std::vector<std::string>& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        out += i == 0 ? fmt::format("{:<{}}", r[i], width[i])
                      : fmt::format("  {:>{}}", r[i], width[i]);
      }
      out += "\n";
    };
    line(header);
    for (const auto& r : rows) line(r);
    return out;
  }
};

// The values a row's statistics are over: the problems every variant has a value for, or with
// `statistics: per_variant` each variant's own.
std::vector<std::vector<double>> statistics_values(const ComparisonSpec& spec,
                                                   const std::vector<std::vector<double>>& values) {
  return spec.statistics == "common" ? common_subset(values) : values;
}

// What the label says the row is over.
std::string statistics_note(const ComparisonSpec& spec,
                            const std::vector<std::vector<double>>& values) {
  return spec.statistics == "common" ? fmt::format(" ({} common)", common_count(values))
                                     : " (each variant's own)";
}

void add_summary_rows(Table& t, const std::string& label,
                      const std::vector<std::vector<double>>& all, const ComparisonSpec& spec,
                      bool show_range) {
  const std::vector<std::vector<double>> values = statistics_values(spec, all);
  const std::size_t variants = spec.variants.size();
  std::vector<std::string> med{label + "  median" + statistics_note(spec, all)},
      range{std::string(label.size(), ' ') + "  range"};
  for (std::size_t v = 0; v < variants; ++v) {
    std::vector<double> column;
    for (const auto& row : values) column.push_back(row[v]);
    const Summary s = summarize(column);
    med.push_back(number(s.median));
    range.push_back(s.count ? number(s.min) + ".." + number(s.max) : "-");
  }
  t.rows.push_back(med);
  if (show_range) t.rows.push_back(range);
}

// "max_translation 0.004 m, phi -1 rad": a measure's parameters that declare a unit, the bounds
// and scales its numbers depend on.
std::string measure_bounds(const ComparisonMeasure& m) {
  std::string text;
  for (const auto& [name, unit] : m.units) {
    if (unit.empty()) continue;
    const auto& values = m.params.values();
    const auto it = values.find(name);
    if (it == values.end()) continue;
    const std::string value = std::visit(
        [](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, double>) {
            return fmt::format("{:g}", x);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            return fmt::format("[{:g}]", fmt::join(x, ", "));
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            return std::to_string(x);
          } else if constexpr (std::is_same_v<T, bool>) {
            return x ? "true" : "false";
          } else if constexpr (std::is_same_v<T, std::string>) {
            return x;
          } else {
            return fmt::format("{} rows", x.size());  // a matrix
          }
        },
        it->second);
    text += (text.empty() ? "" : ", ") + name + " " + value + " " + unit;
  }
  return text;
}

json summary_json(const Summary& s) {
  return {{"count", s.count}, {"median", s.median}, {"min", s.min},
          {"max", s.max},     {"q1", s.q1},         {"q3", s.q3}};
}

json correlation_json(const Correlation& c) {
  return {{"n", c.n},
          {"pearson", c.pearson},
          {"spearman", c.spearman},
          {"pairs", c.pairs},
          {"concordance", c.concordance}};
}

std::vector<double> column(const std::vector<std::vector<double>>& values, std::size_t v) {
  std::vector<double> c;
  for (const auto& row : values) c.push_back(row[v]);
  return c;
}

json cell_json(const ComparisonResult& r, std::size_t p, std::size_t v) {
  const CellResult& c = r.cell(p, v);
  json measures = json::object();
  for (std::size_t m = 0; m < c.measures.size(); ++m) {
    measures[r.spec.measures[m].name] = {{"status", to_string(c.measures[m].status)},
                                         {"reason", c.measures[m].reason},
                                         {"primary", c.measures[m].primary},
                                         {"scalars", c.measures[m].scalars},
                                         {"per_contact", c.measures[m].per_contact}};
  }
  json times = json::object();
  for (const auto& [stage, s] : c.time_s) times[stage] = s;
  json out = {{"problem", r.spec.problems[p].name},
              {"variant", r.spec.variants[v].name},
              {"done", c.done},
              {"planned", c.planned},
              {"reachable", c.reachable ? json(*c.reachable) : json(nullptr)},
              {"feasible", c.feasible},
              {"reason", c.reason},
              {"method_used", c.method_used},
              {"normal_n", c.normal_n},
              {"tangential_n", c.tangential_n},
              {"measures", measures},
              {"kept_sweep", c.kept_sweep},
              {"time_s", times}};
  if (r.spec.simulate.samples > 0) {
    out["simulation"] = {{"runs", c.sim_runs},
                         {"held", c.sim_held},
                         {"lost", c.sim_lost},
                         {"lifted", c.sim_lifted},
                         {"reason", c.sim_reason}};
  }
  if (!c.error.empty()) out["error"] = c.error;
  return out;
}

// The timed stages without "total", as the plots stack them.
std::vector<std::string> plan_stages(const ComparisonResult& r) {
  std::vector<std::string> stages = r.timed_stages();
  std::erase(stages, std::string("total"));
  return stages;
}

}  // namespace

std::string comparison_table(const ComparisonResult& r) {
  const auto& spec = r.spec;
  const std::size_t P = spec.problems.size(), V = spec.variants.size();
  const bool ranges = P > 1;
  Table t;
  t.header.push_back(P > 1 ? fmt::format("over {} problems", P) : spec.problems.front().name);
  for (const auto& v : spec.variants) t.header.push_back(v.name);
  // "with hand" only for the problems that have one: without, feasible is planned.
  std::size_t with_hand = 0;
  for (std::size_t p = 0; p < P; ++p) {
    bool hand = false;
    for (std::size_t v = 0; v < V; ++v) hand = hand || (r.cell(p, v).done && r.cell(p, v).has_hand);
    with_hand += hand ? 1 : 0;
  }
  const std::string feasible_label =
      with_hand == 0   ? "feasible"
      : with_hand == P ? "feasible (with hand)"
                       : fmt::format("feasible ({} of {} problems with hand)", with_hand, P);
  std::vector<std::string> planned{"planned"}, feasible{feasible_label},
      reachable{"reachable (palm found)"};
  for (std::size_t v = 0; v < V; ++v) {
    std::size_t n_planned = 0, n_feasible = 0, n_done = 0, n_reachable = 0, n_hand = 0;
    for (std::size_t p = 0; p < P; ++p) {
      const CellResult& c = r.cell(p, v);
      n_done += c.done ? 1 : 0;
      n_planned += c.planned ? 1 : 0;
      n_feasible += c.feasible ? 1 : 0;
      n_hand += c.done && c.reachable ? 1 : 0;
      n_reachable += c.done && c.reachable.value_or(false) ? 1 : 0;
    }
    planned.push_back(fmt::format("{}/{}", n_planned, n_done));
    feasible.push_back(fmt::format("{}/{}", n_feasible, n_done));
    // Over the cells with a hand: without one there is nothing to reach.
    reachable.push_back(n_hand ? fmt::format("{}/{}", n_reachable, n_hand) : "-");
  }
  t.rows.push_back(planned);
  if (with_hand > 0) t.rows.push_back(reachable);
  t.rows.push_back(feasible);
  for (std::size_t m = 0; m < spec.measures.size(); ++m) {
    const std::string primary = measure_primary(r, m);
    // The unit the plugin declares for its primary ("?" when it declares none).
    const std::string unit =
        primary.empty()
            ? ""
            : " [" + output_unit(spec.measures[m].outputs, primary, OutputKind::kScalar) + "]";
    add_summary_rows(t, spec.measures[m].name + (primary.empty() ? "" : "." + primary) + unit,
                     primary_values(r, m), spec, ranges);
  }
  for (std::size_t k = 0; k < spec.sweep.translations_m.size(); ++k) {
    std::vector<std::vector<double>> kept(P, std::vector<double>(V, std::nan("")));
    for (std::size_t p = 0; p < P; ++p) {
      for (std::size_t v = 0; v < V; ++v) {
        const CellResult& c = r.cell(p, v);
        if (k < c.kept_sweep.size()) kept[p][v] = c.kept_sweep[k];
      }
    }
    add_summary_rows(t, fmt::format("kept @ {:g} mm", spec.sweep.translations_m[k] * 1e3), kept,
                     spec, false);
  }
  if (spec.simulate.samples > 0) {
    std::int64_t all_runs = 0, all_lifted = 0;
    for (const CellResult& c : r.cells) {
      all_runs += c.sim_runs;
      all_lifted += c.sim_lifted;
    }
    // Without a lift the actuator reports no `held`: the row then counts the objects not lost.
    std::vector<std::string> held{
        all_lifted == all_runs ? std::string("sim held (all trials)")
                               : fmt::format("sim held ({} of {} trials without a lift: not lost)",
                                             all_runs - all_lifted, all_runs)};
    for (std::size_t v = 0; v < V; ++v) {
      std::int64_t runs = 0, ok = 0;
      for (std::size_t p = 0; p < P; ++p) {
        runs += r.cell(p, v).sim_runs;
        ok += r.cell(p, v).sim_held;
      }
      held.push_back(runs ? fmt::format("{}/{} ({:.0f} %)", ok, runs, 100.0 * ok / runs) : "-");
    }
    t.rows.push_back(held);
  }
  for (const std::string& stage : r.timed_stages()) {
    add_summary_rows(t, "time " + stage + " [s]", stage_times(r, stage), spec, false);
  }
  std::string out = fmt::format(
      "graspkit compare {}: {} variants x {} problems, {}/{} cells, {} threads, {:.2f} s{}\n",
      spec.name, V, P, r.done(), r.cells.size(), r.threads, r.elapsed_s,
      r.interrupted ? " (interrupted: the table shows finished cells)" : "");
  out += t.render();
  for (const ComparisonMeasure& m : spec.measures) {
    const std::string bounds = measure_bounds(m);
    if (!bounds.empty()) out += fmt::format("{}: {} with {}\n", m.name, m.plugin, bounds);
  }
  out += spec.statistics == "common"
             ? "medians and ranges over the problems every variant has a value for "
               "(statistics: per_variant for each variant's own)\n"
             : "medians and ranges over each variant's own problems\n";
  const auto psi = measure_with_primary(r, "psi");
  const auto kept = measure_with_primary(r, "kept_fraction");
  if (psi && kept) {
    const Correlation c = correlate(primary_values(r, *psi), primary_values(r, *kept));
    out += fmt::format(
        "psi vs kept: Pearson {}, Spearman {} over {} plans; within a problem the "
        "higher-psi variant keeps contact more often in {} of {} pairs\n",
        number(c.pearson), number(c.spearman), c.n,
        c.pairs ? fmt::format("{:.0f} %", 100 * c.concordance) : "-", c.pairs);
  }
  return out;
}

std::string comparison_json(const ComparisonResult& r) {
  const auto& spec = r.spec;
  const std::size_t P = spec.problems.size(), V = spec.variants.size();
  json variants = json::array(), problems = json::array(), measures = json::array();
  for (std::size_t v = 0; v < V; ++v) {
    json dropped = json::array();
    if (v < r.dropped_with.size()) {
      for (const DroppedWith& d : r.dropped_with[v]) {
        dropped.push_back(
            {{"stage", d.stage}, {"from", d.from_plugin}, {"to", d.to_plugin}, {"keys", d.keys}});
      }
    }
    variants.push_back({{"name", spec.variants[v].name},
                        {"overrides", spec.variants[v].overrides},
                        {"dropped_with", dropped}});
  }
  for (const auto& p : spec.problems) {
    problems.push_back({{"name", p.name},
                        {"kind", p.kind},
                        {"config", p.config.string()},
                        {"overrides", p.overrides}});
  }
  const auto psi = measure_with_primary(r, "psi");
  const auto kept = measure_with_primary(r, "kept_fraction");
  for (std::size_t m = 0; m < spec.measures.size(); ++m) {
    const std::string primary = measure_primary(r, m);
    json per_variant = json::object(), own = json::object();
    const auto values = primary_values(r, m);
    const auto chosen = statistics_values(spec, values);
    for (std::size_t v = 0; v < V; ++v) {
      per_variant[spec.variants[v].name] = summary_json(summarize(column(chosen, v)));
      own[spec.variants[v].name] = summary_json(summarize(column(values, v)));
    }
    json units = json::object();
    for (const auto& [key, unit] : spec.measures[m].units) units[key] = unit;
    // The declared outputs' units (IndexEvaluator 1.2); "units" above are the parameters'.
    json output_units = json::object();
    for (const OutputInfo& o : spec.measures[m].outputs) output_units[o.name] = o.unit;
    const OutputInfo* declared_primary = primary_output(spec.measures[m].outputs);
    json params = json::object();
    for (const auto& [key, value] : spec.measures[m].params.values()) {
      params[key] = std::visit([](const auto& x) { return json(x); }, value);
    }
    measures.push_back(
        {{"name", spec.measures[m].name},
         {"plugin", spec.measures[m].plugin},
         {"params", params},
         {"primary", primary},
         {"units", units},
         {"primary_unit", primary.empty() ? json(nullptr)
                                          : json(output_unit(spec.measures[m].outputs, primary,
                                                             OutputKind::kScalar))},
         {"primary_better",
          declared_primary ? json(to_string(declared_primary->better)) : json(nullptr)},
         {"output_units", output_units},
         {"file", spec.measures[m].name + ".csv"},
         {"statistics", spec.statistics},
         {"common_count", common_count(values)},
         {"summary", per_variant},
         {"summary_per_variant", own}});
  }
  json stats = json::object();
  std::vector<std::pair<std::string, std::vector<std::vector<double>>>> times_by_stage;
  json time_common = json::object();
  for (const std::string& stage : r.timed_stages()) {
    const auto times = stage_times(r, stage);
    time_common[stage] = common_count(times);
    times_by_stage.emplace_back(stage, statistics_values(spec, times));
  }
  for (std::size_t v = 0; v < V; ++v) {
    std::size_t n_planned = 0, n_feasible = 0, n_done = 0, n_reachable = 0, n_hand = 0;
    std::size_t n_simulated = 0, n_held_all = 0;
    std::int64_t runs = 0, held = 0;
    for (std::size_t p = 0; p < P; ++p) {
      const CellResult& c = r.cell(p, v);
      n_done += c.done;
      n_planned += c.planned;
      n_feasible += c.feasible;
      n_hand += c.done && c.reachable;
      n_reachable += c.done && c.reachable.value_or(false);
      runs += c.sim_runs;
      held += c.sim_held;
      n_simulated += c.sim_runs > 0;
      n_held_all += c.sim_runs > 0 && c.sim_held == c.sim_runs;
    }
    json times = json::object();
    for (const auto& [stage, values] : times_by_stage) {
      times[stage] = summary_json(summarize(column(values, v)));
    }
    // reachable is over the cells with a hand (with_hand), null when none has one.
    stats[spec.variants[v].name] = {{"done", n_done},
                                    {"planned", n_planned},
                                    {"with_hand", n_hand},
                                    {"reachable", n_hand ? json(n_reachable) : json(nullptr)},
                                    {"feasible", n_feasible},
                                    {"sim_runs", runs},
                                    {"sim_held", held},
                                    {"simulated_problems", n_simulated},
                                    {"held_problems", n_held_all},
                                    {"time_s", times}};
  }
  json correlations = json::object();
  if (psi && kept)
    correlations["psi_vs_kept"] =
        correlation_json(correlate(primary_values(r, *psi), primary_values(r, *kept)));
  if (psi && spec.simulate.samples > 0) {
    correlations["psi_vs_hold_rate"] =
        correlation_json(correlate(primary_values(r, *psi), hold_rates(r)));
  }
  json cells = json::array();
  for (std::size_t p = 0; p < P; ++p) {
    for (std::size_t v = 0; v < V; ++v) {
      if (r.cell(p, v).done) cells.push_back(cell_json(r, p, v));
    }
  }
  const json doc = {
      {"graspkit_version", kVersion},
      {"config", spec.file.string()},
      {"started_utc", r.started_utc},
      {"complete", !r.interrupted},
      {"interrupted", r.interrupted},
      {"cells_done", r.done()},
      {"cells_total", r.cells.size()},
      {"threads", r.threads},
      {"elapsed_s", r.elapsed_s},
      {"repeats", spec.repeats},
      {"curves_problem", spec.curves_problem.empty() ? json(nullptr) : json(spec.curves_problem)},
      {"variants", variants},
      {"problems", problems},
      {"measures", measures},
      {"psi_measure", psi ? json(spec.measures[*psi].name) : json(nullptr)},
      {"kept_measure", kept ? json(spec.measures[*kept].name) : json(nullptr)},
      {"error_sweep",
       {{"translations_m", spec.sweep.translations_m},
        {"samples", spec.sweep.samples},
        {"phi_rad", spec.sweep.phi_rad},
        {"seed", spec.sweep.seed}}},
      {"simulate",
       {{"samples", spec.simulate.samples},
        {"seed", spec.simulate.seed},
        {"max_translation_m", spec.simulate.max_translation_m},
        {"max_rotation_rad", spec.simulate.max_rotation_rad},
        {"plugin", spec.simulate.plugin}}},
      {"timed_stages", plan_stages(r)},
      {"statistics",
       {{"set", spec.statistics},
        {"meaning", spec.statistics == "common"
                        ? "medians, quartiles and ranges over the problems every variant has a "
                          "value for (common_count); counts per variant in stats"
                        : "medians, quartiles and ranges over each variant's own values"},
        {"time_common_count", time_common}}},
      {"stats", stats},
      {"correlations", correlations},
      {"cells", cells}};
  return doc.dump(2) + "\n";
}

}  // namespace graspkit
