#include "graspkit/execution/execution_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "graspkit/pipeline/plan_report.hpp"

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
  x["interrupted_by"] =
      e.interrupted_by.empty() ? ordered_json(nullptr) : ordered_json(e.interrupted_by);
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

std::string run_summary(const PlanResult& plan, const ExecutionResult& e, const std::string& plugin,
                        const std::vector<WrittenFile>& files, std::size_t fields) {
  std::string out = fmt::format("plan         {}", plan.feasible ? "feasible" : "infeasible");
  if (!plan.forces.method_used.empty()) out += fmt::format(" ({})", plan.forces.method_used);
  if (plan.index && !plan.index->primary.empty() &&
      plan.index->scalars.count(plan.index->primary)) {
    out += fmt::format("; {} = {:.6g}", plan.index->primary,
                       plan.index->scalars.at(plan.index->primary));
  }
  out += "\n";
  if (!plan.reason.empty()) out += fmt::format("reason       {}\n", plan.reason);
  if (plan.forces.status == StageStatus::kOk && !plan.forces.normal_n.empty()) {
    out += "forces [N]   n";
    for (double n : plan.forces.normal_n) out += fmt::format(" {:.4f}", n);
    out += "   t";
    for (double t : plan.forces.tangential_n) out += fmt::format(" {:.4f}", t);
    out += "\n";
  }
  if (plan.ik) {
    out += "joints [rad]";
    std::size_t k = 0;
    for (std::size_t f = 0; f < plan.joints_per_finger.size(); ++f) {
      out += fmt::format("{}f{}", f ? "   " : " ", f + 1);
      for (std::size_t j = 0; j < plan.joints_per_finger[f] && k < plan.ik->q_rad.size(); ++j) {
        out += fmt::format(" {:.4f}", plan.ik->q_rad[k++]);
      }
    }
    out += "\n";
  }
  out += fmt::format("execution    {} ({}): {}\n", e.executed ? "done" : "not executed", plugin,
                     to_string(e.status));
  if (!e.reason.empty()) out += fmt::format("reason       {}\n", e.reason);
  std::size_t shown = 0, hidden = 0;
  for (const auto& [name, value] : e.report.fields) {
    if (std::holds_alternative<std::string>(value) && name == "csv") continue;  // listed as a file
    if (shown < fields) {
      out += fmt::format("  {:<26} {}\n", name, value_text(value));
      ++shown;
    } else {
      ++hidden;
    }
  }
  if (hidden) out += fmt::format("  ({} more: --details, or the run JSON)\n", hidden);
  for (std::size_t i = 0; i < files.size(); ++i) {
    out += fmt::format("{:<13}{}  ({})\n", i == 0 ? "files" : "", files[i].path, files[i].what);
  }
  return out;
}

}  // namespace graspkit
