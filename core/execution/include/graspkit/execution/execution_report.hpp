#pragma once
// Output of `graspkit run`: the plan (plan_report.hpp) plus the execution.
#include <string>

#include "graspkit/execution/execution.hpp"

namespace graspkit {

// The plan JSON (plan_json) with one more key, `execution`: executed, status, reason, plugin,
// interrupted, timed_out, faults, max_final_joint_error_rad, output_dir, joints_csv, then the
// actuator's report fields in its order. converged, held, final_position_error_m,
// final_rotation_error_rad, max_slip_m and csv are always present (null when the actuator did
// not report them, e.g. when nothing was executed). See docs/cli.md.
std::string run_json(const PlanResult& plan, const std::string& config_name,
                     const ExecutionResult& execution, const std::string& plugin,
                     const std::string& output_dir, const std::string& joints_csv);
std::string execution_table(const ExecutionResult& execution, const std::string& plugin,
                            const std::string& output_dir);

// A file `graspkit run` wrote and what is in it.
struct WrittenFile {
  std::string path;
  std::string what;
};

// One screen: the plan in three lines (status and index, forces, joint targets), the execution's
// status and first `fields` report fields, and the files written (the actuator's own string
// fields that name files come first). The full tables: plan_table + execution_table.
std::string run_summary(const PlanResult& plan, const ExecutionResult& execution,
                        const std::string& plugin, const std::vector<WrittenFile>& files,
                        std::size_t fields = 7);

}  // namespace graspkit
