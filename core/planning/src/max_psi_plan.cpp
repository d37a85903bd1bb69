#include "graspkit/planning/max_psi_plan.hpp"

#include <fmt/format.h>

#include "graspkit/planning/planar.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"

namespace graspkit {

MaxPsiSetup max_psi_setup(const GraspProblem& problem, const ContactSet& contacts, double n_min_N) {
  MaxPsiSetup setup;
  const mechanics::PlanarizeResult planar = planar_contacts(contacts);
  if (!planar.ok) {
    setup.reason = "needs a planar 3-finger problem: " + planar.reason;
    return setup;
  }
  mechanics::MaxPsiParams params;
  params.friction_coefficient = problem.friction;
  params.max_normal_force_N = problem.f_max_n;
  params.min_normal_force_N = n_min_N;
  params.stiffness_N_per_m2 = problem.fingertip.stiffness_n_per_m2;
  params.radius_m = problem.fingertip.radius_m;
  params.phi_rad = problem.phi_rad;
  mechanics::MaxPsiProblemResult made = mechanics::make_max_psi_problem(planar.contacts, params);
  if (!made.ok) {
    setup.reason = made.reason;
    return setup;
  }
  setup.problem = made.problem;
  setup.ok = true;
  return setup;
}

mechanics::ForceVector max_psi_start(const mechanics::MaxPsiProblem& p, bool warm_start_pinv,
                                     double tol_rel, bool* warm) {
  *warm = false;
  if (warm_start_pinv) {
    mechanics::PinvPolygonParams pp;
    pp.friction_coefficient = p.mu;
    pp.max_normal_force_N = p.f_max;
    pp.maximize_psi = false;
    const mechanics::PinvPolygonPlan paper = mechanics::plan_pinv_polygon(p.contacts, pp);
    if (paper.feasible && mechanics::constraint_violation(p, paper.f_all).within(tol_rel)) {
      *warm = true;
      return paper.f_all;
    }
  }
  mechanics::ForceVector f = mechanics::ForceVector::Zero();
  for (int i = 0; i < mechanics::kContactCount; ++i) {
    f(mechanics::normal_slot(i)) = 0.5 * (p.n_min + p.f_max);
  }
  return mechanics::project_to_equilibrium(p, f);
}

void fill_force_plan(const mechanics::MaxPsiProblem& problem, const mechanics::ForceVector& raw,
                     double tol_rel, ForcePlan& plan) {
  using mechanics::normal_slot;
  using mechanics::tangent_slot;
  const mechanics::ForceVector f = mechanics::project_to_equilibrium(problem, raw);
  const mechanics::ConstraintViolation v = mechanics::constraint_violation(problem, f);
  plan.normal_n.clear();
  plan.tangential_n.clear();
  plan.force_O_n.clear();
  for (int i = 0; i < mechanics::kContactCount; ++i) {
    plan.normal_n.push_back(f(normal_slot(i)));
    plan.tangential_n.push_back(f(tangent_slot(i)));
    plan.force_O_n.push_back(
        planar_force(problem.contacts.n_hat[i], f(normal_slot(i)), f(tangent_slot(i))));
  }
  plan.diagnostics["psi_m_rad"] = mechanics::psi_of(problem, f);
  plan.diagnostics["equilibrium_residual_rel"] = v.equilibrium_residual;
  plan.diagnostics["friction_violation_n"] = v.friction_N;
  plan.diagnostics["bound_violation_n"] = v.bounds_N;
  plan.diagnostics["equilibrium_projection_n"] = (f - raw).norm();
  if (!v.within(tol_rel)) {
    plan.status = StageStatus::kFailed;
    plan.reason = fmt::format(
        "the solver's forces violate the constraints beyond {:g} relative: friction by {:.3g} N, "
        "bounds by {:.3g} N",
        tol_rel, v.friction_N, v.bounds_N);
  }
}

}  // namespace graspkit
