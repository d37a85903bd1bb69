#include "graspkit/simulation/sim_record.hpp"

#include <fmt/format.h>

namespace graspkit::simulation {

std::string samples_csv(const std::vector<Sample>& samples, std::size_t fingers, bool torsion) {
  std::string out = "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,hand_lift_m";
  for (std::size_t i = 1; i <= fingers; ++i) {
    out += fmt::format(",fn_{0}_N,ft_{0}_N,dr_{0}_m,slip_{0}_m,contact_{0}", i);
  }
  // Appended, so the point contact's columns keep their positions.
  for (std::size_t i = 1; torsion && i <= fingers; ++i) out += fmt::format(",m_{}_Nm", i);
  for (std::size_t i = 1; torsion && i <= fingers; ++i) out += fmt::format(",use_{}", i);
  out += '\n';
  for (const Sample& s : samples) {
    out += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", s.t_s,
                       s.p_WO.x(), s.p_WO.y(), s.p_WO.z(), s.rpy.x(), s.rpy.y(), s.rpy.z(),
                       s.hand_lift_m);
    for (const FingerSample& f : s.fingers) {
      out += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g},{}", f.normal_n, f.tangential_n,
                         f.depth_m, f.slip_m, f.mode);
    }
    if (torsion) {
      for (const FingerSample& f : s.fingers) out += fmt::format(",{:.10g}", f.moment_nm);
      for (const FingerSample& f : s.fingers) out += fmt::format(",{:.10g}", f.friction_use);
    }
    out += '\n';
  }
  return out;
}

}  // namespace graspkit::simulation
