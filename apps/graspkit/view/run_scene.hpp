#pragma once
// A run's animation: the simulated object pose, the hand lift and the per-finger contact forces
// from the actuator's time series (`<config>-sim.csv`), and the hand's frames at every shown
// instant from the read joint angles (`<config>-joints.csv`, linearly interpolated; the lift
// raises the palm along +z of O). At most `max_frames` instants are kept (every k-th row and
// the last), which is what the page animates and plots.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "plan_scene.hpp"

namespace graspkit::view {

struct RunFiles {
  std::filesystem::path sim_csv;     // required
  std::filesystem::path joints_csv;  // optional: empty, the hand stays at the joint targets
};

// {"t": [s], "object": [[x, y, z, roll, pitch, yaw]], "lift": [m], "fn", "ft", "dr", "slip",
// "mode": [[per finger]], "hand_frames": [[frame_json per frame]] (with a hand model),
// "tips": [[[x, y, z] per finger]] (without one)}. Throws ViewInputError for a bad CSV.
[[nodiscard]] nlohmann::json run_animation(const PlanSources& plan, const RunFiles& files,
                                           std::size_t max_frames = 800);

// The execution object of a run JSON as panel rows (plan_panel.hpp's section layout).
[[nodiscard]] nlohmann::json execution_panel(const nlohmann::json& execution);

}  // namespace graspkit::view
