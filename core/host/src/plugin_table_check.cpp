#include "plugin_table_check.hpp"

#include <cmath>
#include <set>
#include <string_view>

namespace graspkit {
namespace {

bool known_type(ParamType type) {
  switch (type) {
    case ParamType::kBool:
    case ParamType::kInt:
    case ParamType::kDouble:
    case ParamType::kString:
    case ParamType::kVector:
    case ParamType::kMatrix:
      return true;
  }
  return false;
}

std::string param_problem(const ParamDecl& p) {
  if (!p.name || !*p.name) return "has no name";
  if (!known_type(p.type)) return "has an unknown type (" + std::to_string(int(p.type)) + ")";
  if (std::isnan(p.min) || std::isnan(p.max)) return "has a NaN bound";
  if (p.min > p.max) return "has min > max";
  return "";
}

std::string row_problem(const ClassRow& row) {
  if (!row.name || !*row.name) return "has no name";
  if (!row.interface_name || !*row.interface_name) return "has no interface name";
  if (!row.create || !row.destroy) return "has a null create or destroy function";
  if (row.param_count > kMaxClassParams) {
    return "declares " + std::to_string(row.param_count) + " parameters (more than " +
           std::to_string(kMaxClassParams) + ")";
  }
  if (row.param_count > 0 && !row.params) {
    return "has params null but param_count " + std::to_string(row.param_count);
  }
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < row.param_count; ++i) {
    if (std::string why = param_problem(row.params[i]); !why.empty()) {
      return "parameter " + std::to_string(i) + " " + why;
    }
    if (!names.insert(row.params[i].name).second) {
      return "declares parameter '" + std::string(row.params[i].name) + "' twice";
    }
  }
  return "";
}

}  // namespace

std::string plugin_table_problem(const PluginTable& table) {
  if (table.class_count > kMaxTableClasses) {
    return "class_count is " + std::to_string(table.class_count) + " (more than " +
           std::to_string(kMaxTableClasses) + ")";
  }
  if (table.class_count > 0 && !table.classes) {
    return "classes is null but class_count is " + std::to_string(table.class_count);
  }
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < table.class_count; ++i) {
    const ClassRow& row = table.classes[i];
    if (std::string why = row_problem(row); !why.empty()) {
      return "class row " + std::to_string(i) +
             (row.name && *row.name ? " ('" + std::string(row.name) + "')" : "") + " " + why;
    }
    if (!names.insert(row.name).second) {
      return "class '" + std::string(row.name) + "' is listed twice";
    }
  }
  return "";
}

}  // namespace graspkit
