#pragma once
// Making MuJoCo's soft contact follow the paper's fingertip law f = k_e dr^2 (Eq. 1 without its
// tiny damping term), by fitting each fingertip pair's solimp/solref.
//
// In MuJoCo 2.2.2 a resting contact of depth d with the direct solref (-s, -b) pushes with
//   f = s imp(d)^2 / (dmax^2 (1 - imp(d)) A) d,     dmax = solimp[1],
// where imp(d) is solimp's impedance curve and A = body_invweight0 (translation) of the two
// bodies, fixed when the model is compiled (engine_core_constraint.c: R = (1 - imp) A / imp,
// K = s / dmax^2, the steady state f = K imp d / R). A fixed impedance would make f linear in d;
// shaping imp(d) instead gives f within 1 % of k_e d^2 from 2 to 4 mm and within 5 % from
// 1.5 to 4 mm (measured by tests/unit/mujoco), the paper's working range. The fitted shape is
// for k_e = 4.2e5 N/m^2; f is linear in s, so another k_e scales s, and dividing by A makes the
// force independent of the object's mass. b = 2 sqrt(s) damps the reference dynamics critically.
//
// The alternative (contacts as detections only and forces applied in mjcb_passive) gives k_e d^2
// exactly but needs a process-wide callback and our own friction, which crept 0.7-0.9 mm in a
// 1 s hold (shared/design/mujoco.md); with the fit, friction is MuJoCo's own elliptic cone.
#include <mujoco/mujoco.h>

namespace graspkit::mujoco_sim {

inline constexpr double kFittedSolimp[5] = {0.6002, 0.8938, 0.00729, 0.0001, 3.259};
inline constexpr double kFittedKe = 4.2e5;          // N/m^2: the law the shape was fitted to
inline constexpr double kFittedStiffness = 225.26;  // s / A at kFittedKe

// The force a fitted contact exerts at rest at depth d (the formula above), for tests and docs.
[[nodiscard]] double fitted_force(double k_e, double depth_m);

// Sets solimp and solref of the pair named `pair` to follow k_e dr^2 between its two geoms'
// bodies. Throws MujocoError when there is no such pair.
void fit_fingertip_pair(mjModel& model, const char* pair, double k_e);

}  // namespace graspkit::mujoco_sim
