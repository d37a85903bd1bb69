// graspkit run: plan + IK + execute on the configured actuator (default: the simulator).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/util/atomic_file.hpp"
#include "graspkit/config/config.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/execution/execution_report.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"
#include "page.hpp"
#include "results_dir.hpp"
#include "sigint_scope.hpp"
#include "view_document.hpp"

namespace graspkit::cli {

void add_run_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string config;
    std::vector<std::string> overrides;
    bool json = false;
    bool details = false;
    std::string output;
    bool view = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* run = app.add_subcommand("run", "Plan one grasp and execute it on an actuator");
  run->add_option("CONFIG", options->config, "pipeline config (YAML)")->required();
  run->add_option("--set", options->overrides,
                  "override a config key: KEY.PATH=VALUE (VALUE is YAML), repeatable")
      ->type_name("K=V");
  run->add_flag("--json", options->json,
                "print one JSON document: the plan plus an `execution` object");
  run->add_flag("--details", options->details,
                "print the full plan and execution tables instead of the one-screen summary");
  run->add_option("--output", options->output,
                  "folder for the files (default results/run-<config>-<UTC time>/)")
      ->type_name("DIR");
  run->add_flag("--view", options->view,
                "also write the 3-D page <config>-view.html into the output folder (docs/view.md)");
  run->footer(
      "Without stages.actuator in the config the actuator is `sim`. An infeasible plan "
      "or a failed execution is a result: exit 0 with the reason; Ctrl-C stops cleanly "
      "(actuator deactivated), exit 130; SIGTERM, SIGHUP, SIGQUIT likewise, exit 128 + signal.");
  run->callback([options, &exit_code] {
    exit_code = run_guarded([&]() -> int {
      Config config = Config::load_file(options->config, options->overrides);
      const YAML::Node stages = config.root()["stages"];
      // No actuator named (no stage, or only --set stages.actuator.with.*): the simulator.
      const YAML::Node actuator = stages.IsMap() ? stages["actuator"] : YAML::Node();
      if (!actuator.IsDefined() || actuator.IsNull() ||
          (actuator.IsMap() && !actuator["plugin"].IsDefined())) {
        std::vector<std::string> with_sim = options->overrides;
        with_sim.push_back("stages.actuator.plugin=sim");
        config = Config::load_file(options->config, with_sim);
      }
      const ExecutionOptions execution = execution_options(config);
      const PluginLoader loader(loader_options(config));
      const Pipeline pipeline(config, loader);
      const PlanResult plan = pipeline.plan();
      std::string plugin;
      for (const StageInfo& s : plan.stages) {
        if (s.stage == "actuator") plugin = s.plugin;
      }
      const std::string stem = std::filesystem::path(options->config).stem().string();
      // Before the execution: a folder that cannot take the files fails now, not after the
      // motion, and an older run's files never end up beside this run's.
      const RunOutput output(options->output, stem);
      const std::filesystem::path& dir = output.dir();
      ExecutionResult result;
      {
        // SIGTERM, SIGHUP and SIGQUIT too: a killed run still deactivates and leaves its record.
        StopSignalScope stop({SIGINT, SIGTERM, SIGHUP, SIGQUIT});
        result = execute_plan(plan, *pipeline.actuator(), plugin, execution, dir, stem, stop.flag(),
                              stop.signal());
      }
      std::vector<WrittenFile> files;
      std::vector<std::filesystem::path> written;
      const std::string run_file = (dir / (stem + "-run.json")).string();
      files.push_back({run_file, "plan + execution: the --json document"});
      for (const auto& [name, value] : result.report.fields) {
        if (name == "csv" && std::holds_alternative<std::string>(value)) {
          files.push_back({std::get<std::string>(value), "the " + plugin + " actuator's record"});
          written.emplace_back(std::get<std::string>(value));
        }
      }
      std::string joints_csv;
      if (result.executed) {
        joints_csv = (dir / (stem + "-joints.csv")).string();
        write_file_atomically(joints_csv, joint_samples_csv(result));
        files.push_back({joints_csv, "commanded and read joint angles"});
        written.emplace_back(joints_csv);
      }
      const std::string doc =
          run_json(plan, config.name(), result, plugin, dir.string(), joints_csv);
      write_file_atomically(run_file, doc);
      written.emplace_back(run_file);
      if (options->view) {
        view::RunFiles view_files;
        for (const auto& [name, value] : result.report.fields) {
          if (name == "csv" && std::holds_alternative<std::string>(value))
            view_files.sim_csv = std::get<std::string>(value);
        }
        view_files.joints_csv = joints_csv;
        const std::string page = (dir / (stem + "-view.html")).string();
        write_file_atomically(
            page, view::page_html(view::run_document(view::sources_from_result(plan, config),
                                                     nlohmann::json::parse(doc)["execution"],
                                                     view_files, stem + " (run)")));
        files.push_back({page, "the 3-D view of the plan and the run: open it in a browser"});
        written.emplace_back(page);
      }
      output.record(written);
      const std::string text =
          options->json      ? doc
          : options->details ? plan_table(plan) + execution_table(result, plugin, dir.string())
                             : run_summary(plan, result, plugin, files);
      std::fwrite(text.data(), 1, text.size(), stdout);
      if (result.interrupted && g_stop_signal.load() != 0) {
        return exit_code_for_signal(g_stop_signal.load());
      }
      return result.interrupted ? kInterrupted : kOk;
    });
  });
}

}  // namespace graspkit::cli
