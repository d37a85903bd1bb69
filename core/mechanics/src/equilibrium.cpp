#include "graspkit/mechanics/equilibrium.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>

namespace graspkit::mechanics {

EquilibriumMatrix equilibrium_matrix(const PlanarContacts& contacts) noexcept {
  EquilibriumMatrix A;
  for (int i = 0; i < kContactCount; ++i) {
    const Eigen::Vector2d& p = contacts.p_OC[i];
    const Eigen::Vector2d& n = contacts.n_hat[i];
    const Eigen::Vector2d t = tangent_of(n);
    A.col(normal_slot(i)) << n, cross2(p, n);
    A.col(tangent_slot(i)) << t, cross2(p, t);
  }
  return A;
}

PaperBasisResult paper_basis(const EquilibriumMatrix& A) {
  // The minimum-norm solution of A_ni x = b does not change when the rows of A_ni are scaled, so
  // the moment row is divided by the lever-arm scale to make A_ni A_ni^T well balanced (its force
  // and moment entries otherwise differ by |p|^2, which would fake a bad condition number).
  const double lever = std::max(A.row(2).cwiseAbs().maxCoeff(), 1e-300);
  EquilibriumMatrix As = A;
  As.row(2) /= lever;

  constexpr double kMinRcond = 1e-12;
  PaperBasisResult out;
  for (int i = 0; i < kContactCount; ++i) {
    const int skip = normal_slot(i);
    Eigen::Matrix<double, 3, 5> Ani;
    for (int col = 0, k = 0; col < 6; ++col) {
      if (col != skip) Ani.col(k++) = As.col(col);
    }
    const Eigen::Matrix3d G = Ani * Ani.transpose();
    const Eigen::LLT<Eigen::Matrix3d> llt(G);
    const double rcond = llt.info() == Eigen::Success ? llt.rcond() : 0.0;
    if (!(rcond > kMinRcond)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "Eq. 5 for n_%d = 1: A_n%d A_n%d^T is singular (reciprocal condition %.3g): "
                    "contacts %d and %d coincide on the tangent line of contact %d",
                    i + 1, i + 1, i + 1, rcond, (i + 1) % 3 + 1, (i + 2) % 3 + 1, i + 1);
      out.failed_finger = i;
      out.reason = buf;
      out.E.setZero();
      return out;
    }
    const Eigen::Matrix<double, 5, 1> f_rest = -Ani.transpose() * llt.solve(As.col(skip));
    for (int col = 0, k = 0; col < 6; ++col) {
      out.E(col, i) = col == skip ? 1.0 : f_rest(k++);
    }
  }
  out.ok = true;
  return out;
}

double equilibrium_residual(const EquilibriumMatrix& A, const ForceVector& f) noexcept {
  const double scale = A.norm() * f.norm();
  return scale > 0.0 ? (A * f).norm() / scale : 0.0;
}

}  // namespace graspkit::mechanics
