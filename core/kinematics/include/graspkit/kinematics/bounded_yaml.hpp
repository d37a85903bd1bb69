#pragma once
// Reading text a user names (a config, a hand YAML, its URDF) within limits that yaml-cpp and
// std::ifstream do not set, and checking a YAML text's structure before it becomes a node tree.
// Used by the hand loader here and, through core/src/yaml_structure.cpp (which turns the error
// into a ConfigError), by the config loader and the plugin manifest parser. It lives in the
// kinematics objects, not in core/src, because those objects are also linked on their own
// (the kinematics unit tests) and must not need the rest of libgraspkit.
//
// check_yaml_limits refuses, with "name:line:column: invalid YAML: ...":
// - more than kMaxYamlNesting levels of nesting (yaml-cpp's recursive parser has no limit:
//   "[[[[..." deep enough overflows the stack);
// - a second document (yaml-cpp's Load silently drops it);
// - an alias inside the node its anchor names (`loop: &a [*a]`: a cycle that every recursive
//   walk of the tree follows until the stack overflows);
// - aliases that expand to more than kMaxAliasExpansion nodes in total ("billion laughs": 9
//   levels of 10 aliases are 10^9 nodes to every walk, from a few hundred bytes of text).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace graspkit {

class InputLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxAliasExpansion = 100'000;
inline constexpr int kMaxYamlNesting = 200;

// The whole text of `file`, which must be a regular file of at most `max_bytes` (checked before
// opening it: opening a FIFO blocks, and /dev/zero never ends). `kind` names the file in the
// messages: "FILE: cannot open <kind> file", "FILE: larger than N MiB, the largest <kind> file
// graspkit reads", ...
std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                              std::string_view kind);

// Throws InputLimitError for the cases listed above; `name` starts every message.
void check_yaml_limits(const std::string& text, const std::string& name);

}  // namespace graspkit
