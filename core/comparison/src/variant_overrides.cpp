// What a cell loads its problem's config with, and the with: blocks a variant drops by switching
// a stage's plugin (docs/comparison.md, "Switching a stage's plugin").
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <set>

#include "variant_overrides.hpp"

namespace graspkit {
namespace {

struct StageSwitch {
  std::string stage;
  std::string plugin;
};

// The stages whose plugin the variant sets (stages.S.plugin=X) without setting their with: block
// (stages.S.with, stages.S.with.KEY) or the whole stage (stages.S, stages) itself.
std::vector<StageSwitch> variant_stage_switches(const ComparisonVariant& variant) {
  std::map<std::string, std::string> plugin_of;
  std::set<std::string> sets_with;
  bool sets_all_stages = false;
  for (const std::string& assignment : variant.overrides) {
    const std::size_t equals = assignment.find('=');
    const std::string key = assignment.substr(0, equals);
    if (key == "stages") sets_all_stages = true;
    if (key.rfind("stages.", 0) != 0) continue;
    const std::string rest = key.substr(7);
    const std::size_t dot = rest.find('.');
    const std::string stage = rest.substr(0, dot);
    const std::string field = dot == std::string::npos ? "" : rest.substr(dot + 1);
    if (field.empty() || field == "with" || field.rfind("with.", 0) == 0) {
      sets_with.insert(stage);  // the whole stage or its parameters: nothing carries over
    } else if (field == "plugin") {
      std::string plugin = assignment.substr(equals + 1);
      try {
        const YAML::Node value = YAML::Load(plugin);
        if (value.IsScalar()) plugin = value.Scalar();
      } catch (const YAML::Exception&) {
        // Left as written: loading the cell's config reports the bad value.
      }
      plugin_of[stage] = plugin;
    }
  }
  std::vector<StageSwitch> switches;
  if (sets_all_stages) return switches;
  for (const auto& [stage, plugin] : plugin_of) {
    if (!sets_with.count(stage)) switches.push_back({stage, plugin});
  }
  return switches;
}

}  // namespace

ProblemStages problem_stages(const ComparisonProblem& problem) {
  ProblemStages out;
  const Config before = Config::load_file(problem.config, problem.overrides);
  const YAML::Node stages = before.root()["stages"];
  if (!stages.IsDefined() || !stages.IsMap()) return out;
  for (auto it = stages.begin(); it != stages.end(); ++it) {
    const YAML::Node stage = it->second;
    if (!stage.IsMap()) continue;
    const YAML::Node plugin = stage["plugin"];
    const YAML::Node with = stage["with"];
    if (!plugin.IsDefined() || !plugin.IsScalar()) continue;
    StagePlugin& s = out[it->first.Scalar()];
    s.plugin = plugin.Scalar();
    if (with.IsDefined() && with.IsMap()) {
      for (auto w = with.begin(); w != with.end(); ++w) s.with_keys.push_back(w->first.Scalar());
    }
  }
  return out;
}

bool switches_a_stage(const ComparisonVariant& variant) {
  return !variant_stage_switches(variant).empty();
}

std::vector<std::string> cell_overrides(const ComparisonProblem& problem,
                                        const ComparisonVariant& variant,
                                        std::vector<DroppedWith>* dropped,
                                        const ProblemStages* known) {
  std::vector<std::string> overrides = problem.overrides;
  const std::vector<StageSwitch> switches = variant_stage_switches(variant);
  if (!switches.empty()) {
    // The problem's own stages, before the variant: only a variant that really changes a
    // stage's plugin drops that stage's parameters.
    const ProblemStages loaded = known ? ProblemStages{} : problem_stages(problem);
    const ProblemStages& stages = known ? *known : loaded;
    for (const StageSwitch& s : switches) {
      const auto it = stages.find(s.stage);
      if (it == stages.end() || it->second.plugin == s.plugin || it->second.with_keys.empty())
        continue;
      overrides.push_back("stages." + s.stage + ".with={}");
      if (dropped) dropped->push_back({s.stage, it->second.plugin, s.plugin, it->second.with_keys});
    }
  }
  overrides.insert(overrides.end(), variant.overrides.begin(), variant.overrides.end());
  return overrides;
}

std::vector<std::string> cell_overrides(const ComparisonProblem& problem,
                                        const ComparisonVariant& variant,
                                        std::vector<DroppedWith>* dropped) {
  return cell_overrides(problem, variant, dropped, nullptr);
}

std::vector<DroppedWith> dropped_with(const ComparisonSpec& spec, std::size_t variant) {
  std::vector<DroppedWith> all;
  // Generated problems of one template differ in their contacts' with: only in values, so the
  // first of each (config, kind) stands for the rest, as in validate_comparison.
  std::set<std::pair<std::string, std::string>> seen;
  for (const ComparisonProblem& p : spec.problems) {
    const bool generated = p.kind == "random_planar" || p.kind == "random_spatial";
    if (!seen.insert({p.config.string(), p.kind}).second && generated) continue;
    std::vector<DroppedWith> here;
    try {
      (void)cell_overrides(p, spec.variants[variant], &here);
    } catch (const ConfigError&) {
      continue;  // validate_comparison reports a config that does not load, naming the cell
    }
    for (DroppedWith& d : here) {
      const bool known = std::any_of(all.begin(), all.end(), [&](const DroppedWith& a) {
        return a.stage == d.stage && a.from_plugin == d.from_plugin && a.keys == d.keys;
      });
      if (!known) all.push_back(std::move(d));
    }
  }
  return all;
}

std::string dropped_with_text(const std::string& variant, const DroppedWith& d) {
  std::string keys;
  for (const std::string& k : d.keys) keys += (keys.empty() ? "" : ", ") + k;
  return "variant '" + variant + "': stages." + d.stage + ".plugin is " + d.to_plugin +
         ", not the problem's " + d.from_plugin + ", so " + d.from_plugin + "'s stages." + d.stage +
         ".with {" + keys + "} is dropped (set stages." + d.stage +
         ".with in the variant to give " + d.to_plugin + " parameters)";
}

}  // namespace graspkit
