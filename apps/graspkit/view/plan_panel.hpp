#pragma once
// The side panel of a plan: its numbers as text, formatted here (not in the page) so that the
// same plan always shows the same digits. Sections are {title, rows: [[key, value]...]} or
// {title, header: [...], table: [[...]...]}; keys of the plan document that are absent (a plan
// without a hand, an infeasible plan) leave their section out.
#include <nlohmann/json.hpp>

namespace graspkit::view {

[[nodiscard]] nlohmann::json plan_panel(const nlohmann::json& plan);

// A number as the panel shows it: `digits` significant digits, "-" when null or not finite.
[[nodiscard]] std::string panel_number(const nlohmann::json& value, int digits = 4);

}  // namespace graspkit::view
