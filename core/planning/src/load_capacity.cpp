#include "graspkit/planning/load_capacity.hpp"

#include <limits>

#include "graspkit/planning/spatial_plan.hpp"

namespace graspkit {
namespace {

bool holds(GraspProblem problem, const ContactSet& contacts, double mass_kg, double n_min_N) {
  problem.object_mass_kg = mass_kg;
  const SpatialSetup setup = spatial_force_setup(problem, contacts, n_min_N);
  if (!setup.ok) return false;
  return mechanics::solve_spatial_forces(setup.problem, mechanics::SpatialObjective::kMinForce,
                                         false, barrier_inner_solver())
      .feasible;
}

}  // namespace

LoadCapacity load_capacity(const GraspProblem& problem, const ContactSet& contacts, int steps,
                           double n_min_N) {
  LoadCapacity out;
  const double g = problem.gravity_O_m_s2.norm();
  out.infeasible_n = std::numeric_limits<double>::infinity();
  if (!holds(problem, contacts, 0.0, n_min_N)) return out;
  out.ok = true;
  double lo = 0.0, hi = problem.object_mass_kg;
  if (holds(problem, contacts, hi, n_min_N)) {
    out.holdable_n = hi * g;
    return out;
  }
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (lo + hi);
    (holds(problem, contacts, mid, n_min_N) ? lo : hi) = mid;
  }
  out.holdable_n = lo * g;
  out.infeasible_n = hi * g;
  return out;
}

}  // namespace graspkit
