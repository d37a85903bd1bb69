#pragma once
#include <filesystem>
#include <string>

namespace graspkit::cli {

// results/<command>-<stem>-<UTC time>/ (e.g. results/run-paper_pentagon-20261213T062700Z), or
// `chosen` when the user gave --output.
std::filesystem::path results_dir(const std::string& chosen, const std::string& command,
                                  const std::string& stem);

}  // namespace graspkit::cli
