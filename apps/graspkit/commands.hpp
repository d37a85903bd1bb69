#pragma once
#include <CLI/CLI.hpp>

namespace graspkit::cli {

// Each adds its subcommand to `app`; the callback runs it and stores the exit code.
void add_plan_command(CLI::App& app, int& exit_code);
void add_plugins_command(CLI::App& app, int& exit_code);
void add_servo_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_view_command(CLI::App& app, int& exit_code);

}  // namespace graspkit::cli
