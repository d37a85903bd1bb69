#pragma once
// What `graspkit compare` runs: variants (pipeline config overrides) x problems (pipeline configs,
// possibly generated), judged by measures (index plugins every variant's plan is evaluated with),
// optionally simulated under sampled pose errors. Read from a comparison config
// (docs/comparison.md) or made from one pipeline config plus --variant flags.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

struct ComparisonVariant {
  std::string name;
  std::vector<std::string> overrides;  // "key.path=YAML", applied after the problem's
};

struct ComparisonProblem {
  std::string name;
  std::string kind;                    // "config", "mesh", "random_planar" or "random_spatial"
  std::filesystem::path config;        // the pipeline config it starts from
  std::vector<std::string> overrides;  // what makes it this problem (mesh, generated, set:)
};

// An index plugin every plan is judged by, whatever the variant's own index stage is.
struct ComparisonMeasure {
  std::string name;    // column prefix, e.g. "psi"
  std::string plugin;  // e.g. "contact_margin"
  Params params;       // bound and checked when the spec is read
  // Each parameter's unit as the plugin declares it ("" dimensionless), for the report.
  std::map<std::string, std::string> units;
  // What the plugin declares it reports (IndexEvaluator 1.2 kOutputs): units of the measure's
  // values, "?" when undeclared. Empty when it declares none.
  std::vector<OutputInfo> outputs = {};
};

// monte_carlo_contact at several translation bounds: the contact-kept rate vs pose error.
struct ErrorSweep {
  std::vector<double> translations_m;  // empty: no sweep
  std::int64_t samples = 2000;
  double phi_rad = -1.0;  // rotation bound; negative: each problem's grasp.phi
  std::int64_t seed = 1;
};

// `samples` simulated executions per plan, the object displaced by a pose error drawn uniformly
// from the disc of radius max_translation and yaw in [-max_rotation, max_rotation]; the same
// errors for every variant of a problem.
struct SimulationTrials {
  std::int64_t samples = 0;  // 0: no simulation
  std::int64_t seed = 1;
  double max_translation_m = 0.002;
  double max_rotation_rad = 0.1;
  std::string plugin = "sim";
  YAML::Node with;  // the actuator's parameters on top of the pipeline config's
};

struct ComparisonSpec {
  std::string name;            // the comparison config's stem
  std::filesystem::path file;  // the comparison (or pipeline) config
  std::vector<ComparisonVariant> variants;
  std::vector<ComparisonProblem> problems;
  std::vector<ComparisonMeasure> measures;
  ErrorSweep sweep;
  SimulationTrials simulate;
  std::int64_t repeats = 1;    // plans per cell; times are medians over them
  std::string curves_problem;  // Fig. 5-style curves are kept for this problem ("" none)
  // The problems each median, quartile and range is over: "common", those every variant has a
  // value for (the same problems for every column), or "per_variant", each variant's own.
  std::string statistics = "common";
};

// The plugin folders of a comparison config (or of a pipeline config given to compare), after
// GRASPKIT_PLUGIN_PATH and before the build tree / install prefix: the comparison config's
// `plugin_paths`, then those of every pipeline config it names (base, then each problem's
// `config` and `template`, in order), each resolved against its own file's folder.
LoaderOptions comparison_loader_options(const Config& config);

// The measures used when a config names none: contact_margin (psi), ferrari_canny (epsilon),
// monte_carlo_contact (kept).
std::vector<ComparisonMeasure> default_measures(const class PluginLoader& loader,
                                                const Config& config);

// A comparison config (it has no `stages:`; docs/comparison.md). `loader` checks the measures.
ComparisonSpec load_comparison(const Config& config, const PluginLoader& loader);

// One pipeline config compared with itself under --variant flags: its own problem, the default
// measures.
ComparisonSpec comparison_from_pipeline(const Config& config, const PluginLoader& loader);

// "NAME:KEY=VALUE[,KEY=VALUE...]"; commas inside [], {} or quotes belong to the value. Throws
// ConfigError naming the flag.
ComparisonVariant parse_variant_flag(const std::string& flag);

// random_planar problems from `template_config` (with `template_overrides`): `count` triples in
// force closure under its grasp.friction, on random convex polygons (mechanics/random_grasp.hpp),
// the contacts given to the `fixed` selector. With `keep_hand` false the hand, ik and actuator are
// removed (planner-only problems); true searches the palm pose (hand.palm_pose: auto).
std::vector<ComparisonProblem> random_planar_problems(
    const std::filesystem::path& template_config,
    const std::vector<std::string>& template_overrides, std::size_t count, unsigned seed,
    bool keep_hand);

// random_spatial problems from `template_config`: `count` random convex prisms with three
// contacts on their sides and top (mechanics/random_spatial_grasp.hpp) that can hold their own
// weight under the template's friction, f_max, gravity and torsion; grasp.model is set to
// spatial, the contacts go to `fixed`, and the hand, ik and actuator are removed.
std::vector<ComparisonProblem> random_spatial_problems(
    const std::filesystem::path& template_config,
    const std::vector<std::string>& template_overrides, std::size_t count, unsigned seed);

}  // namespace graspkit
