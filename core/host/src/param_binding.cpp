#include "graspkit/host/param_binding.hpp"

#include <cmath>
#include <sstream>

#include "graspkit/util/did_you_mean.hpp"

namespace graspkit {
namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "nothing (null)";
    default: return "an undefined value";
  }
}

std::string range_text(const ParamInfo& p) {
  std::ostringstream out;
  out << "[" << p.min << ", " << p.max << "]";
  if (!p.unit.empty()) out << " " << p.unit;
  return out.str();
}

// A quoted scalar ('0.5', "true") or one tagged !!str is a string by YAML's own rules, even
// when its text reads as a number: only plain (or numerically tagged) scalars are numbers.
bool is_string_scalar(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

template <class Fail>
void require_plain(const YAML::Node& node, const char* expected, Fail&& fail) {
  if (is_string_scalar(node)) {
    fail(node, std::string("expected ") + expected + ", got the string " + describe(node) +
                   " (quoted or !!str; write it without quotes)");
  }
}

// The parsing is independent of where errors go: `fail` receives a message and never returns.
template <class Fail>
double number(const YAML::Node& node, const ParamInfo& p, Fail&& fail) {
  if (!node.IsScalar()) fail(node, "expected a number, got " + describe(node));
  require_plain(node, "a number", fail);
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || std::isnan(value)) {
    fail(node, "expected a number, got " + describe(node));
  }
  // .inf passes every open range and then becomes null in the JSON: no quantity here is infinite.
  if (!std::isfinite(value)) fail(node, "expected a finite number, got " + describe(node));
  if (value < p.min || value > p.max) {
    std::ostringstream out;
    out << "value " << value << " is out of range " << range_text(p);
    fail(node, out.str());
  }
  return value;
}

template <class Fail>
ParamValue convert(const YAML::Node& node, const ParamInfo& p, Fail&& fail) {
  switch (p.type) {
    case ParamType::kBool: {
      bool value = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
        fail(node, "expected true or false, got " + describe(node));
      }
      require_plain(node, "true or false", fail);
      return value;
    }
    case ParamType::kInt: {
      long long value = 0;
      if (node.IsScalar()) require_plain(node, "an integer", fail);
      if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
        fail(node, "expected an integer, got " + describe(node));
      }
      number(node, p, fail);
      return static_cast<std::int64_t>(value);
    }
    case ParamType::kDouble:
      return number(node, p, fail);
    case ParamType::kString: {
      if (!node.IsScalar()) fail(node, "expected a string, got " + describe(node));
      const std::string value = node.Scalar();
      if (!p.choices.empty()) {
        std::vector<std::string> options;
        std::stringstream split(p.choices);
        for (std::string option; std::getline(split, option, '|');) options.push_back(option);
        if (std::find(options.begin(), options.end(), value) == options.end()) {
          fail(node, "'" + value + "' is not one of " + p.choices + did_you_mean(value, options));
        }
      }
      return value;
    }
    case ParamType::kVector: {
      if (!node.IsSequence()) fail(node, "expected a list of numbers, got " + describe(node));
      std::vector<double> values;
      for (std::size_t i = 0; i < node.size(); ++i) values.push_back(number(node[i], p, fail));
      return values;
    }
    case ParamType::kMatrix: {
      if (!node.IsSequence()) fail(node, "expected a list of lists of numbers, got " + describe(node));
      ParamMatrix rows;
      for (std::size_t i = 0; i < node.size(); ++i) {
        const YAML::Node row = node[i];
        if (!row.IsSequence()) fail(row, "expected a list of numbers, got " + describe(row));
        std::vector<double> values;
        for (std::size_t j = 0; j < row.size(); ++j) values.push_back(number(row[j], p, fail));
        rows.push_back(std::move(values));
      }
      return rows;
    }
  }
  fail(node, "unsupported parameter type");
  return false;
}

}  // namespace

std::vector<ParamInfo> param_infos(std::span<const ParamDecl> decls) {
  std::vector<ParamInfo> infos;
  for (const ParamDecl& d : decls) infos.push_back(ParamInfo::from_decl(d));
  return infos;
}

ParamValue parse_default(const ParamInfo& p) {
  if (!p.default_yaml) throw std::invalid_argument("parameter '" + p.name + "' has no default");
  YAML::Node node;
  try {
    node = YAML::Load(*p.default_yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("default of '" + p.name + "' is not YAML: " + e.msg);
  }
  auto fail = [&](const YAML::Node&, const std::string& message) -> void {
    throw std::invalid_argument("default '" + *p.default_yaml + "' of '" + p.name + "': " + message);
  };
  return convert(node, p, fail);
}

Params bind_params(const std::vector<ParamInfo>& declared, const YAML::Node& node,
                   const Config& config, const std::string& key_path) {
  Params params;
  const bool present = node.IsDefined() && !node.IsNull();
  if (present && !node.IsMap()) {
    config.fail(node, key_path, "expected a mapping of parameters, got " + describe(node));
  }
  std::vector<std::string> names;
  for (const ParamInfo& p : declared) names.push_back(p.name);
  if (present) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::find(names.begin(), names.end(), key) == names.end()) {
        std::string known;
        for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
        config.fail(it->first, key_path + "." + key,
                    "unknown key" + did_you_mean(key, names) +
                        (known.empty() ? "; this takes no parameters" : "; known: " + known));
      }
    }
  }
  for (const ParamInfo& p : declared) {
    const std::string path = key_path + "." + p.name;
    const YAML::Node value = present ? node[p.name] : YAML::Node();
    if (!value.IsDefined() || value.IsNull()) {
      if (!p.default_yaml) {
        config.fail(present ? node : YAML::Node(), path,
                    "missing required " + std::string(to_string(p.type)) + " parameter" +
                        (p.doc.empty() ? "" : " (" + p.doc + ")"));
      }
      params.set(p.name, parse_default(p));
      continue;
    }
    auto fail = [&](const YAML::Node& at, const std::string& message) -> void {
      config.fail(at, path, message);
    };
    params.set(p.name, convert(value, p, fail));
  }
  return params;
}

std::string format_value(const ParamValue& value) {
  std::ostringstream out;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          out << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          out << "[";
          for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
          out << "]";
        } else if constexpr (std::is_same_v<T, ParamMatrix>) {
          out << "[";
          for (std::size_t i = 0; i < v.size(); ++i) {
            out << (i ? ", " : "") << "[";
            for (std::size_t j = 0; j < v[i].size(); ++j) out << (j ? ", " : "") << v[i][j];
            out << "]";
          }
          out << "]";
        } else {
          out << v;
        }
      },
      value);
  return out.str();
}

}  // namespace graspkit
