#include "results_dir.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>

namespace graspkit::cli {

std::filesystem::path results_dir(const std::string& chosen, const std::string& command,
                                  const std::string& stem) {
  if (!chosen.empty()) return chosen;
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  return std::filesystem::path("results") /
         fmt::format("{}-{}-{:%Y%m%dT%H%M%SZ}", command, stem, now);
}

}  // namespace graspkit::cli
