#pragma once
// Checks on a YAML text's structure that yaml-cpp does not make, run on the text and the event
// stream before the text becomes a node tree (so nothing is expanded yet):
// - at most 200 levels of nesting (yaml-cpp's recursive parser has no limit: "[[[[..." deep
//   enough overflows the stack);
// - one document only (yaml-cpp's Load silently drops a second one);
// - no alias inside the node its anchor names (`loop: &a [*a]`: a cycle that every recursive
//   walk of the tree follows until the stack overflows);
// - aliases expand to at most kMaxAliasExpansion nodes in total ("billion laughs": 9 levels of
//   10 aliases are 10^9 nodes to every walk, from a few hundred bytes of text).
// Throws ConfigError("name:line:column: ...").
#include <cstddef>
#include <string>

namespace graspkit {

inline constexpr std::size_t kMaxAliasExpansion = 100'000;

void check_yaml_structure(const std::string& text, const std::string& name);

}  // namespace graspkit
