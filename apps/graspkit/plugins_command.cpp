#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/host/manifest.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/util/atomic_file.hpp"

namespace graspkit::cli {
namespace {

std::string limits_text(const ParamInfo& p) {
  if (p.type == ParamType::kBool || p.type == ParamType::kString) return "";
  if (p.min == -kNoLimit && p.max == kNoLimit) return "";
  const std::string lo = p.min == -kNoLimit ? "-inf" : fmt::format("{:g}", p.min);
  const std::string hi = p.max == kNoLimit ? "inf" : fmt::format("{:g}", p.max);
  return fmt::format("[{}, {}]", lo, hi);
}

nlohmann::json class_json(const ClassListing& c) {
  nlohmann::json params = nlohmann::json::array();
  for (const ParamInfo& p : c.info.params) {
    params.push_back({{"name", p.name},
                      {"type", to_string(p.type)},
                      {"default", p.default_yaml ? nlohmann::json(*p.default_yaml) : nullptr},
                      {"required", !p.default_yaml.has_value()},
                      {"unit", p.unit},
                      {"min", p.min == -kNoLimit ? nlohmann::json(nullptr) : nlohmann::json(p.min)},
                      {"max", p.max == kNoLimit ? nlohmann::json(nullptr) : nlohmann::json(p.max)},
                      {"choices", p.choices},
                      {"doc", p.doc}});
  }
  nlohmann::json doc = {
      {"name", c.info.name},
      {"interface", c.info.interface_name},
      {"version", fmt::format("{}.{}", c.info.version_major, c.info.version_minor)},
      {"description", c.info.description},
      {"library", c.library_path.string()},
      {"manifest", c.manifest_path.string()},
      {"parameters", params}};
  // IndexEvaluators only (the interface that declares outputs); [] when the class declares none.
  if (c.info.interface_name == IndexEvaluator::kInterfaceName) {
    nlohmann::json outputs = nlohmann::json::array();
    for (const OutputInfo& o : c.info.outputs) {
      outputs.push_back({{"name", o.name},
                         {"kind", to_string(o.kind)},
                         {"unit", o.unit},
                         {"doc", o.doc},
                         {"primary", o.primary},
                         {"better", to_string(o.better)}});
    }
    doc["outputs"] = outputs;
  }
  return doc;
}

void print_outputs(const ClassListing& c) {
  if (c.info.interface_name != IndexEvaluator::kInterfaceName) return;
  if (c.info.outputs.empty()) {
    fmt::print("\n  no declared outputs (units are printed as ?)\n");
    return;
  }
  fmt::print("\n  {:<24} {:<11} {:<8} {:<16} {}\n", "output", "kind", "unit", "rank",
             "description");
  for (const OutputInfo& o : c.info.outputs) {
    const std::string rank = o.primary ? fmt::format("primary, {}", to_string(o.better)) : "";
    fmt::print("  {:<24} {:<11} {:<8} {:<16} {}\n", o.name, to_string(o.kind), o.unit, rank, o.doc);
  }
}

void print_show(const ClassListing& c) {
  fmt::print("{}  ({} {}.{})\n  {}\n  library   {}\n  manifest  {}\n", c.info.name,
             c.info.interface_name, c.info.version_major, c.info.version_minor, c.info.description,
             c.library_path.string(), c.manifest_path.string());
  if (c.info.params.empty()) {
    fmt::print("\n  no parameters\n");
    print_outputs(c);
    return;
  }
  fmt::print("\n  {:<16} {:<7} {:<12} {:<8} {:<16} {}\n", "parameter", "type", "default", "unit",
             "range/choices", "description");
  for (const ParamInfo& p : c.info.params) {
    const std::string range = p.choices.empty() ? limits_text(p) : p.choices;
    fmt::print("  {:<16} {:<7} {:<12} {:<8} {:<16} {}\n", p.name, to_string(p.type),
               p.default_yaml ? *p.default_yaml : "(required)", p.unit, range, p.doc);
  }
  print_outputs(c);
}

}  // namespace

void add_plugins_command(CLI::App& app, int& exit_code) {
  CLI::App* plugins =
      app.add_subcommand("plugins", "List and describe plugins (reads manifests only)");
  plugins->require_subcommand(1);

  auto json = std::make_shared<bool>(false);
  CLI::App* list = plugins->add_subcommand("list", "Every plugin on the search path");
  list->add_flag("--json", *json, "print JSON");
  list->callback([json, &exit_code] {
    exit_code = run_guarded([&] {
      const PluginLoader loader;
      if (*json) {
        nlohmann::json all = nlohmann::json::array();
        for (const ClassListing& c : loader.list()) all.push_back(class_json(c));
        fmt::print("{}\n", all.dump(2));
        return kOk;
      }
      if (loader.list().empty()) {
        fmt::print(stderr, "graspkit: no plugins found; searched:");
        for (const auto& dir : loader.search_dirs()) fmt::print(stderr, " {}", dir.string());
        fmt::print(stderr, "\n");
        return kOk;
      }
      fmt::print("{:<20} {:<28} {:<8} {}\n", "name", "interface", "version", "description");
      for (const ClassListing& c : loader.list()) {
        fmt::print("{:<20} {:<28} {:<8} {}\n", c.info.name, c.info.interface_name,
                   fmt::format("{}.{}", c.info.version_major, c.info.version_minor),
                   c.info.description);
      }
      return kOk;
    });
  });

  auto show_name = std::make_shared<std::string>();
  auto show_json = std::make_shared<bool>(false);
  CLI::App* show = plugins->add_subcommand(
      "show", "One plugin's description, parameters and (IndexEvaluators) outputs");
  show->add_option("NAME", *show_name, "plugin class name")->required();
  show->add_flag("--json", *show_json, "print JSON");
  show->callback([show_name, show_json, &exit_code] {
    exit_code = run_guarded([&] {
      const PluginLoader loader;
      const ClassListing& c = loader.find(*show_name);
      if (*show_json) {
        fmt::print("{}\n", class_json(c).dump(2));
      } else {
        print_show(c);
      }
      return kOk;
    });
  });

  struct ManifestOptions {
    std::string library;
    std::string output;
  };
  auto manifest = std::make_shared<ManifestOptions>();
  CLI::App* make = plugins->add_subcommand(
      "manifest", "Write the manifest of a plugin library from its own table (used by the build)");
  make->add_option("LIBRARY", manifest->library, "plugin library (.so)")->required();
  make->add_option("-o,--output", manifest->output, "manifest file to write (default: stdout)");
  make->callback([manifest, &exit_code] {
    exit_code = run_guarded([&] {
      const std::string text = manifest_for_library(manifest->library);
      if (manifest->output.empty()) {
        fmt::print("{}", text);
      } else {
        write_file_atomically(manifest->output, text);
      }
      return kOk;
    });
  });
}

}  // namespace graspkit::cli
