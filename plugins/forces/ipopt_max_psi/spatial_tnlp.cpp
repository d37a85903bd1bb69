#include "spatial_tnlp.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspkit::plugins {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using mechanics::SpatialForces;

// Ipopt's default "infinity" (nlp_lower_bound_inf / nlp_upper_bound_inf are +-1e19).
constexpr Number kInf = 2e19;

// (16 / (3 pi))^2: e^2 = (3 pi / 16)^2 dr (2r - dr), so H = e_ref^2 / (n e^2) carries its inverse.
constexpr double kInvLeverCoef2 =
    (16.0 / (3.0 * std::numbers::pi)) * (16.0 / (3.0 * std::numbers::pi));

}  // namespace

double exact_lever_reference_m(const mechanics::SpatialForceLimits& limits) {
  return mechanics::torsion_lever_m(limits.radius_m,
                                    std::sqrt(limits.f_max / limits.stiffness_N_per_m2));
}

ExactLever exact_lever(const mechanics::SpatialForceLimits& limits, double e_ref_m, double n) {
  // P(n) = n e(n)^2 / (3 pi / 16)^2 = n s(n), s = dr (2r - dr) = 2r sqrt(n / k) - n / k while
  // dr < r, r^2 beyond (torsion_lever_m's cap); H = E / P with E = e_ref^2 / (3 pi / 16)^2.
  const double k = limits.stiffness_N_per_m2, r = limits.radius_m;
  const double E = e_ref_m * e_ref_m * kInvLeverCoef2;
  double P = 0.0, dP = 0.0, d2P = 0.0;
  if (n < k * r * r) {
    const double root = std::sqrt(n / k);  // dr
    const double s = 2.0 * r * root - n / k;
    const double ds = r / (k * root) - 1.0 / k;  // d dr / dn = 1 / (2 k dr)
    const double d2s = -r / (2.0 * k * k * root * root * root);
    P = n * s;
    dP = s + n * ds;
    d2P = 2.0 * ds + n * d2s;
  } else {
    P = n * r * r;
    dP = r * r;
  }
  ExactLever out;
  out.h = E / P;
  out.dh = -E * dP / (P * P);
  out.d2h = E * (2.0 * dP * dP / (P * P * P) - d2P / (P * P));
  return out;
}

SpatialTnlp::SpatialTnlp(const mechanics::SpatialForceProblem& problem,
                         mechanics::SpatialObjective objective, const SpatialForces* start,
                         const Duals* warm, Lever lever)
    : problem_(problem),
      objective_(objective),
      exact_(lever == Lever::kExact && problem.grasp.torsion()),
      warm_(warm) {
  const mechanics::SpatialGrasp& g = problem_.grasp;
  const double f_max = problem_.limits.f_max;
  psi_ref_ = mechanics::spatial_psi_scale(problem_);
  const double mu_f = problem_.limits.mu * f_max;
  cone_scale_ = 1.0 / (problem_.limits.mu * mu_f);
  // The complement of Z: the last columns of the full Q of Z's QR.
  const int m = var_count();
  const int d = static_cast<int>(problem_.Z.cols());
  if (d == 0) {
    B_ = decltype(B_)::Identity(m, m);
  } else {
    const Eigen::HouseholderQR<mechanics::NullSpaceBasis> qr(problem_.Z);
    const mechanics::NullSpaceBasis Q =
        qr.householderQ() * mechanics::NullSpaceBasis::Identity(m, m);
    B_ = Q.rightCols(m - d).transpose();
  }
  Bx_p_ = B_ * problem_.x_p;
  scale_ = SpatialForces::Ones(m);
  if (exact_) e_ref_ = exact_lever_reference_m(problem_.limits);
  for (int i = 0; g.torsion() && i < g.contact_count; ++i)
    scale_(g.normal_var(i) + 3) = exact_ ? e_ref_ : problem_.lever_m[i];
  B_ = B_ * scale_.asDiagonal();  // the equalities in Ipopt's variables
  if (start && start->size() == m) {
    start_ = *start;
  } else {
    start_ = SpatialForces::Zero(m);
    for (int i = 0; i < g.contact_count; ++i) {
      start_(g.normal_var(i)) = 0.5 * (problem_.n_lo[i] + f_max);
    }
    if (d > 0)
      start_ = problem_.x_p + problem_.Z * (problem_.Z.transpose() * (start_ - problem_.x_p));
  }
}

bool SpatialTnlp::psi_rows() const { return epigraph() || std::isfinite(problem_.psi_floor); }

bool SpatialTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  const int k = problem_.grasp.contact_count;
  n = var_count() + (epigraph() ? 1 : 0);
  m = eq_rows() + k + (psi_rows() ? k : 0);
  nnz_jac_g = eq_rows() * var_count() + var_count() + (psi_rows() ? k * (epigraph() ? 2 : 1) : 0);
  nnz_h_lag = problem_.grasp.contact_count * block_entries();
  index_style = C_STYLE;
  return true;
}

bool SpatialTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                  Number* g_u) {
  const mechanics::SpatialGrasp& g = problem_.grasp;
  for (Index j = 0; j < n; ++j) {
    x_l[j] = -kInf;
    x_u[j] = kInf;
  }
  for (int i = 0; i < g.contact_count; ++i) {
    x_l[g.normal_var(i)] = problem_.n_lo[i];
    x_u[g.normal_var(i)] = problem_.limits.f_max;
  }
  for (Index r = 0; r < m; ++r) {
    if (r < eq_rows()) {
      g_l[r] = g_u[r] = Bx_p_(r);
    } else if (r < eq_rows() + g.contact_count) {
      g_l[r] = kConeMargin;
      g_u[r] = kInf;
    } else {
      g_l[r] = 0.0;
      g_u[r] = kInf;
    }
  }
  return true;
}

bool SpatialTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                     Number* z_U, Index m, bool init_lambda, Number* lambda) {
  if (init_z || init_lambda) {
    if (!warm_ || warm_->x.size() != n || warm_->lambda.size() != m) return false;
    std::copy(warm_->z_L.begin(), warm_->z_L.end(), z_L);
    std::copy(warm_->z_U.begin(), warm_->z_U.end(), z_U);
    std::copy(warm_->lambda.begin(), warm_->lambda.end(), lambda);
  }
  if (!init_x) return true;
  for (int j = 0; j < var_count(); ++j) x[j] = start_(j) / scale_(j);
  if (epigraph()) x[n - 1] = mechanics::spatial_psi(problem_, start_) / psi_ref_;
  return true;
}

bool SpatialTnlp::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  if (epigraph()) {
    obj_value = -x[n - 1];
    return true;
  }
  obj_value = 0.0;
  for (int i = 0; i < problem_.grasp.contact_count; ++i) {
    obj_value += x[problem_.grasp.normal_var(i)] / problem_.limits.f_max;
  }
  return true;
}

bool SpatialTnlp::eval_grad_f(Index n, const Number*, bool, Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  if (epigraph()) {
    grad_f[n - 1] = -1.0;
    return true;
  }
  for (int i = 0; i < problem_.grasp.contact_count; ++i) {
    grad_f[problem_.grasp.normal_var(i)] = 1.0 / problem_.limits.f_max;
  }
  return true;
}

bool SpatialTnlp::eval_g(Index n, const Number* x, bool, Index, Number* g) {
  const mechanics::SpatialGrasp& gr = problem_.grasp;
  const Eigen::Map<const Eigen::VectorXd> xv(x, var_count());
  for (int r = 0; r < eq_rows(); ++r) g[r] = B_.row(r).dot(xv);
  const double mu = problem_.limits.mu;
  const double k = problem_.limits.stiffness_N_per_m2;
  for (int i = 0; i < gr.contact_count; ++i) {
    const int v = gr.normal_var(i);
    if (!(x[v] > 0.0)) return false;  // outside the cone row's domain: Ipopt cuts the step back
    const int free_vars = exact_ ? 3 : gr.vars_per_contact;  // the entries with the 1 / n form
    double q = 0.0;
    for (int j = 1; j < free_vars; ++j) q += x[v + j] * x[v + j];
    double row = mu * mu * x[v] - q / x[v];
    // Exact lever (w = m / e_ref): the torsion term is w^2 H(n) instead of w^2 / n.
    if (exact_) row -= x[v + 3] * x[v + 3] * exact_lever(problem_.limits, e_ref_, x[v]).h;
    g[eq_rows() + i] = row * cone_scale_;
    if (!psi_rows()) continue;
    if (!(x[v] >= 0.0)) return false;  // outside sqrt's domain: Ipopt cuts the step back
    const double floor = epigraph() ? 0.0 : problem_.psi_floor;
    const double phi = problem_.margin[i].gain * std::sqrt(x[v] / k) + problem_.margin[i].offset;
    g[eq_rows() + gr.contact_count + i] = (phi - floor) / psi_ref_ - (epigraph() ? x[n - 1] : 0.0);
  }
  return true;
}

bool SpatialTnlp::eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                             Number* values) {
  const mechanics::SpatialGrasp& gr = problem_.grasp;
  const int vpc = gr.vars_per_contact;
  const double mu = problem_.limits.mu;
  const double k = problem_.limits.stiffness_N_per_m2;
  Index e = 0;
  for (int r = 0; r < eq_rows(); ++r) {
    for (int j = 0; j < var_count(); ++j, ++e) {
      if (values) {
        values[e] = B_(r, j);
      } else {
        iRow[e] = r;
        jCol[e] = j;
      }
    }
  }
  for (int i = 0; i < gr.contact_count; ++i) {
    const int v = gr.normal_var(i);
    if (values && !(x[v] > 0.0)) return false;
    const int free_vars = exact_ ? 3 : vpc;  // the entries with the 1 / n form
    double q = 0.0;
    for (int j = 1; values && j < free_vars; ++j) q += x[v + j] * x[v + j];
    ExactLever lever;
    if (values && exact_) lever = exact_lever(problem_.limits, e_ref_, x[v]);
    for (int j = 0; j < vpc; ++j, ++e) {
      if (!values) {
        iRow[e] = eq_rows() + i;
        jCol[e] = v + j;
        continue;
      }
      // d/dn = mu^2 + |w|^2 / n^2; d/dw_j = -2 w_j / n. Exact lever, w = m / e_ref:
      // d/dn gains -w^2 H'(n), d/dw = -2 w H(n).
      double d = j == 0 ? mu * mu + q / (x[v] * x[v]) : -2.0 * x[v + j] / x[v];
      if (exact_ && j == 0) d -= x[v + 3] * x[v + 3] * lever.dh;
      if (exact_ && j == 3) d = -2.0 * x[v + 3] * lever.h;
      values[e] = d * cone_scale_;
    }
  }
  if (!psi_rows()) return true;
  for (int i = 0; i < gr.contact_count; ++i) {
    const int v = gr.normal_var(i);
    const Index row = eq_rows() + gr.contact_count + i;
    if (values) {
      if (!(x[v] > 0.0)) return false;
      values[e] = problem_.margin[i].gain / (2.0 * std::sqrt(k * x[v])) / psi_ref_;
    } else {
      iRow[e] = row;
      jCol[e] = v;
    }
    ++e;
    if (!epigraph()) continue;
    if (values) {
      values[e] = -1.0;
    } else {
      iRow[e] = row;
      jCol[e] = n - 1;
    }
    ++e;
  }
  return true;
}

bool SpatialTnlp::eval_h(Index, const Number* x, bool, Number, Index, const Number* lambda, bool,
                         Index, Index* iRow, Index* jCol, Number* values) {
  const mechanics::SpatialGrasp& gr = problem_.grasp;
  const int size = block_size();
  const double k = problem_.limits.stiffness_N_per_m2;
  Index e = 0;
  for (int i = 0; i < gr.contact_count; ++i) {
    const int v = gr.normal_var(i);
    if (!values) {
      for (int a = 0; a < size; ++a) {
        for (int b = 0; b <= a; ++b, ++e) {
          iRow[e] = v + a;
          jCol[e] = v + b;
        }
      }
      continue;
    }
    const double n = x[v];
    if (!(n > 0.0)) return false;
    const int free_vars = exact_ ? 3 : size;  // the entries with the 1 / n form
    double q = 0.0;
    for (int j = 1; j < free_vars; ++j) q += x[v + j] * x[v + j];
    ExactLever lever;
    if (exact_) lever = exact_lever(problem_.limits, e_ref_, n);
    // The cone row c = mu^2 n - |w|^2 / n: c_nn = -2 |w|^2 / n^3, c_nw = 2 w / n^2,
    // c_ww = -2 I / n. Exact lever, the torsion entry w (index 3) as w^2 H(n) instead:
    // c_nn gains -w^2 H'', c_nw = -2 w H', c_ww = -2 H.
    const double lc = lambda[eq_rows() + i] * cone_scale_;
    // Phi_i(n) = gain sqrt(n / k) + offset: Phi'' = -gain / (4 sqrt(k) n^1.5).
    const double h_psi =
        psi_rows()
            ? lambda[eq_rows() + gr.contact_count + i] *
                  (-problem_.margin[i].gain / (4.0 * std::sqrt(k) * n * std::sqrt(n))) / psi_ref_
            : 0.0;
    for (int a = 0; a < size; ++a) {
      for (int b = 0; b <= a; ++b, ++e) {
        double c = 0.0;
        if (a == 0) {
          c = -2.0 * q / (n * n * n);
          if (exact_) c -= x[v + 3] * x[v + 3] * lever.d2h;
        } else if (exact_ && a == 3) {
          c = b == 0 ? -2.0 * x[v + 3] * lever.dh : b == 3 ? -2.0 * lever.h : 0.0;
        } else if (b == 0) {
          c = 2.0 * x[v + a] / (n * n);
        } else if (a == b) {
          c = -2.0 / n;
        }
        values[e] = lc * c + (a == 0 ? h_psi : 0.0);
      }
    }
  }
  return true;
}

void SpatialTnlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                                    const Number* z_L, const Number* z_U, Index m, const Number*,
                                    const Number* lambda, Number, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  const Eigen::Map<const Eigen::VectorXd> xv(x, var_count());
  const SpatialForces raw = scale_.cwiseProduct(SpatialForces(xv));
  // Exact equilibrium: move along the row space only (what Ipopt's tolerance left).
  forces_ = problem_.Z.cols() > 0
                ? SpatialForces(problem_.x_p +
                                problem_.Z * (problem_.Z.transpose() * (raw - problem_.x_p)))
                : problem_.x_p;
  duals_.valid = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  duals_.objective = objective_;
  duals_.forces = forces_;
  duals_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
  duals_.z_L = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  duals_.z_U = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  duals_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
}

bool SpatialTnlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number,
                                        Number, Number, Number, Number, Number, Index,
                                        const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  return true;
}

}  // namespace graspkit::plugins
