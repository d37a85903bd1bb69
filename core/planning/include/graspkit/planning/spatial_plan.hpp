#pragma once
// Shared by the spatial ForceDistributor plugins (spatial_max_psi, min_force, ipopt_max_psi in
// spatial mode): the spatial force problem from the interface types, and the ForcePlan from a
// solution. A planar problem (grasp.model: planar) is read as the spatial problem it is a
// special case of: no gravity, rotations about z only, no torsion, so a spatial planner gives
// the planar planners' Psi on it.
#include <optional>
#include <string>

#include "graspkit/mechanics/spatial_forces.hpp"
#include "graspkit/params.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

inline constexpr ParamDecl kLeastForceTieBreakParam = {
    .name = "least_force_tie_break",
    .type = ParamType::kBool,
    .default_yaml = "true",
    .doc =
        "among the force sets of the largest Psi, take the one with the least total normal "
        "force (a second convex solve)"};

struct SpatialSetup {
  bool ok = false;
  mechanics::SpatialForceProblem problem;
  std::string reason;
};

SpatialSetup spatial_force_setup(const GraspProblem& problem, const ContactSet& contacts,
                                 double n_min_N);

// The barrier solver of mechanics/spatial_forces.hpp as an inner solver.
mechanics::SpatialInnerSolver barrier_inner_solver();

// Fills the plan from a solve: normal_n, tangential_n (t1, along t1_hat: the planar tangent for a
// horizontal normal), force_O_n, and for spatial problems the 2-D tangential forces, their
// frames and the torsion; diagnostics (psi, equilibrium residual, cone violation, total force).
// An infeasible solve becomes kInfeasible with `who` and the solver's reason.
void fill_spatial_force_plan(const GraspProblem& problem, const mechanics::SpatialForceProblem& p,
                             const mechanics::SpatialSolveResult& result, const std::string& who,
                             ForcePlan& plan);

// The whole distribute() of a spatial planner: setup, the torsion-lever solves with `inner`
// (the barrier solver unless given), the plan filled and timed (diagnostics.solve_time_s); `who`
// names the plugin.
ForcePlan distribute_spatial(const GraspProblem& problem, const ContactSet& contacts,
                             double n_min_N, mechanics::SpatialObjective objective,
                             bool least_force_tie_break, const std::string& who,
                             const mechanics::SpatialInnerSolver& inner = barrier_inner_solver());

// The same with one solve of the true soft-torsion problem (mechanics::solve_spatial_true_lever,
// the torsion rounds as its fallback): what spatial_max_psi and min_force run.
ForcePlan distribute_spatial_true_lever(const GraspProblem& problem, const ContactSet& contacts,
                                        double n_min_N, mechanics::SpatialObjective objective,
                                        bool least_force_tie_break, const std::string& who);

}  // namespace graspkit
