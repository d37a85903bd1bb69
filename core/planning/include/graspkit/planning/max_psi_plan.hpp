#pragma once
// Shared by the max-Psi ForceDistributor plugins (exact_max_psi, ipopt_max_psi, nlopt_max_psi):
// the problem from the interface types, the n_min parameter they all declare, and the ForcePlan
// from a solution.
#include <string>

#include "graspkit/mechanics/max_psi_problem.hpp"
#include "graspkit/params.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

inline constexpr ParamDecl kMinNormalForceParam = {
    .name = "n_min", .type = ParamType::kDouble, .default_yaml = "0.01", .unit = "N",
    .min = 1e-9, .max = 1e3,
    .doc = "smallest normal force a finger may apply (> 0; keeps sqrt(n) differentiable)"};

// The least-force tie-break keeps Psi within this relative margin of the optimum it found: a
// solver's second solve needs a little room to be strictly feasible, and 1e-10 keeps the result
// within the 1e-9 the tests ask of every planner.
inline constexpr double kTieBreakSlackRel = 1e-10;

struct MaxPsiSetup {
  bool ok = false;
  mechanics::MaxPsiProblem problem;
  std::string reason;  // why the contacts or values do not make a max-Psi problem
};

MaxPsiSetup max_psi_setup(const GraspProblem& problem, const ContactSet& contacts, double n_min_N);

// Where a max-Psi solver starts: with `warm_start_pinv`, the paper planner's equilibrium-only
// forces (Eqs. 4-8) when they satisfy every constraint to tol_rel (*warm set true); otherwise
// n_i = (n_min + f_max) / 2, t_i = 0, projected onto equilibrium.
mechanics::ForceVector max_psi_start(const mechanics::MaxPsiProblem& problem, bool warm_start_pinv,
                                     double tol_rel, bool* warm);

// Fills normal_n, tangential_n, force_O_n, and diagnostics (psi, equilibrium residual, friction
// and bound violations) from f, after projecting it onto exact equilibrium. Marks the plan
// kFailed with a reason when f violates a constraint by more than tol_rel (relative to f_max).
void fill_force_plan(const mechanics::MaxPsiProblem& problem, const mechanics::ForceVector& f,
                     double tol_rel, ForcePlan& plan);

}  // namespace graspkit
