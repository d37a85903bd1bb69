#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace graspkit {

// Names from `candidates` close to `word` (edit distance, case-insensitive), best first.
std::vector<std::string> close_names(std::string_view word,
                                     const std::vector<std::string>& candidates);

// " (did you mean 'a' or 'b'?)" or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace graspkit
