#include "graspkit/kinematics/reach_shell.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace graspkit::kinematics {
namespace {

using Cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;
// Rounding allowance: lengths (m) and angles (rad) are compared with this much to spare, so
// that a target exactly on the shell's boundary (a pose the IK reaches to 1e-12) is kept.
constexpr double kSlack = 1e-9;

// The range of cos over [a, b]: the endpoints', or 1 when some 2 pi k is inside, -1 when some
// pi (2k + 1) is.
void cos_range(double a, double b, double& lo, double& hi) {
  lo = std::min(std::cos(a), std::cos(b));
  hi = std::max(std::cos(a), std::cos(b));
  if (std::ceil(a / (2 * kPi)) <= std::floor(b / (2 * kPi))) hi = 1.0;
  if (std::ceil((a - kPi) / (2 * kPi)) <= std::floor((b - kPi) / (2 * kPi))) lo = -1.0;
}

// True when angle phi lies within [lo, hi] modulo 2 pi.
bool on_arc(double phi, double lo, double hi) {
  if (hi - lo >= 2 * kPi) return true;
  double d = std::fmod(phi - lo, 2 * kPi);
  if (d < 0) d += 2 * kPi;
  return d <= hi - lo;
}

}  // namespace

FingerReachShell::FingerReachShell(const FingerModel& f, double tol) {
  if (f.joints.size() != 3) return;
  // As the analytic IK plugin's structure test (plugins/ik/analytic/analytic_ik.cpp, detect).
  const Eigen::Vector3d a1 = f.joints[0].axis_J.normalized();
  const Eigen::Matrix3d R2 = f.joints[1].X_PJ.linear();
  const Eigen::Matrix3d R23 = R2 * f.joints[2].X_PJ.linear();
  const Eigen::Vector3d a2 = (R2 * f.joints[1].axis_J).normalized();
  const Eigen::Vector3d a3 = (R23 * f.joints[2].axis_J).normalized();
  if (std::abs(a1.dot(a2)) > tol || a2.cross(a3).norm() > tol) return;
  z_ = a1;
  y_ = (a2 - a2.dot(a1) * a1).normalized();
  x_ = y_.cross(z_);
  const double s3 = a2.dot(a3) > 0 ? 1.0 : -1.0;
  const Eigen::Vector3d t2 = f.joints[1].X_PJ.translation();
  const Eigen::Vector3d d23 = R2 * f.joints[2].X_PJ.translation();
  const Eigen::Vector3d d3t = R23 * f.p_LF;
  e_ = y_.dot(t2 + d23 + d3t);
  const Cplx o2(z_.dot(t2), x_.dot(t2));
  const Cplx c23(z_.dot(d23), x_.dot(d23));
  const Cplx c3t(z_.dot(d3t), x_.dot(d3t));
  const double l1 = std::abs(c23), l2 = std::abs(c3t);
  if (l1 < 1e-9 || l2 < 1e-9) return;
  const double b12 = std::arg(c23) - std::arg(c3t);
  // |w|^2 = l1^2 + l2^2 + 2 l1 l2 cos(s3 q3 - b12) over q3 in its limits.
  const double ta = s3 * f.joints[2].lower_rad - b12, tb = s3 * f.joints[2].upper_rad - b12;
  double cmin = 0, cmax = 0;
  cos_range(std::min(ta, tb), std::max(ta, tb), cmin, cmax);
  w_min_ = std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 + 2 * l1 * l2 * cmin));
  w_max_ = std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 + 2 * l1 * l2 * cmax));
  height_ = o2.real();
  rho_ = std::hypot(o2.imag(), e_);
  q1_lo_ = f.joints[0].lower_rad;
  q1_hi_ = f.joints[0].upper_rad;
  azimuth_test_ = q1_hi_ - q1_lo_ < kPi;  // else every azimuth is taken by one of the branches
  X_AH_ = f.joints[0].X_PJ.inverse(Eigen::Isometry);
  valid_ = true;
}

bool FingerReachShell::may_reach(const Eigen::Vector3d& p_H, double tol) const noexcept {
  if (!valid_) return true;
  const Eigen::Vector3d p = X_AH_ * p_H;
  const double X = x_.dot(p), Y = y_.dot(p), Z = z_.dot(p);
  // sqrt, not hypot (several times slower, and these lengths are far from overflow).
  const double r = std::sqrt(X * X + Y * Y);
  const double dz = Z - height_;
  // Nearest and farthest distance from T to the circle of Q(q1), any q1.
  if (std::sqrt((r - rho_) * (r - rho_) + dz * dz) > w_max_ + tol + kSlack) return false;
  if (std::sqrt((r + rho_) * (r + rho_) + dz * dz) < w_min_ - tol - kSlack) return false;
  if (!azimuth_test_) return true;
  // A tip within tol of T is within asin(tol / r) of T's azimuth (r > tol), at a radial distance
  // of at least r - tol from z; its azimuth is q1 + atan2(e, v), v = +-sqrt(r_P^2 - e^2), so at
  // most asin(|e| / (r - tol)) from q1 (v > 0) or from q1 + pi (v < 0).
  if (r - tol <= std::abs(e_) + kSlack) return true;
  const double widen = std::asin(std::min(1.0, tol / r)) +
                       std::asin(std::min(1.0, std::abs(e_) / (r - tol))) + kSlack;
  const double phi = std::atan2(Y, X);
  return on_arc(phi, q1_lo_ - widen, q1_hi_ + widen) ||
         on_arc(phi, q1_lo_ + kPi - widen, q1_hi_ + kPi + widen);
}

}  // namespace graspkit::kinematics
