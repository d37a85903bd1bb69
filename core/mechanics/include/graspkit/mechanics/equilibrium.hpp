#pragma once
// Force/moment equilibrium of the three contact forces (paper Eqs. 2-5).
//
// f_all = [n_1 t_1 n_2 t_2 n_3 t_3]^T in N: n_i along n_hat_i (into the object), t_i along t_hat_i.
// A = [a_n1 a_t1 a_n2 a_t2 a_n3 a_t3] (3x6), a_ni = [n_hat_i; p_i x n_hat_i],
// a_ti = [t_hat_i; p_i x t_hat_i], with the scalar 2-D cross product a x b = a_x b_y - a_y b_x.
// Rows 0-1 of A f_all are the net force (N), row 2 the net moment about O_obj (N m).

#include <Eigen/Core>
#include <string>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

using EquilibriumMatrix = Eigen::Matrix<double, 3, 6>;
using ForceVector = Eigen::Matrix<double, 6, 1>;  // f_all, N
using PaperBasis = Eigen::Matrix<double, 6, 3>;   // E = [a_e1 a_e2 a_e3]

// Slot of n_i / t_i in f_all, finger i in 0..2.
[[nodiscard]] constexpr int normal_slot(int finger) noexcept { return 2 * finger; }
[[nodiscard]] constexpr int tangent_slot(int finger) noexcept { return 2 * finger + 1; }

[[nodiscard]] inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

[[nodiscard]] EquilibriumMatrix equilibrium_matrix(const PlanarContacts& contacts) noexcept;

struct PaperBasisResult {
  bool ok = false;
  PaperBasis E = PaperBasis::Zero();
  int failed_finger = -1;  // 0-based i whose A_ni A_ni^T was singular
  std::string reason;      // empty when ok
};

// Eq. 5 for i = 1..3: fix n_i = 1 and take the minimum-norm solution of A_ni f = -a_ni through
// A_ni^T (A_ni A_ni^T)^-1, giving a_ei with its 1 in slot normal_slot(i). A_ni has rank 3 unless
// the other two contact points coincide AND lie on the tangent line of contact i; that case
// (reciprocal condition number of the moment-scaled A_ni A_ni^T below 1e-12) is reported, never
// returned as NaN.
//
// Notes that follow from the algebra: E does not depend on where O_obj is (moving it adds force
// rows to the moment row, which leaves every solution set unchanged), and E has rank < 3, so that
// a_e1..a_e3 do not span the 3-D null space of A, exactly when the three tangent lines are
// concurrent or parallel (e.g. two contacts on one straight edge, or all normals parallel). That
// case is not an error here; the planner detects it through the cone it induces.
[[nodiscard]] PaperBasisResult paper_basis(const EquilibriumMatrix& A);

// |A f| / (|A|_F |f|): dimensionless, 0 for exact equilibrium; 0 when f = 0.
[[nodiscard]] double equilibrium_residual(const EquilibriumMatrix& A,
                                          const ForceVector& f) noexcept;

}  // namespace graspkit::mechanics
