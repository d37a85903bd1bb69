#include "graspkit/comparison/comparison_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "graspkit/config/problem_config.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/mechanics/random_grasp.hpp"
#include "graspkit/mechanics/random_spatial_grasp.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/util/did_you_mean.hpp"

namespace graspkit {
namespace {

const std::vector<std::string> kTopLevelKeys = {
    "plugin_paths", "base",     "variants", "problems", "measures",
    "error_sweep",  "simulate", "repeats",  "curves",   "statistics"};

constexpr ParamDecl kSweepKeys[] = {
    {.name = "translations",
     .type = ParamType::kVector,
     .default_yaml = "[]",
     .unit = "m",
     .doc = "translation bounds of monte_carlo_contact (the disc radius), one point each"},
    {.name = "samples",
     .type = ParamType::kInt,
     .default_yaml = "2000",
     .min = 1,
     .max = 100000000,
     .doc = "pose errors per point"},
    {.name = "phi",
     .type = ParamType::kDouble,
     .default_yaml = "-1",
     .unit = "rad",
     .min = -1.0,
     .max = 3.14159,
     .doc = "rotation bound; negative: grasp.phi"},
    {.name = "seed",
     .type = ParamType::kInt,
     .default_yaml = "1",
     .min = 0,
     .doc = "seed of the pose errors (the same for every variant and problem)"},
};

constexpr ParamDecl kSimulateKeys[] = {
    {.name = "samples",
     .type = ParamType::kInt,
     .default_yaml = "0",
     .min = 0,
     .max = 1000000,
     .doc = "simulated executions per plan; 0: no simulation"},
    {.name = "seed",
     .type = ParamType::kInt,
     .default_yaml = "1",
     .min = 0,
     .doc = "seed of the pose errors (the same errors for every variant of a problem)"},
    {.name = "max_translation",
     .type = ParamType::kDouble,
     .default_yaml = "0.002",
     .unit = "m",
     .min = 0.0,
     .max = 0.1,
     .doc = "radius of the disc the initial object offset is drawn from"},
    {.name = "max_rotation",
     .type = ParamType::kDouble,
     .default_yaml = "0.1",
     .unit = "rad",
     .min = 0.0,
     .max = 3.14159,
     .doc = "initial yaw error drawn from [-max_rotation, max_rotation]"},
    {.name = "plugin",
     .type = ParamType::kString,
     .default_yaml = "sim",
     .doc = "the Actuator that simulates"},
};

// Looking up a missing key in a const node gives an invalid node whose IsScalar() throws.
bool is_scalar(const YAML::Node& node) { return node.IsDefined() && node.IsScalar(); }

// A name that is safe as a CSV header, a file name and an OMPL planner name.
void check_name(const Config& config, const YAML::Node& node, const std::string& path,
                const std::string& name) {
  static const std::regex kName("[A-Za-z0-9_.-]+");
  if (!std::regex_match(name, kName)) {
    config.fail(node, path, "'" + name + "' is not a name: use letters, digits, '_', '.', '-'");
  }
}

std::string flow_yaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::vector<std::string> overrides_of(const Config& config, const YAML::Node& set,
                                      const std::string& path) {
  std::vector<std::string> overrides;
  if (!set.IsDefined() || set.IsNull()) return overrides;
  if (set.IsMap()) {
    for (auto it = set.begin(); it != set.end(); ++it) {
      overrides.push_back(it->first.Scalar() + "=" + flow_yaml(it->second));
    }
  } else if (set.IsSequence()) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const std::string text = is_scalar(set[i]) ? set[i].Scalar() : "";
      if (text.find('=') == std::string::npos) {
        config.fail(set[i], fmt::format("{}[{}]", path, i), "expected KEY.PATH=VALUE");
      }
      overrides.push_back(text);
    }
  } else {
    config.fail(set, path, "expected {key.path: value, ...} or [\"key.path=value\", ...]");
  }
  return overrides;
}

void check_keys(const Config& config, const YAML::Node& node, const std::string& path,
                const std::vector<std::string>& known) {
  if (!node.IsMap()) config.fail(node, path, "expected a mapping");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      config.fail(it->first, path.empty() ? key : path + "." + key,
                  "unknown key" + did_you_mean(key, known) + "; known: " + list);
    }
  }
}

ComparisonMeasure make_measure(const Config& config, const PluginLoader& loader,
                               const std::string& name, const std::string& plugin,
                               const YAML::Node& at, const YAML::Node& with,
                               const std::string& path) {
  ClassInfo info;
  try {
    info = loader.load_class(plugin);
  } catch (const PluginError& e) {
    throw PluginError(e.kind(),
                      config.where(at, path + ".plugin") + ": " + path + ".plugin: " + e.what());
  }
  if (info.interface_name != IndexEvaluator::kInterfaceName) {
    config.fail(at, path + ".plugin",
                "'" + plugin + "' is a " + info.interface_name + "; a measure needs an " +
                    IndexEvaluator::kInterfaceName);
  }
  ComparisonMeasure measure{
      name, plugin, bind_params(info.params, with, config, path + ".with"), {}, info.outputs};
  for (const ParamInfo& p : info.params) measure.units[p.name] = p.unit;
  return measure;
}

std::vector<ComparisonVariant> read_variants(const Config& config) {
  const YAML::Node node = config.root()["variants"];
  std::vector<ComparisonVariant> variants;
  if (!node.IsDefined() || node.IsNull()) return variants;
  if (!node.IsSequence()) config.fail(node, "variants", "expected a list of {name, set}");
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = fmt::format("variants[{}]", i);
    check_keys(config, node[i], path, {"name", "set"});
    const YAML::Node name = node[i]["name"];
    if (!is_scalar(name)) config.fail(node[i], path + ".name", "missing: the variant's name");
    check_name(config, name, path + ".name", name.Scalar());
    if (!names.insert(name.Scalar()).second) {
      config.fail(name, path + ".name", "'" + name.Scalar() + "' is used twice");
    }
    variants.push_back({name.Scalar(), overrides_of(config, node[i]["set"], path + ".set")});
  }
  return variants;
}

// The keys of a mesh problem; any of the first five makes an entry one.
const std::vector<std::string> kMeshProblemKeys = {"mesh",  "mass", "xyz",    "rpy",
                                                   "scale", "name", "config", "set"};

bool is_mesh_problem(const YAML::Node& p) {
  for (const char* key : {"mesh", "mass", "xyz", "rpy", "scale"}) {
    if (p[key].IsDefined()) return true;
  }
  return false;
}

// A finite number at `key` of `p` (and > 0 when `positive`), as override text.
std::string mesh_entry_number(const Config& config, const YAML::Node& p, const std::string& path,
                              const char* key, bool positive) {
  const YAML::Node node = p[key];
  double value = std::nan("");
  if (is_scalar(node)) {
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
    }
  }
  const std::string where = path + "." + key;
  if (!std::isfinite(value)) config.fail(node, where, "expected a number");
  if (positive ? value <= 0.0 : value < 0.0) {
    config.fail(node, where, positive ? "must be > 0" : "must be >= 0");
  }
  return fmt::format("{}", value);
}

// [x, y, z] of finite numbers at `key` of `p`, as override text.
std::string mesh_entry_triple(const Config& config, const YAML::Node& p, const std::string& path,
                              const char* key, const char* unit) {
  const YAML::Node node = p[key];
  const std::string where = path + "." + key;
  std::vector<double> values;
  if (node.IsSequence() && node.size() == 3) {
    for (std::size_t i = 0; i < 3; ++i) {
      double v = std::nan("");
      if (is_scalar(node[i])) {
        try {
          v = node[i].as<double>();
        } catch (const YAML::Exception&) {
        }
      }
      values.push_back(v);
    }
  }
  if (values.size() != 3 ||
      !std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
    config.fail(node, where, fmt::format("expected [x, y, z] in {}", unit));
  }
  return fmt::format("[{}, {}, {}]", values[0], values[1], values[2]);
}

// {name, mesh, mass, xyz, rpy, scale, config, set}: `config` (default: base) with its object's
// mesh and mass replaced, so one comparison runs over a set of scans. The mesh path is relative
// to the comparison file, like every path in it; the pose keys are object.mesh's.
ComparisonProblem mesh_problem(const Config& config, const YAML::Node& p, const std::string& path,
                               const std::filesystem::path& base) {
  check_keys(config, p, path, kMeshProblemKeys);
  if (!is_scalar(p["mesh"])) {
    config.fail(p, path + ".mesh", "missing: the object's mesh file (STL, OBJ, PLY, ...)");
  }
  if (!p["mass"].IsDefined()) config.fail(p, path + ".mass", "missing: the object's mass in kg");
  const std::filesystem::path mesh = config.resolve_path(p["mesh"].Scalar());
  if (!std::filesystem::is_regular_file(mesh)) {
    config.fail(p["mesh"], path + ".mesh", "no such file: " + mesh.string());
  }
  std::filesystem::path file = base;
  if (p["config"].IsDefined()) {
    if (!is_scalar(p["config"])) config.fail(p["config"], path + ".config", "expected a path");
    file = config.resolve_path(p["config"].Scalar());
    if (!std::filesystem::is_regular_file(file)) {
      config.fail(p["config"], path + ".config", "no such file: " + file.string());
    }
  }
  const std::string name = p["name"].IsDefined() ? p["name"].Scalar() : mesh.stem().string();
  check_name(config, p["name"].IsDefined() ? p["name"] : p["mesh"], path + ".name", name);
  // The mesh replaces the config's object shape: a prism there would make the object two.
  std::vector<std::string> overrides = {
      "object.prism=null", "object.mesh.file=" + flow_yaml(YAML::Node(mesh.string())),
      "object.mass=" + mesh_entry_number(config, p, path, "mass", false)};
  if (p["scale"].IsDefined()) {
    overrides.push_back("object.mesh.scale=" + mesh_entry_number(config, p, path, "scale", true));
  }
  if (p["xyz"].IsDefined()) {
    overrides.push_back("object.mesh.xyz=" + mesh_entry_triple(config, p, path, "xyz", "m"));
  }
  if (p["rpy"].IsDefined()) {
    overrides.push_back("object.mesh.rpy=" + mesh_entry_triple(config, p, path, "rpy", "rad"));
  }
  for (std::string& o : overrides_of(config, p["set"], path + ".set")) {
    overrides.push_back(std::move(o));
  }
  return {name, "mesh", file, overrides};
}

std::vector<ComparisonProblem> read_problems(const Config& config,
                                             const std::filesystem::path& base) {
  const YAML::Node node = config.root()["problems"];
  const std::string stem = base.stem().string();
  if (!node.IsDefined() || node.IsNull()) return {{stem, "config", base, {}}};
  if (!node.IsSequence()) {
    config.fail(node, "problems",
                "expected a list of: base, {name, config}, {name, mesh, mass}, {random_planar}, "
                "{random_spatial}");
  }
  std::vector<ComparisonProblem> problems;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = fmt::format("problems[{}]", i);
    const YAML::Node p = node[i];
    if (is_scalar(p) && p.Scalar() == "base") {
      problems.push_back({stem, "config", base, {}});
      continue;
    }
    if (!p.IsMap())
      config.fail(p, path,
                  "expected base, {name, config}, {name, mesh, mass}, {random_planar: ...} or "
                  "{random_spatial: ...}");
    const bool spatial = p["random_spatial"].IsDefined();
    if (p["random_planar"].IsDefined() || spatial) {
      const std::string kind = spatial ? "random_spatial" : "random_planar";
      check_keys(config, p, path, {kind});
      const YAML::Node r = p[kind];
      if (spatial) {
        check_keys(config, r, path + "." + kind, {"count", "seed", "template"});
      } else {
        check_keys(config, r, path + "." + kind, {"count", "seed", "hand", "template"});
      }
      auto integer = [&](const char* key, long fallback, long lo) {
        if (!r[key].IsDefined()) return fallback;
        long v = 0;
        try {
          v = r[key].as<long>();
        } catch (const YAML::Exception&) {
          config.fail(r[key], path + "." + kind + "." + key, "expected an integer");
        }
        if (v < lo)
          config.fail(r[key], path + "." + kind + "." + key, fmt::format("must be >= {}", lo));
        return v;
      };
      const long count = integer("count", 0, 1);
      if (!r["count"].IsDefined()) config.fail(r, path + "." + kind + ".count", "missing");
      const long seed = integer("seed", 1, 0);
      bool hand = false;
      if (r["hand"].IsDefined()) {
        try {
          hand = r["hand"].as<bool>();
        } catch (const YAML::Exception&) {
          config.fail(r["hand"], path + ".random_planar.hand", "expected true or false");
        }
      }
      const std::filesystem::path templ =
          r["template"].IsDefined() ? config.resolve_path(r["template"].Scalar()) : base;
      if (spatial) {
        for (ComparisonProblem& q : random_spatial_problems(
                 templ, {}, static_cast<std::size_t>(count), static_cast<unsigned>(seed))) {
          problems.push_back(std::move(q));
        }
        continue;
      }
      for (ComparisonProblem& q : random_planar_problems(templ, {}, static_cast<std::size_t>(count),
                                                         static_cast<unsigned>(seed), hand)) {
        problems.push_back(std::move(q));
      }
      continue;
    }
    if (is_mesh_problem(p)) {
      problems.push_back(mesh_problem(config, p, path, base));
      continue;
    }
    check_keys(config, p, path, {"name", "config", "set"});
    if (!is_scalar(p["config"])) config.fail(p, path + ".config", "missing: a pipeline config");
    const std::filesystem::path file = config.resolve_path(p["config"].Scalar());
    const std::string name = p["name"].IsDefined() ? p["name"].Scalar() : file.stem().string();
    check_name(config, p["name"].IsDefined() ? p["name"] : p, path + ".name", name);
    problems.push_back({name, "config", file, overrides_of(config, p["set"], path + ".set")});
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (!names.insert(problems[i].name).second) {
      config.fail(node, "problems",
                  "the problem name '" + problems[i].name + "' is used twice (give one a name:)");
    }
  }
  return problems;
}

std::vector<ComparisonMeasure> read_measures(const Config& config, const PluginLoader& loader) {
  const YAML::Node node = config.root()["measures"];
  if (!node.IsDefined() || node.IsNull()) return default_measures(loader, config);
  if (!node.IsSequence()) config.fail(node, "measures", "expected a list of {name, plugin, with}");
  std::vector<ComparisonMeasure> measures;
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = fmt::format("measures[{}]", i);
    check_keys(config, node[i], path, {"name", "plugin", "with"});
    const YAML::Node plugin = node[i]["plugin"];
    if (!is_scalar(plugin)) config.fail(node[i], path + ".plugin", "missing: an index plugin");
    const std::string name =
        node[i]["name"].IsDefined() ? node[i]["name"].Scalar() : plugin.Scalar();
    check_name(config, node[i]["name"].IsDefined() ? node[i]["name"] : plugin, path + ".name",
               name);
    if (!names.insert(name).second) {
      config.fail(node[i], path + ".name", "'" + name + "' is used twice");
    }
    // A measure's CSV is <name>.csv beside the folder's other files.
    static const std::set<std::string> kTaken = {"cells",         "summary",       "curves",
                                                 "kept_vs_error", "sim_hold_rate", "planned",
                                                 "reachable",     "feasible"};
    if (kTaken.count(name) || name.rfind("time_", 0) == 0) {
      config.fail(node[i], path + ".name", "'" + name + "' would overwrite another results file");
    }
    measures.push_back(
        make_measure(config, loader, name, plugin.Scalar(), plugin, node[i]["with"], path));
  }
  return measures;
}

void read_sweep_and_simulation(const Config& config, ComparisonSpec& spec) {
  const YAML::Node sweep = config.root()["error_sweep"];
  if (sweep.IsDefined() && !sweep.IsNull()) {
    const Params p = bind_params(param_infos(kSweepKeys), sweep, config, "error_sweep");
    spec.sweep.translations_m = p.get_vector("translations");
    for (double t : spec.sweep.translations_m) {
      if (!(t >= 0.0 && t <= 1.0)) {
        config.fail(sweep["translations"], "error_sweep.translations",
                    "bounds must be in [0, 1] m");
      }
    }
    spec.sweep.samples = p.get_int("samples");
    spec.sweep.phi_rad = p.get_double("phi");
    spec.sweep.seed = p.get_int("seed");
  }
  const YAML::Node sim = config.root()["simulate"];
  if (sim.IsDefined() && !sim.IsNull()) {
    // `with` is a free mapping checked against the actuator's own declarations when it is built.
    YAML::Node scalars = YAML::Clone(sim);
    YAML::Node with;
    if (scalars.IsMap() && scalars["with"].IsDefined()) {
      if (!sim["with"].IsMap()) config.fail(sim["with"], "simulate.with", "expected a mapping");
      with = YAML::Clone(sim["with"]);  // a copy: removing the key below invalidates a reference
      scalars.remove("with");
    }
    const Params p = bind_params(param_infos(kSimulateKeys), scalars, config, "simulate");
    spec.simulate.samples = p.get_int("samples");
    spec.simulate.seed = p.get_int("seed");
    spec.simulate.max_translation_m = p.get_double("max_translation");
    spec.simulate.max_rotation_rad = p.get_double("max_rotation");
    spec.simulate.plugin = p.get_string("plugin");
    spec.simulate.with = with;
  }
}

// The pipeline configs a comparison config names, in order: base, then each problem's config
// and template. Malformed entries are skipped here; load_comparison reports them.
std::vector<std::filesystem::path> named_pipeline_configs(const Config& config) {
  std::vector<std::filesystem::path> files;
  const YAML::Node& root = config.root();
  if (is_scalar(root["base"])) files.push_back(config.resolve_path(root["base"].Scalar()));
  const YAML::Node problems = root["problems"];
  if (!problems.IsDefined() || !problems.IsSequence()) return files;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const YAML::Node p = problems[i];
    if (!p.IsMap()) continue;
    if (is_scalar(p["config"])) files.push_back(config.resolve_path(p["config"].Scalar()));
    for (const char* kind : {"random_planar", "random_spatial"}) {
      const YAML::Node r = p[kind];
      if (r.IsDefined() && r.IsMap() && is_scalar(r["template"]))
        files.push_back(config.resolve_path(r["template"].Scalar()));
    }
  }
  return files;
}

}  // namespace

LoaderOptions comparison_loader_options(const Config& config) {
  LoaderOptions options = loader_options(config);           // the file's own plugin_paths
  if (config.root()["stages"].IsDefined()) return options;  // a pipeline config
  for (const std::filesystem::path& file : named_pipeline_configs(config)) {
    if (!std::filesystem::is_regular_file(file)) continue;  // load_comparison names it
    for (const std::filesystem::path& dir : plugin_paths_from_config(Config::load_file(file))) {
      if (std::find(options.config_paths.begin(), options.config_paths.end(), dir) ==
          options.config_paths.end())
        options.config_paths.push_back(dir);
    }
  }
  return options;
}

std::vector<ComparisonMeasure> default_measures(const PluginLoader& loader, const Config& config) {
  const YAML::Node none;
  YAML::Node mc;
  mc["samples"] = 10000;
  return {make_measure(config, loader, "psi", "contact_margin", none, none, "measures[psi]"),
          make_measure(config, loader, "epsilon", "ferrari_canny", none, none, "measures[epsilon]"),
          make_measure(config, loader, "kept", "monte_carlo_contact", none, mc, "measures[kept]")};
}

ComparisonSpec load_comparison(const Config& config, const PluginLoader& loader) {
  const YAML::Node& root = config.root();
  check_keys(config, root, "", kTopLevelKeys);
  ComparisonSpec spec;
  spec.name = std::filesystem::path(config.name()).stem().string();
  spec.file = config.name();
  if (!is_scalar(root["base"])) {
    config.fail(root, "base", "missing: the pipeline config the variants change");
  }
  const std::filesystem::path base = config.resolve_path(root["base"].Scalar());
  if (!std::filesystem::is_regular_file(base)) {
    config.fail(root["base"], "base", "no such file: " + base.string());
  }
  spec.variants = read_variants(config);
  spec.problems = read_problems(config, base);
  spec.measures = read_measures(config, loader);
  read_sweep_and_simulation(config, spec);
  if (root["repeats"].IsDefined()) {
    try {
      spec.repeats = root["repeats"].as<std::int64_t>();
    } catch (const YAML::Exception&) {
      config.fail(root["repeats"], "repeats", "expected an integer");
    }
    if (spec.repeats < 1 || spec.repeats > 1000)
      config.fail(root["repeats"], "repeats", "must be in [1, 1000]");
  }
  if (const YAML::Node statistics = root["statistics"]; statistics.IsDefined()) {
    if (!is_scalar(statistics) ||
        (statistics.Scalar() != "common" && statistics.Scalar() != "per_variant")) {
      config.fail(statistics, "statistics",
                  "expected common (the problems every variant has a value for) or per_variant "
                  "(each variant's own)");
    }
    spec.statistics = statistics.Scalar();
  }
  spec.curves_problem = spec.problems.front().name;
  if (root["curves"].IsDefined()) {
    spec.curves_problem = root["curves"].IsNull() ? "" : root["curves"].Scalar();
    const bool known = spec.curves_problem.empty() ||
                       std::any_of(spec.problems.begin(), spec.problems.end(),
                                   [&](const auto& p) { return p.name == spec.curves_problem; });
    if (!known)
      config.fail(root["curves"], "curves",
                  "'" + spec.curves_problem + "' is not a problem's name");
  }
  return spec;
}

ComparisonSpec comparison_from_pipeline(const Config& config, const PluginLoader& loader) {
  ComparisonSpec spec;
  spec.file = config.name();
  spec.name = std::filesystem::path(config.name()).stem().string();
  const std::filesystem::path file = std::filesystem::absolute(config.name());
  spec.problems = {{spec.name, "config", file, {}}};
  spec.measures = default_measures(loader, config);
  spec.curves_problem = spec.name;
  return spec;
}

ComparisonVariant parse_variant_flag(const std::string& flag) {
  const auto fail = [&](const std::string& why) -> ComparisonVariant {
    throw ConfigError("--variant " + flag + ": " + why);
  };
  const std::size_t colon = flag.find(':');
  if (colon == std::string::npos || colon == 0) return fail("expected NAME:KEY=VALUE[,KEY=VALUE]");
  ComparisonVariant v{flag.substr(0, colon), {}};
  static const std::regex kName("[A-Za-z0-9_.-]+");
  if (!std::regex_match(v.name, kName))
    return fail("'" + v.name + "' is not a name: use letters, digits, '_', '.', '-'");
  int depth = 0;
  char quote = 0;
  std::string current;
  const std::string rest = flag.substr(colon + 1);
  for (char c : rest) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      v.overrides.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  v.overrides.push_back(current);
  for (const std::string& o : v.overrides) {
    if (o.find('=') == std::string::npos || o.front() == '=')
      return fail("'" + o + "' is not KEY=VALUE");
  }
  return v;
}

std::vector<ComparisonProblem> random_planar_problems(
    const std::filesystem::path& template_config,
    const std::vector<std::string>& template_overrides, std::size_t count, unsigned seed,
    bool keep_hand) {
  const GraspProblem base =
      problem_from_config(Config::load_file(template_config, template_overrides));
  const double height = base.prism.height_m > 0.0 ? base.prism.height_m : 0.1;
  std::vector<ComparisonProblem> problems;
  const auto grasps = mechanics::random_force_closure_grasps(count, seed, base.friction);
  const int digits = static_cast<int>(std::to_string(count).size());
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const auto& g = grasps[i];
    std::string polygon, points, normals;
    for (const Eigen::Vector2d& v : g.polygon_O_m) {
      polygon += fmt::format("{}[{}, {}]", polygon.empty() ? "" : ", ", v.x(), v.y());
    }
    // Contact i goes to finger i. The generator's contacts run counter-clockwise; the reference
    // hand's fingers (and the paper's contacts P1, P2, P3) run clockwise seen from above, so the
    // order is reversed: otherwise one finger would reach across the object.
    for (int k = 2; k >= 0; --k) {
      const char* sep = k == 2 ? "" : ", ";
      points += fmt::format("{}[{}, {}]", sep, g.contacts.p_OC[k].x(), g.contacts.p_OC[k].y());
      normals += fmt::format("{}[{}, {}]", sep, g.contacts.n_hat[k].x(), g.contacts.n_hat[k].y());
    }
    ComparisonProblem p;
    p.name = fmt::format("random-s{}-{:0{}}", seed, i + 1, digits);
    p.kind = "random_planar";
    p.config = template_config;
    p.overrides = template_overrides;
    p.overrides.insert(
        p.overrides.end(),
        {fmt::format("object={{mass: {}, prism: {{height: {}, polygon: [{}]}}}}",
                     base.object_mass_kg, height, polygon),
         fmt::format("stages.contacts={{plugin: fixed, with: {{points: [{}], normals: [{}]}}}}",
                     points, normals)});
    if (keep_hand) {
      p.overrides.insert(p.overrides.end(),
                         {"hand.palm_pose=auto", "hand.palm_xyz=null", "hand.palm_rpy=null"});
    } else {
      p.overrides.insert(p.overrides.end(),
                         {"hand=null", "stages.ik=null", "stages.actuator=null"});
    }
    problems.push_back(std::move(p));
  }
  return problems;
}

std::vector<ComparisonProblem> random_spatial_problems(
    const std::filesystem::path& template_config,
    const std::vector<std::string>& template_overrides, std::size_t count, unsigned seed) {
  std::vector<std::string> spatial_overrides = template_overrides;
  spatial_overrides.push_back("grasp.model=spatial");
  // The template's own object may not be a closed solid; each problem brings its prism.
  spatial_overrides.push_back(
      "object={mass: 0.1, prism: {height: 0.1, polygon: [[0, 0], [0.01, 0], [0, 0.01]]}}");
  const GraspProblem base =
      problem_from_config(Config::load_file(template_config, spatial_overrides));
  mechanics::SpatialForceLimits limits;
  limits.mu = base.friction;
  limits.f_max = base.f_max_n;
  limits.stiffness_N_per_m2 = base.fingertip.stiffness_n_per_m2;
  limits.radius_m = base.fingertip.radius_m;
  const auto grasps = mechanics::random_holdable_spatial_grasps(
      count, seed, limits, base.gravity_O_m_s2, base.torsion == TorsionModel::kSoft);
  const int digits = static_cast<int>(std::to_string(count).size());
  auto triple = [](const Eigen::Vector3d& v) {
    return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z());
  };
  std::vector<ComparisonProblem> problems;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const auto& g = grasps[i];
    std::string polygon, points, normals;
    for (const Eigen::Vector2d& v : g.polygon_O_m) {
      polygon += fmt::format("{}[{}, {}]", polygon.empty() ? "" : ", ", v.x(), v.y());
    }
    for (std::size_t k = 0; k < g.p_OC.size(); ++k) {
      points += (k ? ", " : "") + triple(g.p_OC[k]);
      normals += (k ? ", " : "") + triple(g.n_hat[k]);
    }
    ComparisonProblem p;
    p.name = fmt::format("spatial-s{}-{:0{}}", seed, i + 1, digits);
    p.kind = "random_spatial";
    p.config = template_config;
    p.overrides = template_overrides;
    p.overrides.insert(
        p.overrides.end(),
        {"grasp.model=spatial",
         fmt::format("object={{mass: {}, prism: {{height: {}, polygon: [{}]}}}}", g.mass_kg,
                     g.height_m, polygon),
         fmt::format("stages.contacts={{plugin: fixed, with: {{points: [{}], normals: [{}]}}}}",
                     points, normals),
         "hand=null", "stages.ik=null", "stages.actuator=null"});
    problems.push_back(std::move(p));
  }
  return problems;
}

}  // namespace graspkit
