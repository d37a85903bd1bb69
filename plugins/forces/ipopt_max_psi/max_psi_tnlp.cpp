#include "max_psi_tnlp.hpp"

#include <Eigen/QR>
#include <cmath>

namespace graspkit::plugins {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using mechanics::normal_slot;
using mechanics::tangent_slot;

constexpr int kEqRows = 3;        // B f = 0 (A f = 0)
constexpr int kFrictionRows = 6;  // +-t_i - mu n_i <= 0
constexpr int kEpiRows = 3;       // u - sqrt(n_i) <= c_i
constexpr int kUSlot = 6;         // index of u in x
// Ipopt's default "infinity" (nlp_lower_bound_inf / nlp_upper_bound_inf are +-1e19).
constexpr Number kInf = 2e19;

}  // namespace

MaxPsiTnlp::MaxPsiTnlp(const mechanics::MaxPsiProblem& problem, Mode mode,
                       const Eigen::Matrix<double, 7, 1>& start,
                       const std::array<double, 3>& lower_n)
    : problem_(problem), mode_(mode), start_(start), lower_n_(lower_n) {
  for (int i = 0; i < 3; ++i) c_[i] = problem_.offset_m_rad[i] / problem_.gain;
  // A^T = Q R: the first three columns of Q span the row space of A (A has rank 3, checked by
  // make_max_psi_problem); the last three are Z.
  const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 3>> qr(problem_.A.transpose());
  const Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
  B_ = Q.leftCols<3>().transpose();
}

bool MaxPsiTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                              IndexStyleEnum& index_style) {
  n = epigraph() ? 7 : 6;
  m = kEqRows + kFrictionRows + (epigraph() ? kEpiRows : 0);
  // A is dense (3 x 6); each friction row touches n_i, t_i; each epigraph row n_i, u.
  nnz_jac_g = 18 + 2 * kFrictionRows + (epigraph() ? 2 * kEpiRows : 0);
  nnz_h_lag = epigraph() ? 3 : 0;
  index_style = C_STYLE;
  return true;
}

bool MaxPsiTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                 Number* g_u) {
  for (int i = 0; i < 3; ++i) {
    x_l[normal_slot(i)] = epigraph() ? problem_.n_min : lower_n_[i];
    x_u[normal_slot(i)] = problem_.f_max;
    x_l[tangent_slot(i)] = -kInf;
    x_u[tangent_slot(i)] = kInf;
  }
  if (n == 7) {
    x_l[kUSlot] = -kInf;
    x_u[kUSlot] = kInf;
  }
  for (Index r = 0; r < m; ++r) {
    if (r < kEqRows) {
      g_l[r] = g_u[r] = 0.0;
    } else if (r < kEqRows + kFrictionRows) {
      g_l[r] = -kInf;
      g_u[r] = 0.0;
    } else {
      g_l[r] = -kInf;
      g_u[r] = c_[r - kEqRows - kFrictionRows];
    }
  }
  return true;
}

bool MaxPsiTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*,
                                    Number*, Index, bool init_lambda, Number*) {
  if (!init_x || init_z || init_lambda) return false;  // only a primal start is provided
  for (Index j = 0; j < n; ++j) x[j] = start_(j);
  return true;
}

bool MaxPsiTnlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  if (epigraph()) {
    obj_value = -x[kUSlot];
  } else {
    obj_value = x[normal_slot(0)] + x[normal_slot(1)] + x[normal_slot(2)];
  }
  return true;
}

bool MaxPsiTnlp::eval_grad_f(Index n, const Number*, bool, Number* grad_f) {
  for (Index j = 0; j < n; ++j) grad_f[j] = 0.0;
  if (epigraph()) {
    grad_f[kUSlot] = -1.0;
  } else {
    for (int i = 0; i < 3; ++i) grad_f[normal_slot(i)] = 1.0;
  }
  return true;
}

bool MaxPsiTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  for (int r = 0; r < kEqRows; ++r) {
    double sum = 0.0;
    for (int j = 0; j < 6; ++j) sum += B_(r, j) * x[j];
    g[r] = sum;
  }
  for (int i = 0; i < 3; ++i) {
    const double n = x[normal_slot(i)], t = x[tangent_slot(i)];
    g[kEqRows + 2 * i] = t - problem_.mu * n;
    g[kEqRows + 2 * i + 1] = -t - problem_.mu * n;
  }
  if (epigraph()) {
    for (int i = 0; i < 3; ++i) {
      const double n = x[normal_slot(i)];
      // Ipopt keeps x inside the bounds n_i >= n_min > 0 (bound_relax_factor is 0); a point
      // outside would be an Ipopt defect, reported as an evaluation error (Ipopt backtracks).
      if (!(n > 0.0)) return false;
      g[kEqRows + kFrictionRows + i] = x[kUSlot] - std::sqrt(n);
    }
  }
  return true;
}

bool MaxPsiTnlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                            Number* values) {
  if (values == nullptr) {
    Index k = 0;
    for (int r = 0; r < kEqRows; ++r) {
      for (int j = 0; j < 6; ++j, ++k) iRow[k] = r, jCol[k] = j;
    }
    for (int i = 0; i < 3; ++i) {
      for (int side = 0; side < 2; ++side) {
        const Index r = kEqRows + 2 * i + side;
        iRow[k] = r, jCol[k] = normal_slot(i), ++k;
        iRow[k] = r, jCol[k] = tangent_slot(i), ++k;
      }
    }
    if (epigraph()) {
      for (int i = 0; i < 3; ++i) {
        const Index r = kEqRows + kFrictionRows + i;
        iRow[k] = r, jCol[k] = normal_slot(i), ++k;
        iRow[k] = r, jCol[k] = kUSlot, ++k;
      }
    }
    return true;
  }
  Index k = 0;
  for (int r = 0; r < kEqRows; ++r) {
    for (int j = 0; j < 6; ++j) values[k++] = B_(r, j);
  }
  for (int i = 0; i < 3; ++i) {
    values[k++] = -problem_.mu, values[k++] = 1.0;   // t_i - mu n_i
    values[k++] = -problem_.mu, values[k++] = -1.0;  // -t_i - mu n_i
  }
  if (epigraph()) {
    for (int i = 0; i < 3; ++i) {
      const double n = x[normal_slot(i)];
      if (!(n > 0.0)) return false;
      values[k++] = -0.5 / std::sqrt(n);
      values[k++] = 1.0;
    }
  }
  return true;
}

bool MaxPsiTnlp::eval_h(Index, const Number* x, bool, Number, Index, const Number* lambda, bool,
                        Index, Index* iRow, Index* jCol, Number* values) {
  if (!epigraph()) return true;  // a linear program: no Hessian entries (nnz_h_lag = 0)
  if (values == nullptr) {
    for (int i = 0; i < 3; ++i) iRow[i] = jCol[i] = normal_slot(i);
    return true;
  }
  // The objective is linear, so obj_factor does not appear.
  for (int i = 0; i < 3; ++i) {
    const double n = x[normal_slot(i)];
    if (!(n > 0.0)) return false;
    values[i] = lambda[kEqRows + kFrictionRows + i] * 0.25 / (n * std::sqrt(n));
  }
  return true;
}

void MaxPsiTnlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                                   const Number*, const Number*, Index, const Number*,
                                   const Number*, Number, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  finalized_ = true;
  solver_return_ = status;
  x_.setZero();
  if (x != nullptr) {
    for (Index j = 0; j < n; ++j) x_(j) = x[j];
  }
}

bool MaxPsiTnlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number,
                                       Number, Number, Number, Number, Number, Index,
                                       const Ipopt::IpoptData*,
                                       Ipopt::IpoptCalculatedQuantities*) {
  // iter counts from 0 at the starting point and continues through the restoration phase.
  iterations_ = iter;
  return true;
}

}  // namespace graspkit::plugins
