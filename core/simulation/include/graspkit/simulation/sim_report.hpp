#pragma once
// The report fields of a grasp-simulating actuator (`sim`, `mujoco`), in the order they print:
// the same names for both, so reports, compare and scripts read either.
#include <string>
#include <utility>
#include <vector>

#include "graspkit/actuator.hpp"
#include "graspkit/simulation/scenario.hpp"

namespace graspkit::simulation {

// wall_s: the wall time spent integrating (0: real_time_factor 0); csv: the CSV's path or null.
[[nodiscard]] std::vector<std::pair<std::string, ReportValue>> summary_fields(
    const SimSummary& summary, double step_s, double wall_s, const ReportValue& csv);

}  // namespace graspkit::simulation
