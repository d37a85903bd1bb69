// ForceDistributor `nlopt_max_psi`: the max-Psi problem (graspkit/mechanics/max_psi_problem.hpp)
// solved with NLopt (SLSQP by default).
//
// Formulation: the null-space form, not A f = 0 as equality constraints. The forces are
// f = Z x, x in R^3, with Z = problem.Z the orthonormal basis of null(A), so equilibrium holds by
// construction. Why: (1) 4 variables and only inequalities instead of 7 variables and 3
// equalities: fewer, smaller QP subproblems for SLSQP; (2) algorithms without equality
// constraints can solve the same problem (COBYLA is offered; CCSAQ was tried and dropped: on 200
// random cases it missed the optimum by up to 42 % twice and its tie-break points violated the
// constraints); (3) the solver's equilibrium error is zero rather than ~tolerance. The map
// x -> f is linear and injective, so the problem is the same convex problem, same optimal Psi.
//
// Solve 1 (epigraph), variables y = [x0 x1 x2 u], Psi = gain u (u in sqrt(N): s / gain, so that
// every variable and constraint is O(1); in m rad s is ~2e-3 and the relative tolerances of
// SLSQP would mean something else for s than for x):
//   maximize u  subject to, for each finger i (n_i = Z.row(2i) x, t_i = Z.row(2i+1) x):
//     n_min - n_i <= 0,  n_i - f_max <= 0,  t_i - mu n_i <= 0,  -t_i - mu n_i <= 0,
//     u - r(n_i) - c_i <= 0      with c_i = offset_i / gain,
//   where r(n) = sqrt(n) for n >= n_min and its tangent at n_min below (concave, C1, equal to
//   sqrt on the feasible set): SLSQP's iterates may leave the feasible set, and sqrt(n) must
//   not be evaluated at n < 0 or differentiated near 0.
// Solve 2 (tie_break = least_force), variables x: minimize sum_i n_i subject to the linear
//   constraints above with n_min replaced by lower_i = max(n_min, ((s_target - offset_i)/gain)^2),
//   i.e. Phi_i(n_i) >= s_target = s* - 1e-9 |s*| written as the bound it is (Phi_i increases).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlopt.hpp>
#include <string>
#include <vector>

#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/planar.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"
#include "graspkit/plugin.hpp"
#include "nlopt_model.hpp"

namespace graspkit::plugins {
namespace {

using mechanics::ForceVector;
using mechanics::MaxPsiProblem;
using mechanics::normal_slot;
using nlopt_detail::epigraph_constraints;
using nlopt_detail::kConstraintTol;
using nlopt_detail::kEpigraphTol;
using nlopt_detail::kLinearRows;
using nlopt_detail::max_u;
using nlopt_detail::Model;
using nlopt_detail::Outcome;
using nlopt_detail::run;
using nlopt_detail::tie_break_constraints;
using nlopt_detail::total_normal_force;
using nlopt_detail::violation_of;

// Acceptance of the final forces relative to f_max, and the infeasibility threshold: the
// constraint tolerances given to NLopt are 1e-12 N, so a violation above 1e-9 f_max is not
// rounding but a point outside the feasible set.
constexpr double kAcceptRel = 1e-9;

template <class... Args>
std::string format(const char* pattern, Args... args) {
  char text[320];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

nlopt::algorithm algorithm_of(const std::string& name) {
  return name == "cobyla" ? nlopt::LN_COBYLA : nlopt::LD_SLSQP;
}

class NloptMaxPsi final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {
      kMinNormalForceParam,
      {.name = "tie_break",
       .type = ParamType::kString,
       .default_yaml = "least_force",
       .choices = "least_force|none",
       .doc = "secondary goal among the maximizers: least_force = a second solve minimizing "
              "sum n_i with Psi kept to 1e-10 relative; none = whatever the first solve returns"},
      {.name = "algorithm",
       .type = ParamType::kString,
       .default_yaml = "slsqp",
       .choices = "slsqp|cobyla",
       .doc = "NLopt algorithm: slsqp = LD_SLSQP; cobyla = LN_COBYLA (derivative-free, ~10x "
              "the evaluations)"},
      {.name = "tolerance",
       .type = ParamType::kDouble,
       .default_yaml = "1e-12",
       .min = 1e-300,
       .max = 1e-2,
       .doc = "NLopt's xtol_rel (relative step size at which a solve stops)"},
      {.name = "max_eval",
       .type = ParamType::kInt,
       .default_yaml = "2000",
       .min = 1,
       .max = 1000000,
       .doc = "objective evaluations per solve"},
      {.name = "warm_start",
       .type = ParamType::kString,
       .default_yaml = "none",
       .choices = "none|pinv_polygon",
       .doc = "starting point: none = n_i = (n_min + f_max)/2, t_i = 0 projected onto "
              "equilibrium; pinv_polygon = the paper planner's forces (Eqs. 4-8) when they "
              "satisfy every constraint"},
  };

  explicit NloptMaxPsi(const Params& params)
      : n_min_(params.get_double("n_min")),
        least_force_(params.get_string("tie_break") == "least_force"),
        algorithm_(algorithm_of(params.get_string("algorithm"))),
        tolerance_(params.get_double("tolerance")),
        max_eval_(static_cast<int>(params.get_int("max_eval"))),
        warm_start_pinv_(params.get_string("warm_start") == "pinv_polygon") {}

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    ForcePlan plan;
    plan.method_used = "nlopt_max_psi";
    if (refuse_spatial(problem, "nlopt_max_psi", plan)) return plan;
    const MaxPsiSetup setup = max_psi_setup(problem, contacts, n_min_);
    if (!setup.ok) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = "nlopt_max_psi " + setup.reason;
      return plan;
    }
    const MaxPsiProblem& p = setup.problem;
    Model m;
    m.p = &p;
    for (int i = 0; i < 3; ++i) m.c[i] = p.offset_m_rad[i] / p.gain, m.lower[i] = p.n_min;
    m.sqrt_n_min = std::sqrt(p.n_min);

    bool warm = false;
    const ForceVector f0 = starting_forces(p, &warm);
    plan.diagnostics["warm_started"] = warm ? 1.0 : 0.0;
    const Eigen::Vector3d x0 = p.Z.transpose() * f0;
    // Box bounds implied by the constraints (they cut nothing off, and give COBYLA its scale):
    // |x| = |f| <= sqrt(3 (1 + mu^2)) f_max, and min_i (sqrt(n_min) + c_i) <= u* <=
    // max_i (sqrt(f_max) + c_i).
    const double x_box = std::sqrt(3.0 * (1.0 + p.mu * p.mu)) * p.f_max;
    double u_lo = INFINITY, u_hi = -INFINITY;
    for (int i = 0; i < 3; ++i) {
      u_lo = std::min(u_lo, m.sqrt_n_min + m.c[i]);
      u_hi = std::max(u_hi, std::sqrt(p.f_max) + m.c[i]);
    }

    // Solve 1: maximize u.
    std::vector<double> y(4);
    for (int k = 0; k < 3; ++k) y[k] = std::clamp(x0(k), -x_box, x_box);
    y[3] = std::clamp(mechanics::psi_of(p, f0) / p.gain, u_lo, u_hi);  // s0 = Psi(f0)
    Outcome first;
    {
      nlopt::opt opt(algorithm_, 4);
      opt.set_lower_bounds({-x_box, -x_box, -x_box, u_lo});
      opt.set_upper_bounds({x_box, x_box, x_box, u_hi});
      opt.set_max_objective(max_u, &m);
      std::vector<double> tol(kLinearRows + 3, kConstraintTol);
      std::fill(tol.begin() + kLinearRows, tol.end(), kEpigraphTol);
      opt.add_inequality_mconstraint(epigraph_constraints, &m, tol);
      configure(opt);
      first = run(opt, y);
    }
    plan.iterations = m.evaluations;
    plan.solver_status = first.status;
    plan.diagnostics["solves"] = 1;
    // Keep the best evaluated point by the Psi of its forces (see max_u) when it beats the
    // point NLopt returned.
    if (m.has_best) {
      const double returned =
          violation_of(m, y.data()) <= kConstraintTol ? m.value(y.data()) : -INFINITY;
      if (m.best_value > returned) std::copy(m.best_x.begin(), m.best_x.end(), y.begin());
    }
    const double violation = violation_of(m, y.data());
    if (violation > kAcceptRel * p.f_max) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = format(
          "no feasible force set found (constraint violation %.3g N after %d evaluations, "
          "NLopt %s)",
          violation, m.evaluations, first.status.c_str());
      return plan;
    }
    if (!usable(first.result)) {
      plan.status = StageStatus::kFailed;
      plan.reason = format("NLopt stopped with %s after %d evaluations (max_eval %d)",
                           first.status.c_str(), m.evaluations, max_eval_);
      return plan;
    }
    ForceVector f = p.Z * Eigen::Vector3d(y[0], y[1], y[2]);

    // Solve 2: least total normal force at (almost) that Psi.
    if (least_force_) {
      const double s_star = mechanics::psi_of(p, f);
      const double s_target = s_star - kTieBreakSlackRel * std::abs(s_star);
      for (int i = 0; i < 3; ++i) {
        const double root = (s_target - p.offset_m_rad[i]) / p.gain;
        m.lower[i] = std::clamp(root > 0.0 ? root * root : 0.0, p.n_min, p.f_max);
      }
      const int before = m.evaluations;
      std::vector<double> x(y.begin(), y.begin() + 3);
      nlopt::opt opt(algorithm_, 3);
      opt.set_lower_bounds({-x_box, -x_box, -x_box});
      opt.set_upper_bounds({x_box, x_box, x_box});
      opt.set_min_objective(total_normal_force, &m);
      opt.add_inequality_mconstraint(tie_break_constraints, &m,
                                     std::vector<double>(kLinearRows, kConstraintTol));
      configure(opt);
      const Outcome second = run(opt, x);
      plan.iterations = m.evaluations;
      plan.diagnostics["solves"] = 2;
      plan.diagnostics["tie_break_evaluations"] = m.evaluations - before;
      if (usable(second.result) && violation_of(m, x.data()) <= kAcceptRel * p.f_max) {
        f = p.Z * Eigen::Vector3d(x[0], x[1], x[2]);
      } else {
        plan.reason = "the least-force tie-break solve ended with " + second.status +
                      "; the max-Psi solution is returned";
        plan.solver_status += " (tie-break: " + second.status + ")";
      }
    }
    fill_force_plan(p, f, kAcceptRel, plan);
    return plan;
  }

 private:
  void configure(nlopt::opt& opt) const {
    // xtol_rel only; ftol_rel is deliberately not set. In the epigraph form a step that barely
    // changes u is no sign of convergence (SLSQP often first restores the constraints, moving x
    // with u nearly fixed), and ftol_rel = 1e-12 stopped SLSQP early: FTOL_REACHED up to 1.2e-4
    // below the optimal Psi on 1000 random force-closure cases (up to 35 % before the best-point
    // bookkeeping of max_u). With xtol_rel alone the worst case was 1e-10.
    opt.set_xtol_rel(tolerance_);
    opt.set_maxeval(max_eval_);
  }

  // Converged, or stopped by roundoff at a feasible point (SLSQP often ends so at tight
  // tolerances): the point is then as good as double precision allows. MAXEVAL_REACHED and
  // failures are not.
  static bool usable(nlopt::result r) {
    return r == nlopt::SUCCESS || r == nlopt::STOPVAL_REACHED || r == nlopt::FTOL_REACHED ||
           r == nlopt::XTOL_REACHED || r == nlopt::ROUNDOFF_LIMITED;
  }

  ForceVector starting_forces(const MaxPsiProblem& p, bool* warm) const {
    return max_psi_start(p, warm_start_pinv_, kAcceptRel, warm);
  }

  double n_min_;
  bool least_force_;
  nlopt::algorithm algorithm_;
  double tolerance_;
  int max_eval_;
  bool warm_start_pinv_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::NloptMaxPsi, graspkit::ForceDistributor, "nlopt_max_psi",
    "Maximizes Psi = min_i Phi_i over balanced, friction-feasible forces with NLopt (SLSQP in "
    "the null space of A), then the least total normal force at that Psi"))
