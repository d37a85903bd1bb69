#pragma once
// The problem the max-Psi planners solve (issue 4; paper Sec. 5): over every balanced,
// friction-feasible force set of three planar contacts,
//
//   maximize  Psi(f) = min_i Phi_i(n_i),  Phi_i(n) = gain sqrt(n) + offset_i        (Eq. 11)
//   subject to A f = 0 (Eq. 3),  n_min <= n_i <= f_max,  |t_i| <= mu n_i           (Eqs. 7-8)
//
// with gain = 2 sin(phi) / sqrt(k_e) (dr_i = sqrt(n_i / k_e)) and
// offset_i = 2 (phi - sin phi)(r - p_i.n_hat_i), both in m rad.
//
// Convexity: each Phi_i is concave in n_i (sqrt is concave, gain > 0), so Psi, a minimum of
// concave functions, is concave; the constraints are linear. Maximizing a concave function over a
// convex polytope is a convex problem: every local maximum is global, so any correct local solver
// (Ipopt, SLSQP) reaches the optimal Psi. The maximizer need not be unique: planners break the
// tie by a documented secondary goal (docs/planners.md).
//
// f = [n_1 t_1 n_2 t_2 n_3 t_3] in N, as in equilibrium.hpp. Z is an orthonormal basis of the
// null space of A, so f = Z x for x in R^3 and |f| = |x|.
#include <array>
#include <string>

#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

using NullBasis = Eigen::Matrix<double, 6, 3>;

struct MaxPsiParams {
  double friction_coefficient = 0.5;  // mu >= 0
  double max_normal_force_N = 5.0;    // f_max > 0
  double min_normal_force_N = 0.01;   // n_min, 0 < n_min <= f_max: keeps sqrt differentiable
  double stiffness_N_per_m2 = 4.2e5;  // k_e > 0
  double radius_m = 0.012;            // r > 0
  double phi_rad = 0.25;              // in (0, pi)
};

struct MaxPsiProblem {
  PlanarContacts contacts{};
  EquilibriumMatrix A = EquilibriumMatrix::Zero();
  NullBasis Z = NullBasis::Zero();
  std::array<double, kContactCount> offset_m_rad{};
  double gain = 0.0;  // m rad / sqrt(N)
  double mu = 0.0;
  double f_max = 0.0;
  double n_min = 0.0;
};

struct MaxPsiProblemResult {
  bool ok = false;
  MaxPsiProblem problem;
  std::string reason;  // bad parameters, bad contacts, or A of rank < 3
};

[[nodiscard]] MaxPsiProblemResult make_max_psi_problem(const PlanarContacts& contacts,
                                                       const MaxPsiParams& params);

// Phi_i for one finger and Psi = min_i Phi_i; n below 0 counts as 0.
[[nodiscard]] double phi_of(const MaxPsiProblem& p, int finger, double n_N) noexcept;
[[nodiscard]] double psi_of(const MaxPsiProblem& p, const ForceVector& f) noexcept;

// How far f is from satisfying the constraints (0 where satisfied), each in N except the
// equilibrium residual |A f| / (|A|_F |f|).
struct ConstraintViolation {
  double equilibrium_residual = 0.0;
  double friction_N = 0.0;  // max_i (|t_i| - mu n_i)
  double bounds_N = 0.0;    // max_i of (n_min - n_i, n_i - f_max)
  [[nodiscard]] bool within(double tol_rel) const noexcept;  // tolerances relative to f_max
  double f_max = 0.0;
};
[[nodiscard]] ConstraintViolation constraint_violation(const MaxPsiProblem& p,
                                                       const ForceVector& f) noexcept;

// The nearest exactly balanced force set: Z Z^T f (removes the solver's equilibrium error).
[[nodiscard]] ForceVector project_to_equilibrium(const MaxPsiProblem& p,
                                                 const ForceVector& f) noexcept;

}  // namespace graspkit::mechanics
