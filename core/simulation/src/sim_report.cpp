#include "graspkit/simulation/sim_report.hpp"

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
  return fields;
}

}  // namespace graspkit::simulation
