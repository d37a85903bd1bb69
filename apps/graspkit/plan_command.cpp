#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/util/atomic_file.hpp"
#include "graspkit/config/config.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"
#include "page.hpp"
#include "view_document.hpp"

namespace graspkit::cli {

void add_plan_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string config;
    std::vector<std::string> overrides;
    bool json = false;
    bool view = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* plan = app.add_subcommand("plan", "Plan one grasp from a pipeline config");
  plan->add_option("CONFIG", options->config, "pipeline config (YAML)")->required();
  plan->add_option("--set", options->overrides,
                   "override a config key: KEY.PATH=VALUE (VALUE is YAML), repeatable")
      ->type_name("K=V");
  plan->add_flag("--json", options->json, "print one JSON document instead of a table");
  plan->add_flag("--view", options->view,
                 "also write the 3-D page <config>-view.html in the current folder (docs/view.md)");
  plan->footer("An infeasible grasp exits 0 with \"feasible\": false and the reason.");
  plan->callback([options, &exit_code] {
    exit_code = run_guarded([&] {
      const Config config = Config::load_file(options->config, options->overrides);
      const PluginLoader loader(loader_options(config));
      const Pipeline pipeline(config, loader);
      const PlanResult result = pipeline.plan();
      const std::string text =
          options->json ? plan_json(result, config.name()) : plan_table(result);
      std::fwrite(text.data(), 1, text.size(), stdout);
      if (options->view) {
        const std::string stem = std::filesystem::path(options->config).stem().string();
        const std::filesystem::path page = stem + "-view.html";
        write_file_atomically(
            page, view::page_html(view::plan_document(view::sources_from_result(result, config),
                                                      stem + " (plan)")));
        fmt::print(stderr, "graspkit: wrote the 3-D view {}\n", page.string());
      }
      return kOk;
    });
  });
}

}  // namespace graspkit::cli
