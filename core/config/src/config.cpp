#include "graspkit/config/config.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "graspkit/config/yaml_structure.hpp"

namespace graspkit {
namespace fs = std::filesystem;

namespace {

std::string position(const std::string& name, const YAML::Mark& mark) {
  std::ostringstream out;
  out << name;
  if (mark.line >= 0) out << ":" << mark.line + 1 << ":" << mark.column + 1;
  return out.str();
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// yaml-cpp keeps every pair of a mapping with repeated keys but lookups see only the first, so
// a repeated key would be ignored without a word. Walk the tree and refuse them.
void reject_duplicates(const YAML::Node& node, const std::string& name, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) {
        throw ConfigError(position(name, it->first.Mark()) + ": " +
                          (path.empty() ? "top level" : path) + ": keys must be plain names");
      }
      const std::string key = it->first.Scalar();
      const std::string key_path = child_path(path, key);
      if (auto [previous, inserted] = seen.emplace(key, it->first.Mark()); !inserted) {
        throw ConfigError(position(name, it->first.Mark()) + ": " + key_path +
                          ": duplicate key (first defined at line " +
                          std::to_string(previous->second.line + 1) + ")");
      }
      reject_duplicates(it->second, name, key_path);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      reject_duplicates(node[i], name, path + "[" + std::to_string(i) + "]");
    }
  }
}

// yaml-cpp lets a quoted scalar run to the end of the file ("abc with no closing quote swallows
// every following line into one string) without an error. A quote that opens a scalar and is
// never closed is always a mistake in a config, so look for one before parsing.
void reject_unterminated_quote(const std::string& text, const std::string& name) {
  enum class In { kPlain, kDouble, kSingle } state = In::kPlain;
  int line = 1, column = 0, open_line = 0, open_column = 0;
  char previous = '\n';  // last non-blank character on the current line, '\n' at its start
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      if (state == In::kPlain) previous = '\n';
      continue;
    }
    switch (state) {
      case In::kPlain:
        if (c == '#' && (previous == '\n' || i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
          while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
          continue;
        }
        if ((c == '"' || c == '\'') && std::string_view("\n:-[{,?").find(previous) != std::string_view::npos) {
          state = c == '"' ? In::kDouble : In::kSingle;
          open_line = line;
          open_column = column;
        }
        if (c != ' ' && c != '\t') previous = c;
        break;
      case In::kDouble:
        if (c == '\\') {
          ++i;
          ++column;
        } else if (c == '"') {
          state = In::kPlain;
          previous = c;
        }
        break;
      case In::kSingle:
        if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          ++i;
          ++column;
        } else if (c == '\'') {
          state = In::kPlain;
          previous = c;
        }
        break;
    }
  }
  if (state != In::kPlain) {
    throw ConfigError(name + ":" + std::to_string(open_line) + ":" + std::to_string(open_column) +
                      ": invalid YAML: this quoted string is never closed");
  }
}

YAML::Node parse(const std::string& text, const std::string& name) {
  reject_unterminated_quote(text, name);
  check_yaml_structure(text, name);  // one document, no alias cycles, no alias bombs
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(position(name, e.mark) + ": invalid YAML: " + e.msg);
  }
}

std::string read_config_text(const fs::path& file) {
  return read_yaml_file(file, kMaxConfigBytes, "config");  // a regular file, at most 16 MiB
}

}  // namespace

Config Config::load_file(const fs::path& file, const std::vector<std::string>& overrides) {
  return load_string(read_config_text(file), file.string(), fs::absolute(file).parent_path(),
                     overrides);
}

Config Config::load_string(const std::string& yaml, const std::string& name,
                           const fs::path& base_dir, const std::vector<std::string>& overrides) {
  Config config;
  config.name_ = name;
  config.base_dir_ = base_dir;
  config.root_ = parse(yaml, name);
  if (config.root_.IsNull()) config.root_ = YAML::Node(YAML::NodeType::Map);
  if (!config.root_.IsMap()) {
    throw ConfigError(position(name, config.root_.Mark()) +
                      ": the config must be a mapping of sections (fingertip:, grasp:, ...)");
  }
  reject_duplicates(config.root_, name, "");
  for (const std::string& assignment : overrides) config.apply_override(assignment);
  return config;
}

void Config::apply_override(const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw ConfigError(where + ": expected KEY=VALUE, e.g. stages.forces.with.maximize_psi=false");
  }
  const std::string key_path = assignment.substr(0, equals);
  if (assignment.find_first_not_of(" \t", equals + 1) == std::string::npos) {
    // An empty value parses as null, which reads as "use the default": never what was meant.
    throw ConfigError(where + ": no value after '='; give one (KEY=VALUE; KEY=null for none)");
  }
  std::vector<std::string> keys;
  std::stringstream split(key_path);
  for (std::string key; std::getline(split, key, '.');) {
    if (key.empty()) throw ConfigError(where + ": empty name in key path '" + key_path + "'");
    keys.push_back(key);
  }
  YAML::Node value = parse(assignment.substr(equals + 1), where);
  reject_duplicates(value, where, key_path);

  // yaml-cpp nodes are references: walk with reset(), since operator= would assign the value.
  YAML::Node current;
  current.reset(root_);
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked = child_path(walked, keys[i]);
    YAML::Node next = current[keys[i]];
    if (next.IsNull() || !next.IsDefined()) {
      current[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(current[keys[i]]);
    } else if (!next.IsMap()) {
      throw ConfigError(where + ": '" + walked + "' is not a mapping, so it has no key '" +
                        keys[i + 1] + "'");
    }
    current.reset(next);
  }
  current[keys.back()] = value;
  overrides_[key_path] = assignment;
}

fs::path Config::resolve_path(const std::string& written) const {
  const fs::path path(written);
  return (path.is_absolute() ? path : base_dir_ / path).lexically_normal();
}

std::string Config::where(const YAML::Node& node, std::string_view key_path) const {
  // The longest overridden prefix of key_path names the override that produced the node.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& prefix = it->first;
    if (key_path == prefix ||
        (key_path.size() > prefix.size() && key_path.substr(0, prefix.size()) == prefix &&
         (key_path[prefix.size()] == '.' || key_path[prefix.size()] == '['))) {
      return "--set " + it->second;
    }
  }
  return position(name_, node.IsDefined() ? node.Mark() : YAML::Mark::null_mark());
}

void Config::fail(const YAML::Node& node, std::string_view key_path,
                  const std::string& message) const {
  throw ConfigError(where(node, key_path) + ": " + std::string(key_path) + ": " + message);
}

}  // namespace graspkit
