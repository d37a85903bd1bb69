#include "graspkit/mechanics/max_psi_problem.hpp"

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace graspkit::mechanics {

MaxPsiProblemResult make_max_psi_problem(const PlanarContacts& contacts,
                                         const MaxPsiParams& params) {
  MaxPsiProblemResult result;
  if (!check_planar_contacts(contacts, &result.reason)) return result;
  const auto bad = [&](const char* what, double value) {
    char text[160];
    std::snprintf(text, sizeof text, "%s, got %g", what, value);
    result.reason = text;
    return result;
  };
  if (!(params.friction_coefficient >= 0.0) || !std::isfinite(params.friction_coefficient)) {
    return bad("friction must be finite and >= 0", params.friction_coefficient);
  }
  if (!(params.max_normal_force_N > 0.0) || !std::isfinite(params.max_normal_force_N)) {
    return bad("f_max must be finite and > 0 N", params.max_normal_force_N);
  }
  if (!(params.min_normal_force_N > 0.0) ||
      params.min_normal_force_N > params.max_normal_force_N) {
    return bad("n_min must be in (0, f_max] N", params.min_normal_force_N);
  }
  if (!(params.stiffness_N_per_m2 > 0.0) || !std::isfinite(params.stiffness_N_per_m2)) {
    return bad("k_e must be finite and > 0 N/m^2", params.stiffness_N_per_m2);
  }
  if (!(params.radius_m > 0.0)) return bad("r must be > 0 m", params.radius_m);
  if (!(params.phi_rad > 0.0 && params.phi_rad < std::numbers::pi)) {
    return bad("phi must be in (0, pi) rad", params.phi_rad);
  }
  MaxPsiProblem& p = result.problem;
  p.contacts = contacts;
  p.A = equilibrium_matrix(contacts);
  // The last three columns of Q in A^T = Q R span the null space of A, orthonormally.
  const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 3>> qr(p.A.transpose());
  const Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
  const Eigen::Matrix<double, 3, 3> R = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  const double scale = R.cwiseAbs().maxCoeff();
  for (int k = 0; k < 3; ++k) {
    // Rank 3 unless the contact lines of action are degenerate; 1e-12 of the largest pivot is
    // far below any physical geometry and far above rounding.
    if (!(std::abs(R(k, k)) > 1e-12 * scale)) {
      result.reason = "the equilibrium matrix A has rank < 3 (contacts coincide)";
      return result;
    }
  }
  p.Z = Q.rightCols<3>();
  const double phi = params.phi_rad;
  p.gain = 2.0 * std::sin(phi) / std::sqrt(params.stiffness_N_per_m2);
  for (int i = 0; i < kContactCount; ++i) {
    p.offset_m_rad[i] =
        2.0 * (phi - std::sin(phi)) * (params.radius_m - contacts.p_OC[i].dot(contacts.n_hat[i]));
  }
  p.mu = params.friction_coefficient;
  p.f_max = params.max_normal_force_N;
  p.n_min = params.min_normal_force_N;
  result.ok = true;
  return result;
}

double phi_of(const MaxPsiProblem& p, int finger, double n_N) noexcept {
  return p.gain * std::sqrt(std::max(0.0, n_N)) + p.offset_m_rad[finger];
}

double psi_of(const MaxPsiProblem& p, const ForceVector& f) noexcept {
  double psi = INFINITY;
  for (int i = 0; i < kContactCount; ++i) psi = std::min(psi, phi_of(p, i, f(normal_slot(i))));
  return psi;
}

bool ConstraintViolation::within(double tol_rel) const noexcept {
  return equilibrium_residual <= tol_rel && friction_N <= tol_rel * f_max &&
         bounds_N <= tol_rel * f_max;
}

ConstraintViolation constraint_violation(const MaxPsiProblem& p, const ForceVector& f) noexcept {
  ConstraintViolation v;
  v.f_max = p.f_max;
  v.equilibrium_residual = equilibrium_residual(p.A, f);
  for (int i = 0; i < kContactCount; ++i) {
    const double n = f(normal_slot(i)), t = f(tangent_slot(i));
    v.friction_N = std::max(v.friction_N, std::abs(t) - p.mu * n);
    v.bounds_N = std::max({v.bounds_N, p.n_min - n, n - p.f_max});
  }
  return v;
}

ForceVector project_to_equilibrium(const MaxPsiProblem& p, const ForceVector& f) noexcept {
  return p.Z * (p.Z.transpose() * f);
}

}  // namespace graspkit::mechanics
