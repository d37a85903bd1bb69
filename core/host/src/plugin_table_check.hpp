#pragma once
// Checks a plugin table (after its ABI number and build tag matched) before any of it is used:
// every pointer the host follows is non-null where a count says there is data, counts are
// plausible, names are there, parameter types are known and ranges are ordered. A table built
// by GRASPKIT_PLUGIN_LIBRARY always passes; a hand-written or corrupted one gets a message
// instead of a crash. Strings are trusted to be NUL-terminated (nothing can check that).
#include <string>

#include "graspkit/plugin.hpp"

namespace graspkit {

inline constexpr std::size_t kMaxTableClasses = 4096;
inline constexpr std::size_t kMaxClassParams = 4096;

// "" when the table is usable, else what is wrong with it (e.g. "classes is null but
// class_count is 3").
std::string plugin_table_problem(const PluginTable& table);

}  // namespace graspkit
