#pragma once
// What `graspkit view RESULT` shows, as one JSON document the page reads:
// {"graspkit_view": 1, "kind": "plan" | "run" | "compare", "title", "plans": [plan_scene...],
//  "run": run_animation (kind run), "compare": compare_view (kind compare)}.
//
// RESULT is recognised by its content, not its name:
//   - a JSON file with "cells", "variants", "problems": a compare summary.json (its folder);
//   - a JSON file with "execution" and "feasible": a run JSON (its folder holds the CSVs);
//   - a JSON file with "feasible", "problem", "contacts": a plan JSON;
//   - a folder with summary.json: a compare results folder; with one *-run.json: a run folder.
// Anything else throws ViewInputError naming the file (and the byte of a JSON syntax error).
// A plan or run JSON names its config; the config (as written, else relative to the JSON's
// folder) gives the hand's link shapes and a mesh object. When it cannot be read the scene says
// so and draws the plan's own finger chains and cross-section instead.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "plan_scene.hpp"
#include "run_scene.hpp"

namespace graspkit {
struct PlanResult;
class Config;
}  // namespace graspkit

namespace graspkit::view {

struct ViewDocument {
  nlohmann::json doc;
  std::filesystem::path default_output;  // where the page goes without -o
};

[[nodiscard]] ViewDocument load_view_document(const std::filesystem::path& result);

// The documents for a plan or a run already in memory (graspkit plan|run --view).
[[nodiscard]] nlohmann::json plan_document(const PlanSources& sources, const std::string& title);
[[nodiscard]] nlohmann::json run_document(const PlanSources& sources,
                                          const nlohmann::json& execution, const RunFiles& files,
                                          const std::string& title);

// A plan just made: its document, the hand it used (result.hand_file) and its mesh.
[[nodiscard]] PlanSources sources_from_result(const PlanResult& result, const Config& config);

// The hand and the mesh of the plan's config (plan["config"]), found as written or relative to
// `json_folder`; what cannot be loaded becomes a note.
[[nodiscard]] PlanSources sources_from_plan(const nlohmann::json& plan,
                                            const std::filesystem::path& json_folder);

}  // namespace graspkit::view
