#pragma once
// A compare results folder as a view: the table problems x variants (every measure's primary
// value per cell, feasibility, reason) from summary.json, and each finished cell's plan as a
// scene. The folder does not store the cells' contacts, so each cell is planned again exactly as
// `graspkit compare` planned it (the problem's config with the problem's overrides, then the
// variant's; summary.json records both). Planning is deterministic, so the scene is the cell's
// plan; the re-planned normal forces are compared with summary.json's and a difference is
// shown as a note on the cell.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace graspkit::view {

// {"problems": [names], "variants": [names], "measures": [{name, primary}], "default_measure",
// "cells": [{problem, variant, planned, feasible, reason, method, values: {measure: value},
// plan: index into "plans" or null, note}], "plans": [plan_scene ...]}.
// Throws ViewInputError when summary.json is not a compare summary or a problem's config is gone.
[[nodiscard]] nlohmann::json compare_view(const std::filesystem::path& folder,
                                          const nlohmann::json& summary);

}  // namespace graspkit::view
