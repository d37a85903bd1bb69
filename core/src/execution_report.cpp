#include "graspkit/core/execution_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "graspkit/core/plan_report.hpp"

namespace graspkit {
namespace {

using nlohmann::ordered_json;

constexpr const char* kFixedKeys[] = {
    "converged", "held", "final_position_error_m", "final_rotation_error_rad", "max_slip_m", "csv"};

ordered_json value_json(const ReportValue& v) {
  return std::visit(
      [](const auto& x) -> ordered_json {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) {
          return nullptr;
        } else {
          return x;
        }
      },
      v);
}

std::string value_text(const ReportValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "-";
        } else if constexpr (std::is_same_v<T, bool>) {
          return x ? "yes" : "no";
        } else if constexpr (std::is_same_v<T, double>) {
          return fmt::format("{:.6g}", x);
        } else {
          return x;
        }
      },
      v);
}

}  // namespace

std::string run_json(const PlanResult& plan, const std::string& config_name,
                     const ExecutionResult& e, const std::string& plugin,
                     const std::string& output_dir, const std::string& joints_csv) {
  ordered_json doc = ordered_json::parse(plan_json(plan, config_name));
  ordered_json x;
  x["executed"] = e.executed;
  x["status"] = to_string(e.status);
  x["reason"] = e.reason;
  x["plugin"] = plugin;
  x["interrupted"] = e.interrupted;
  x["timed_out"] = e.timed_out;
  x["faults"] = e.faults;
  x["max_final_joint_error_rad"] = e.max_final_joint_error_rad;
  x["output_dir"] = output_dir;
  x["joints_csv"] = joints_csv.empty() ? ordered_json(nullptr) : ordered_json(joints_csv);
  for (const char* key : kFixedKeys) x[key] = nullptr;
  for (const auto& [name, value] : e.report.fields) x[name] = value_json(value);
  x["actuator_status"] = to_string(e.report.status);
  x["actuator_reason"] = e.report.reason;
  x["actuator_faults"] = e.report.faults;
  doc["execution"] = x;
  return doc.dump(2) + "\n";
}

std::string execution_table(const ExecutionResult& e, const std::string& plugin,
                            const std::string& output_dir) {
  std::string out =
      fmt::format("\nexecution    {} ({})\n", e.executed ? "done" : "not executed", plugin);
  out += fmt::format("status       {}\n", to_string(e.status));
  if (!e.reason.empty()) out += fmt::format("reason       {}\n", e.reason);
  for (const auto& [name, value] : e.report.fields) {
    out += fmt::format("  {:<26} {}\n", name, value_text(value));
  }
  if (e.executed) {
    out +=
        fmt::format("  {:<26} {:.6g}\n", "max_final_joint_error_rad", e.max_final_joint_error_rad);
  }
  if (!output_dir.empty()) out += fmt::format("files        {}\n", output_dir);
  return out;
}

}  // namespace graspkit
