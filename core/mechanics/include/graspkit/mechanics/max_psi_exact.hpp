#pragma once
// exact_max_psi: the optimum of the max-Psi problem (max_psi_problem.hpp) without a general
// solver.
//
// Method. Scaling a feasible force set up until its largest normal force is f_max keeps it
// balanced and inside the friction cones and raises every Phi_i, so some optimum has
// n_j = f_max for some finger j. For each j the s-independent constraints (the six friction
// half-spaces and n_i <= f_max) cut the plane n_j(x) = f_max of the null-space coordinates x into
// a convex polygon Q_j, computed once by clipping. Psi >= s holds exactly when some Q_j meets the
// two half-planes n_i >= l_i(s) = max(n_min, ((s - offset_i) / gain)^2) of the other fingers (and
// l_j(s) <= f_max): a clip of a small polygon. That test is monotone in s, so bisection on s
// converges to the optimal Psi to the last bits of a double (64 steps at most).
//
// Tie-break: among the optimal force sets the one with the least total normal force (the vertex
// minimising sum n_i over the final polygons): no finger presses harder than Psi requires.
#include <string>

#include "graspkit/mechanics/max_psi_problem.hpp"

namespace graspkit::mechanics {

struct MaxPsiResult {
  bool feasible = false;
  std::string reason;       // why infeasible; empty when feasible
  ForceVector f = ForceVector::Zero();
  double psi_m_rad = 0.0;
  int iterations = 0;       // bisection steps
  int f_max_finger = -1;    // 0-based j of the slice n_j = f_max that holds the solution
};

[[nodiscard]] MaxPsiResult solve_max_psi_exact(const MaxPsiProblem& problem);

}  // namespace graspkit::mechanics
