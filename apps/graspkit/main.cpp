// graspkit: plan grasps for multi-fingered hands with soft fingertips.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/core/version.hpp"

int main(int argc, char** argv) {
  // Warnings (shadowed plugins, skipped manifests) go to stderr so --json stays clean.
  spdlog::set_default_logger(spdlog::stderr_color_mt("graspkit"));
  spdlog::set_pattern("graspkit: %l: %v");

  CLI::App app{"graspkit: grasp planning for multi-fingered hands with soft fingertips",
               "graspkit"};
  app.set_version_flag("--version", std::string("graspkit ") + graspkit::kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok (an infeasible grasp is a result), 1 usage or config error, "
      "2 plugin error, 3 runtime error, 130 interrupted (run, compare). Docs: docs/cli.md");
  int exit_code = graspkit::cli::kOk;
  graspkit::cli::add_plan_command(app, exit_code);
  graspkit::cli::add_run_command(app, exit_code);
  graspkit::cli::add_compare_command(app, exit_code);
  graspkit::cli::add_view_command(app, exit_code);
  graspkit::cli::add_plugins_command(app, exit_code);
  graspkit::cli::add_servo_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : graspkit::cli::kUsageOrConfigError;
  }
  return exit_code;
}
