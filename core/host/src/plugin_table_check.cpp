#include "plugin_table_check.hpp"

#include <cmath>
#include <set>
#include <string_view>
#include <utility>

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

// The outputs of one class (ABI >= 2): names, kinds, one primary scalar with a direction.
std::string outputs_problem(const ClassRow& row, const ClassOutputs& outputs) {
  if (outputs.count == 0) return "";
  if (outputs.count > kMaxClassParams) {
    return "declares " + std::to_string(outputs.count) + " outputs (more than " +
           std::to_string(kMaxClassParams) + ")";
  }
  if (!outputs.outputs) {
    return "has outputs null but output count " + std::to_string(outputs.count);
  }
  if (std::string_view(row.interface_name) != IndexEvaluator::kInterfaceName) {
    return "declares outputs but is a " + std::string(row.interface_name) +
           " (only IndexEvaluators do)";
  }
  std::set<std::pair<std::string_view, int>> names;
  int primaries = 0;
  for (std::size_t i = 0; i < outputs.count; ++i) {
    const OutputDecl& o = outputs.outputs[i];
    const std::string which = "output " + std::to_string(i);
    if (!o.name || !*o.name) return which + " has no name";
    if (o.kind != OutputKind::kScalar && o.kind != OutputKind::kPerContact) {
      return which + " ('" + o.name + "') has an unknown kind (" + std::to_string(int(o.kind)) +
             ")";
    }
    if (o.better != Better::kNone && o.better != Better::kLarger && o.better != Better::kSmaller) {
      return which + " ('" + o.name + "') has an unknown direction (" +
             std::to_string(int(o.better)) + ")";
    }
    // The plan JSON's index object holds the values beside these keys of its own.
    for (const char* reserved :
         {"status", "reason", "primary", "units", "primary_better", "curves"}) {
      if (std::string_view(o.name) == reserved) {
        return which + " is named '" + reserved +
               "', a key the plan JSON's index object uses itself";
      }
    }
    if (!names.insert({o.name, int(o.kind)}).second) {
      return "declares output '" + std::string(o.name) + "' twice";
    }
    if (o.primary) {
      ++primaries;
      if (o.kind != OutputKind::kScalar) {
        return "output '" + std::string(o.name) + "' is primary but not a scalar";
      }
      if (o.better == Better::kNone) {
        return "primary output '" + std::string(o.name) +
               "' has no direction (better = kLarger or kSmaller)";
      }
    } else if (o.better != Better::kNone) {
      return "output '" + std::string(o.name) + "' has a direction but is not the primary";
    }
  }
  if (primaries != 1) {
    return "declares " + std::to_string(primaries) + " primary outputs (needs exactly one)";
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
    if (table.abi >= 2 && table.class_outputs) {
      if (std::string why = outputs_problem(row, table.class_outputs[i]); !why.empty()) {
        return "class '" + std::string(row.name) + "' " + why;
      }
    }
  }
  return "";
}

}  // namespace graspkit
