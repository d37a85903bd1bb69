#pragma once
// The problem sections of a config (fingertip:, grasp:, object:) and the top-level layout.
#include <filesystem>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

// Rejects unknown top-level sections (with did-you-mean) and reads fingertip/grasp/object.
GraspProblem problem_from_config(const Config& config);

// The config's `plugin_paths`, resolved against the config file's folder.
std::vector<std::filesystem::path> plugin_paths_from_config(const Config& config);

}  // namespace graspkit
