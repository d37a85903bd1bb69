#pragma once
// The time series a simulation records, and its CSV form.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace graspkit::simulation {

struct FingerSample {
  double normal_n = 0.0;      // f_n
  double tangential_n = 0.0;  // |F_t|
  double depth_m = 0.0;       // dr
  double slip_m = 0.0;        // total slip so far
  int mode = 0;               // 0 no contact, 1 stick, 2 slip
  double moment_nm = 0.0;     // torsion: the moment on the object about the inward normal
  double friction_use = 0.0;  // ||(|F_t|, |M| / e)|| / (mu f_n)
};

struct Sample {
  double t_s = 0.0;
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  // the object frame's origin O_obj in W
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  double hand_lift_m = 0.0;
  std::vector<FingerSample> fingers;
};

// Header: t_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad, hand_lift_m, then per finger i
// (1-based): fn_i_N, ft_i_N, dr_i_m, slip_i_m, contact_i (0 none, 1 stick, 2 slip). Numbers are
// printed with 10 significant digits, so equal runs give equal bytes. With `torsion` (the world's
// contacts carry torsional friction) the row ends with, per finger, m_i_Nm (the moment on the
// object about the inward normal, the plan's torsion_nm convention) and then use_i (||(|F_t|, |M| /
// e)|| / (mu f_n), 1 on the limit surface).
[[nodiscard]] std::string samples_csv(const std::vector<Sample>& samples, std::size_t fingers,
                                      bool torsion = false);

}  // namespace graspkit::simulation
