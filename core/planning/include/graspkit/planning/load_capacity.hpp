#pragma once
// The heaviest load a contact set can hold: the largest weight s m |g| (same centre of mass and
// direction of gravity as the problem) for which a balanced set of forces exists inside the
// soft-finger cones with n_min <= n_i <= f_max, found by bisection on s over the min_force
// problem (spatial_plan.hpp). For fixed torsion levers the feasible loads form an interval
// containing 0 (the feasible set is convex in (forces, s)), so the bisection brackets its end;
// the levers follow the forces (spatial_forces.hpp), which the bracket does not prove monotone. It
// explains an infeasible selection with a number from the mechanics: the honest "weight W N exceeds
// what these contacts can hold: H N" (docs/spatial.md).
#include "graspkit/types.hpp"

namespace graspkit {

struct LoadCapacity {
  bool ok = false;            // false: the contacts cannot even hold zero load (no balanced set)
  double holdable_n = 0.0;    // largest weight shown feasible, N (a lower bound within tolerance)
  double infeasible_n = 0.0;  // smallest weight shown infeasible, N (+inf when none was)
};

// Bisection between 0 and the problem's weight, `steps` halvings (the bracket shrinks to
// weight / 2^steps). n_min as min_force's default.
LoadCapacity load_capacity(const GraspProblem& problem, const ContactSet& contacts, int steps = 12,
                           double n_min_N = 0.01);

}  // namespace graspkit
