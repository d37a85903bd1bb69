#pragma once
// Plan output: one JSON document (machine) or a short table (human).
#include <string>

#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {

// Keys: feasible, reason, method_used, contacts {points, normals}, forces {normal, tangential,
// vectors}, deformation, fingertip_targets, index {<scalars>, <per-contact>, curves}, timing_s,
// stages (plugin, library, every parameter value), problem, graspkit_version. See docs/cli.md.
std::string plan_json(const PlanResult& result, const std::string& config_name);
std::string plan_table(const PlanResult& result);

}  // namespace graspkit
