#include "fingertip_contact.hpp"

#include <cmath>
#include <string>

#include "mujoco_errors.hpp"

namespace graspkit::mujoco_sim {
namespace {

// solimp's impedance curve (MuJoCo's getimpedance for the shape above, margin 0).
double impedance(double depth_m) {
  const double* s = kFittedSolimp;
  const double x = std::abs(depth_m) / s[2];
  if (x >= 1) return s[1];
  if (x <= 0) return s[0];
  const double y = x <= s[3] ? std::pow(x, s[4]) / std::pow(s[3], s[4] - 1)
                             : 1 - std::pow(1 - x, s[4]) / std::pow(1 - s[3], s[4] - 1);
  return s[0] + y * (s[1] - s[0]);
}

}  // namespace

double fitted_force(double k_e, double depth_m) {
  const double imp = impedance(depth_m);
  const double dmax = kFittedSolimp[1];
  // s / A = kFittedStiffness k_e / kFittedKe: A cancels.
  return kFittedStiffness * k_e / kFittedKe * imp * imp / (dmax * dmax * (1 - imp)) * depth_m;
}

void fit_fingertip_pair(mjModel& m, const char* pair, double k_e) {
  const int id = mj_name2id(&m, mjOBJ_PAIR, pair);
  if (id < 0) throw MujocoError(std::string("MuJoCo model: no contact pair ") + pair);
  const int b1 = m.geom_bodyid[m.pair_geom1[id]];
  const int b2 = m.geom_bodyid[m.pair_geom2[id]];
  const double A = m.body_invweight0[2 * b1] + m.body_invweight0[2 * b2];
  const double s = kFittedStiffness * k_e / kFittedKe * A;
  m.pair_solref[mjNREF * id] = -s;
  m.pair_solref[mjNREF * id + 1] = -2 * std::sqrt(s);
  for (int k = 0; k < mjNIMP; ++k) m.pair_solimp[mjNIMP * id + k] = kFittedSolimp[k];
}

}  // namespace graspkit::mujoco_sim
