#pragma once
// The config loader's and manifest parser's view of the bounded YAML reading in
// graspkit/kinematics/bounded_yaml.hpp (shared with the hand loader): the same checks, thrown as
// ConfigError("name:line:column: ..." or "file: ...").
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace graspkit {

// One document, at most 200 levels of nesting, no self-referential alias, aliases expanding to
// at most kMaxAliasExpansion nodes; checked on the text and the event stream, before anything
// is expanded.
void check_yaml_structure(const std::string& text, const std::string& name);

// A regular file of at most max_bytes, read whole; `kind` names it in messages ("config").
std::string read_yaml_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           std::string_view kind);

}  // namespace graspkit
