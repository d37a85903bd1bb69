#include "graspkit/simulation/sim_report.hpp"

#include <cstdio>

namespace graspkit::simulation {

std::vector<std::pair<std::string, ReportValue>> summary_fields(const SimSummary& s, double step_s,
                                                                double wall_s,
                                                                const ReportValue& csv) {
  ReportValue held;
  if (s.held) held = *s.held;
  std::vector<std::pair<std::string, ReportValue>> fields = {
      {"converged", s.converged},
      {"held", held},
      {"final_position_error_m", s.final_position_error_m},
      {"final_rotation_error_rad", s.final_rotation_error_rad},
      {"max_slip_m", s.max_slip_m},
      {"csv", csv},
      {"lost", s.lost},
      {"settling_time_s", s.settling_time_s},
      {"final_x_m", s.final_position_m.x()},
      {"final_y_m", s.final_position_m.y()},
      {"final_z_m", s.final_position_m.z()},
      {"final_roll_rad", s.final_rpy_rad.x()},
      {"final_pitch_rad", s.final_rpy_rad.y()},
      {"final_yaw_rad", s.final_rpy_rad.z()},
      {"contacts_at_hold_end", static_cast<double>(s.contacts_at_hold_end)},
      {"contacts_at_end", static_cast<double>(s.contacts_at_end)},
      {"max_speed_in_window_m_s", s.max_speed_in_window_m_s},
      {"max_torque_ratio", s.max_torque_ratio},
      {"simulated_s", s.simulated_s},
      {"steps", static_cast<double>(s.steps)},
      {"step_s", step_s},
      {"real_time_factor", wall_s > 0 ? s.simulated_s / wall_s : 0.0}};
  if (s.held) fields.emplace_back("lift_error_m", s.lift_error_m);
  // Only for start: approach, so the reports of runs from the targets keep their fields.
  if (s.report_closing) {
    if (!s.approach.empty()) fields.emplace_back("approach", s.approach);
    fields.emplace_back("closed", s.closed);
    ReportValue spread;
    if (s.closed) spread = s.touch_spread_s;
    fields.emplace_back("touch_spread_s", spread);
    fields.emplace_back("closing_slide_m", s.closing_slide_m);
    fields.emplace_back("closing_rotation_rad", s.closing_rotation_rad);
  }
  // Only with torsional friction (spatial soft-finger plans), per finger i from 1: what the
  // contacts used of their limit surface from the hold's start to the end.
  if (s.torsion) {
    char key[48];
    for (std::size_t i = 0; i < s.max_moment_nm.size(); ++i) {
      std::snprintf(key, sizeof key, "max_torsion_nm_%zu", i + 1);
      fields.emplace_back(key, s.max_moment_nm[i]);
      std::snprintf(key, sizeof key, "max_torsion_use_%zu", i + 1);
      fields.emplace_back(key, s.max_torsion_use[i]);
      std::snprintf(key, sizeof key, "max_friction_use_%zu", i + 1);
      fields.emplace_back(key, s.max_friction_use[i]);
    }
  }
  return fields;
}

}  // namespace graspkit::simulation
