#include "nlopt_model.hpp"

#include <new>
#include <stdexcept>

namespace graspkit::plugins::nlopt_detail {

void linear_rows(const Model& m, unsigned dim, double* result, const double* x, double* grad) {
  const MaxPsiProblem& p = *m.p;
  for (int i = 0; i < 3; ++i) {
    const double n = m.n(i, x), t = m.t(i, x);
    double* r = result + 4 * i;
    r[0] = m.lower[i] - n;
    r[1] = n - p.f_max;
    r[2] = t - p.mu * n;
    r[3] = -t - p.mu * n;
    if (grad == nullptr) continue;
    for (int k = 0; k < 3; ++k) {
      const double zn = p.Z(normal_slot(i), k), zt = p.Z(tangent_slot(i), k);
      grad[(4 * i + 0) * dim + k] = -zn;
      grad[(4 * i + 1) * dim + k] = zn;
      grad[(4 * i + 2) * dim + k] = zt - p.mu * zn;
      grad[(4 * i + 3) * dim + k] = -zt - p.mu * zn;
    }
    for (unsigned k = 3; k < dim; ++k) {
      for (int row = 0; row < 4; ++row) grad[(4 * i + row) * dim + k] = 0.0;
    }
  }
}

void epigraph_constraints(unsigned, double* result, unsigned dim, const double* y,
                          double* grad, void* data) {
  const Model& m = *static_cast<const Model*>(data);
  linear_rows(m, dim, result, y, grad);
  for (int i = 0; i < 3; ++i) {
    const unsigned row = kLinearRows + static_cast<unsigned>(i);
    const double n = m.n(i, y);
    // r(n) and r'(n): sqrt above n_min, its tangent line below.
    const bool above = n >= m.p->n_min;
    const double r = above ? std::sqrt(n) : m.sqrt_n_min + (n - m.p->n_min) / (2 * m.sqrt_n_min);
    const double dr = above ? 0.5 / std::sqrt(n) : 0.5 / m.sqrt_n_min;
    result[row] = y[3] - r - m.c[i];
    if (grad != nullptr) {
      for (int k = 0; k < 3; ++k) grad[row * dim + k] = -dr * m.p->Z(normal_slot(i), k);
      grad[row * dim + 3] = 1.0;
    }
  }
}

void tie_break_constraints(unsigned, double* result, unsigned dim, const double* x, double* grad,
                           void* data) {
  linear_rows(*static_cast<const Model*>(data), dim, result, x, grad);
}

double violation_of(const Model& m, const double* x) {
  double r[kLinearRows];
  linear_rows(m, 3, r, x, nullptr);
  return std::max(0.0, *std::max_element(r, r + kLinearRows));
}

// The objective of solve 1; also keeps the best point seen. NLopt itself returns the best point
// whose every constraint is within its tolerance, ranked by u; but SLSQP approaches the curved
// epigraph rows from outside (violations ~1e-10 in its last steps), so with tight tolerances it
// discarded every later iterate and returned an early one (seen: Psi 30 % and 7e-4 below the
// optimum, with the final iterate optimal). The epigraph rows only bound u; what matters is Psi
// of the forces, which needs only the linear rows: so the point kept here is ranked by the Psi
// its forces really have, over all evaluated points with the linear rows satisfied.
double max_u(unsigned, const double* y, double* grad, void* data) {
  Model& m = *static_cast<Model*>(data);
  ++m.evaluations;
  if (violation_of(m, y) <= kConstraintTol) {
    const double value = m.value(y);
    if (value > m.best_value) {
      m.has_best = true, m.best_value = value;
      for (int k = 0; k < 3; ++k) m.best_x[k] = y[k];
    }
  }
  if (grad != nullptr) grad[0] = grad[1] = grad[2] = 0.0, grad[3] = 1.0;
  return y[3];
}

double total_normal_force(unsigned, const double* x, double* grad, void* data) {
  Model& m = *static_cast<Model*>(data);
  ++m.evaluations;
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double w =
        m.p->Z(normal_slot(0), k) + m.p->Z(normal_slot(1), k) + m.p->Z(normal_slot(2), k);
    if (grad != nullptr) grad[k] = w;
    sum += w * x[k];
  }
  return sum;
}

Outcome run(nlopt::opt& opt, std::vector<double>& y) {
  Outcome out;
  double value = 0.0;
  try {
    out.result = opt.optimize(y, value);
  } catch (const nlopt::roundoff_limited&) {
    out.threw = true, out.result = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    out.threw = true, out.result = nlopt::FORCED_STOP;
  } catch (const std::bad_alloc&) {
    out.threw = true, out.result = nlopt::OUT_OF_MEMORY;
  } catch (const std::invalid_argument& e) {
    out.threw = true, out.result = nlopt::INVALID_ARGS, out.status = e.what();
  } catch (const std::exception& e) {  // std::runtime_error for NLOPT_FAILURE
    out.threw = true, out.result = opt.last_optimize_result(), out.status = e.what();
  } catch (...) {
    out.threw = true, out.result = nlopt::FAILURE, out.status = "unknown exception";
  }
  const char* code = nlopt_result_to_string(static_cast<nlopt_result>(out.result));
  const std::string text = code != nullptr ? code : "UNKNOWN";
  out.status = out.status.empty() || out.status == text ? text : text + ": " + out.status;
  return out;
}

}  // namespace graspkit::plugins::nlopt_detail
