#include "graspkit/planning/spatial_plan.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace graspkit {

SpatialSetup spatial_force_setup(const GraspProblem& problem, const ContactSet& contacts,
                                 double n_min_N) {
  SpatialSetup setup;
  std::vector<Eigen::Vector3d> points, normals;
  for (const Contact& c : contacts.contacts) {
    points.push_back(c.p_OC);
    normals.push_back(c.n_hat_O);
  }
  const bool spatial = problem.model == GraspModel::kSpatial;
  const bool torsion = spatial && problem.torsion == TorsionModel::kSoft;
  const Eigen::Vector3d gravity = spatial ? problem.gravity_O_m_s2 : Eigen::Vector3d::Zero();
  const mechanics::SpatialGraspResult grasp = mechanics::make_spatial_grasp(
      points, normals, torsion, problem.object_mass_kg, problem.p_OBcm_m, gravity);
  if (!grasp.ok) {
    setup.reason = grasp.reason;
    return setup;
  }
  mechanics::SpatialForceLimits limits;
  limits.mu = problem.friction;
  limits.f_max = problem.f_max_n;
  limits.n_min = n_min_N;
  limits.stiffness_N_per_m2 = problem.fingertip.stiffness_n_per_m2;
  limits.radius_m = problem.fingertip.radius_m;
  const std::vector<Eigen::Vector3d> z_only = {Eigen::Vector3d::UnitZ()};
  mechanics::SpatialForceProblemResult made = mechanics::make_spatial_force_problem(
      grasp.grasp, limits, problem.phi_rad, spatial ? problem.rotation_axes_O : z_only);
  if (!made.ok) {
    setup.reason = made.reason;
    return setup;
  }
  setup.problem = std::move(made.problem);
  setup.ok = true;
  return setup;
}

mechanics::SpatialInnerSolver barrier_inner_solver() {
  return [](const mechanics::SpatialForceProblem& p, mechanics::SpatialObjective objective,
            const mechanics::SpatialForces* start) {
    return mechanics::solve_spatial_barrier(p, objective, start);
  };
}

void fill_spatial_force_plan(const GraspProblem& problem, const mechanics::SpatialForceProblem& p,
                             const mechanics::SpatialSolveResult& result, const std::string& who,
                             ForcePlan& plan) {
  plan.iterations = result.newton_steps;
  if (!result.feasible) {
    plan.status = StageStatus::kInfeasible;
    plan.solver_status = "infeasible";
    plan.reason = who + ": " + result.reason;
    return;
  }
  plan.solver_status = result.converged ? "optimal" : "step limit";
  if (!result.converged) plan.reason = who + ": " + result.reason;
  const mechanics::SpatialGrasp& g = p.grasp;
  const bool spatial = problem.model == GraspModel::kSpatial;
  double total = 0.0, violation = -HUGE_VAL;
  for (int i = 0; i < g.contact_count; ++i) {
    const int v = g.normal_var(i);
    plan.normal_n.push_back(result.x(v));
    plan.tangential_n.push_back(result.x(v + 1));
    plan.force_O_n.push_back(mechanics::contact_force(g, result.x, i));
    total += result.x(v);
    violation = std::max(
        violation, mechanics::cone_violation_n(g, result.x, i, p.limits.mu,
                                               p.limits.stiffness_N_per_m2, p.limits.radius_m));
    if (!spatial) continue;
    plan.tangential_2d_n.emplace_back(result.x(v + 1), result.x(v + 2));
    plan.tangent_frame_O.push_back({g.contacts[i].t1_hat, g.contacts[i].t2_hat});
    plan.torsion_nm.push_back(mechanics::contact_torsion(g, result.x, i));
  }
  plan.diagnostics["psi_m_rad"] = result.psi_m_rad;
  plan.diagnostics["equilibrium_residual_rel"] =
      mechanics::spatial_equilibrium_residual(g, result.x);
  plan.diagnostics["cone_violation_n"] = std::max(0.0, violation);
  plan.diagnostics["total_normal_force_n"] = total;
  if (spatial) plan.diagnostics["weight_n"] = g.w_ext.head<3>().norm();
}

namespace {

// setup, one solve (`solve` maps the force problem to its answer), the plan filled and timed.
template <class Solve>
ForcePlan distribute_with(const GraspProblem& problem, const ContactSet& contacts, double n_min_N,
                          const std::string& who, const Solve& solve) {
  const auto start = std::chrono::steady_clock::now();
  ForcePlan plan;
  plan.method_used = who;
  const SpatialSetup setup = spatial_force_setup(problem, contacts, n_min_N);
  if (!setup.ok) {
    plan.status = StageStatus::kInfeasible;
    plan.reason = who + ": " + setup.reason;
    return plan;
  }
  const mechanics::SpatialSolveResult result = solve(setup.problem);
  fill_spatial_force_plan(problem, setup.problem, result, who, plan);
  plan.diagnostics["solve_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace

ForcePlan distribute_spatial(const GraspProblem& problem, const ContactSet& contacts,
                             double n_min_N, mechanics::SpatialObjective objective,
                             bool least_force_tie_break, const std::string& who,
                             const mechanics::SpatialInnerSolver& inner) {
  return distribute_with(
      problem, contacts, n_min_N, who, [&](const mechanics::SpatialForceProblem& p) {
        return mechanics::solve_spatial_forces(p, objective, least_force_tie_break, inner);
      });
}

ForcePlan distribute_spatial_true_lever(const GraspProblem& problem, const ContactSet& contacts,
                                        double n_min_N, mechanics::SpatialObjective objective,
                                        bool least_force_tie_break, const std::string& who) {
  return distribute_with(
      problem, contacts, n_min_N, who, [&](const mechanics::SpatialForceProblem& p) {
        return mechanics::solve_spatial_true_lever(p, objective, least_force_tie_break);
      });
}

}  // namespace graspkit
