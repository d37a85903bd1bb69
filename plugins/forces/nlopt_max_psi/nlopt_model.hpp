#pragma once
// The NLopt side of nlopt_max_psi: the data the callbacks share, the callbacks (objectives and
// vector constraints with gradients) and a guarded optimize. The formulation is described in
// nlopt_max_psi.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <nlopt.hpp>
#include <string>
#include <vector>

#include "graspkit/mechanics/max_psi_problem.hpp"

namespace graspkit::plugins::nlopt_detail {

using mechanics::MaxPsiProblem;
using mechanics::normal_slot;
using mechanics::tangent_slot;

inline constexpr double kConstraintTol = 1e-12;  // N, the linear rows (bounds, friction)
// sqrt(N), the epigraph rows u - r(n_i) - c_i <= 0: a violation there does not make the
// forces infeasible, it only means u overstates Psi (Psi is taken from the forces; see max_u).
inline constexpr double kEpigraphTol = 1e-10;
inline constexpr unsigned kLinearRows = 12;  // 4 per finger: n bounds and the two friction sides

// The data every callback sees. Callbacks throw nothing (NLopt calls them through C).
struct Model {
  const MaxPsiProblem* p = nullptr;
  std::array<double, 3> c{};      // offset_i / gain
  std::array<double, 3> lower{};  // lower bound on n_i (n_min in solve 1)
  double sqrt_n_min = 0.0;
  int evaluations = 0;
  // Solve 1: the best point evaluated so far by Psi / gain = min_i (sqrt(n_i) + c_i) computed
  // from the forces, among points that satisfy the linear rows to kConstraintTol (see max_u).
  bool has_best = false;
  double best_value = -INFINITY;
  std::array<double, 3> best_x{};

  double n(int i, const double* x) const {
    return p->Z(normal_slot(i), 0) * x[0] + p->Z(normal_slot(i), 1) * x[1] +
           p->Z(normal_slot(i), 2) * x[2];
  }
  double t(int i, const double* x) const {
    return p->Z(tangent_slot(i), 0) * x[0] + p->Z(tangent_slot(i), 1) * x[1] +
           p->Z(tangent_slot(i), 2) * x[2];
  }
  // Psi / gain = min_i (sqrt(n_i) + c_i) of the forces Z x.
  double value(const double* x) const {
    double v = INFINITY;
    for (int i = 0; i < 3; ++i) v = std::min(v, std::sqrt(std::max(0.0, n(i, x))) + c[i]);
    return v;
  }
};

// The 12 linear rows on x (the first 3 entries of y): lower_i - n_i, n_i - f_max,
// t_i - mu n_i, -t_i - mu n_i; gradient rows have `dim` entries (zeros beyond x).
void linear_rows(const Model& m, unsigned dim, double* result, const double* x, double* grad);
// How far f = Z x is outside the linear rows, in N (0 inside).
double violation_of(const Model& m, const double* x);

// NLopt callbacks; `data` is the Model.
void epigraph_constraints(unsigned m, double* result, unsigned dim, const double* y,
                          double* grad, void* data);
void tie_break_constraints(unsigned m, double* result, unsigned dim, const double* x,
                           double* grad, void* data);
double max_u(unsigned dim, const double* y, double* grad, void* data);
double total_normal_force(unsigned dim, const double* x, double* grad, void* data);

struct Outcome {
  std::string status;  // NLopt's result code as text, plus the exception text if it threw
  bool threw = false;
  nlopt::result result = nlopt::FAILURE;
};

// Runs opt from y (updated in place to the point NLopt returns). NLopt reports roundoff,
// forced stops, failures and bad arguments by throwing; every exception becomes an Outcome.
Outcome run(nlopt::opt& opt, std::vector<double>& y);

}  // namespace graspkit::plugins::nlopt_detail
