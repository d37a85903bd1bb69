#include "compare_scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>

#include "graspkit/config/config.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "plan_panel.hpp"
#include "plan_scene.hpp"
#include "rounding.hpp"
#include "view_error.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

std::vector<std::string> strings(const json& j, const std::string& where) {
  std::vector<std::string> out;
  if (j.is_null()) return out;
  if (!j.is_array()) throw ViewInputError(where + ": expected a list of strings");
  for (const json& s : j) {
    if (!s.is_string()) throw ViewInputError(where + ": expected a list of strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

const json& required(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw ViewInputError(where + ": no \"" + key + "\" key");
  return *it;
}

// The measures of one cell as a panel section.
json measures_section(const json& cell) {
  json rows = json::array();
  const auto it = cell.find("measures");
  if (it == cell.end() || !it->is_object()) return nullptr;
  for (const auto& [name, m] : it->items()) {
    const std::string primary = m.value("primary", "");
    const json scalars = m.value("scalars", json::object());
    for (const auto& [key, value] : scalars.items()) {
      rows.push_back(
          {name + "." + key + (key == primary ? " (primary)" : ""), panel_number(value, 5)});
    }
    const json per_contact = m.value("per_contact", json::object());
    for (const auto& [key, values] : per_contact.items()) {
      std::string text;
      for (const json& v : values) text += (text.empty() ? "" : ", ") + panel_number(v, 5);
      rows.push_back({name + "." + key, text});
    }
    if (m.value("status", "ok") != "ok")
      rows.push_back({name + " status", m.value("status", "") + ": " + m.value("reason", "")});
  }
  return {{"title", "Compare measures (this cell)"}, {"rows", rows}};
}

}  // namespace

json compare_view(const std::filesystem::path& folder, const json& summary) {
  const std::string where = (folder / "summary.json").string();
  const json& problems = required(summary, "problems", where);
  const json& variants = required(summary, "variants", where);
  const json& cells = required(summary, "cells", where);
  if (!problems.is_array() || !variants.is_array() || !cells.is_array()) {
    throw ViewInputError(where + ": problems, variants and cells must be lists");
  }
  std::map<std::string, const json*> problem_by_name, variant_by_name;
  json problem_names = json::array(), variant_names = json::array();
  for (const json& p : problems) {
    problem_by_name[p.value("name", "")] = &p;
    problem_names.push_back(p.value("name", ""));
  }
  for (const json& v : variants) {
    variant_by_name[v.value("name", "")] = &v;
    variant_names.push_back(v.value("name", ""));
  }
  json measures = json::array();
  const json summary_measures = summary.value("measures", json::array());
  for (const json& m : summary_measures) {
    measures.push_back({{"name", m.value("name", "")}, {"primary", m.value("primary", "")}});
  }
  const json default_measure = summary.contains("psi_measure") && summary["psi_measure"].is_string()
                                   ? summary["psi_measure"]
                                   : (measures.empty() ? json() : measures[0]["name"]);

  // One loader per plugin search setup and one hand per file: the cells share them.
  std::map<std::string, std::unique_ptr<PluginLoader>> loaders;
  std::map<std::string, kinematics::HandLoadResult> hands;
  json out_cells = json::array(), plans = json::array();
  for (const json& cell : cells) {
    const std::string problem = cell.value("problem", ""), variant = cell.value("variant", "");
    const auto p = problem_by_name.find(problem);
    const auto v = variant_by_name.find(variant);
    if (p == problem_by_name.end() || v == variant_by_name.end()) {
      throw ViewInputError(
          fmt::format("{}: cell ({}, {}) names a problem or variant that is not "
                      "in the problems/variants lists",
                      where, problem, variant));
    }
    json values = json::object();
    const json cell_measures = cell.value("measures", json::object());
    for (const auto& [name, m] : cell_measures.items()) {
      const std::string primary = m.value("primary", "");
      const json scalars = m.value("scalars", json::object());
      values[name] =
          scalars.contains(primary) ? rounded_json(scalars[primary].get<double>()) : json();
    }
    json row = {{"problem", problem},
                {"variant", variant},
                {"planned", cell.value("planned", false)},
                {"feasible", cell.value("feasible", false)},
                {"reason", cell.value("reason", "")},
                {"method", cell.value("method_used", "")},
                {"values", values},
                {"plan", nullptr},
                {"note", cell.value("error", "")}};
    if (cell.contains("error")) {
      out_cells.push_back(row);
      continue;
    }
    const std::string config_file = p->second->value("config", "");
    std::vector<std::string> overrides =
        strings(p->second->value("overrides", json()), where + ": problem " + problem);
    for (const std::string& o :
         strings(v->second->value("overrides", json()), where + ": variant " + variant)) {
      overrides.push_back(o);
    }
    if (!std::filesystem::exists(config_file)) {
      throw ViewInputError(fmt::format(
          "{}: problem '{}': its config {} is gone, so its cells cannot be planned again", where,
          problem, config_file));
    }
    const Config config = Config::load_file(config_file, overrides);
    const LoaderOptions options = loader_options(config);
    std::string key;
    for (const auto& d : options.config_paths) key += d.string() + "\n";
    auto& loader = loaders[key];
    if (!loader) loader = std::make_unique<PluginLoader>(options);
    const Pipeline pipeline(config, *loader);
    const PlanResult result = pipeline.plan();
    PlanSources sources;
    sources.plan = json::parse(plan_json(result, config.name()));
    // The times shown are the comparison's (medians over its repeats), not this re-plan's:
    // the page must not change from one `graspkit view` to the next.
    sources.plan["timing_s"] = cell.value("time_s", json::object());
    sources.mesh = result.problem.mesh;
    if (!result.hand_file.empty()) {
      const std::string hand_key = result.hand_file.string();
      if (!hands.contains(hand_key))
        hands.emplace(hand_key, kinematics::load_hand(result.hand_file));
      sources.hand = hands.at(hand_key);
    }
    if (cell.contains("normal_n") && sources.plan["forces"]["normal"] != cell["normal_n"]) {
      row["note"] = "planned again, the normal forces differ from summary.json's";
      sources.notes.push_back(row["note"]);
    }
    json scene = plan_scene(sources);
    json panel = json::array();
    panel.push_back({{"title", "Cell"},
                     {"rows", json::array({json::array({"problem", problem}),
                                           json::array({"variant", variant})})}});
    if (json m = measures_section(cell); !m.is_null()) panel.push_back(m);
    for (const json& s : scene["panel"]) panel.push_back(s);
    scene["panel"] = panel;
    row["plan"] = plans.size();
    plans.push_back(scene);
    out_cells.push_back(row);
  }
  // One arrow scale for every cell, so that two panes side by side compare force lengths.
  double scale = 0.0;
  for (const json& plan : plans) {
    const double s = plan["force_scale_m_per_n"].get<double>();
    scale = scale == 0.0 ? s : std::min(scale, s);
  }
  for (json& plan : plans) plan["force_scale_m_per_n"] = scale;
  return {{"problems", problem_names},          {"variants", variant_names}, {"measures", measures},
          {"default_measure", default_measure}, {"cells", out_cells},        {"plans", plans}};
}

}  // namespace graspkit::view
