// solve_spatial_forces: the convex solves that keep the soft-finger torsion lever valid for the
// force it is used with (spatial_forces.hpp).
#include <cmath>

#include "graspkit/mechanics/spatial_forces.hpp"

namespace graspkit::mechanics {
namespace {

double lever_at(const SpatialForceProblem& p, double n) {
  return torsion_lever_m(p.limits.radius_m, std::sqrt(n / p.limits.stiffness_N_per_m2));
}

bool meets_true_limit(const SpatialForceProblem& p, const SpatialForces& x) {
  for (int i = 0; i < p.grasp.contact_count; ++i) {
    const double n = x(p.grasp.normal_var(i));
    const double v = cone_violation_n(p.grasp, x, i, p.limits.mu, p.limits.stiffness_N_per_m2,
                                      p.limits.radius_m);
    if (v > 1e-12 * std::max(1.0, n)) return false;
  }
  return true;
}

bool uses_torsion(const SpatialForceProblem& p, const SpatialForces& x) {
  for (int i = 0; i < p.grasp.contact_count; ++i) {
    const int v = p.grasp.normal_var(i);
    if (std::abs(x(v + 3)) / p.lever_m[i] > 1e-6 * p.limits.mu * x(v)) return true;
  }
  return false;
}

// The max-Psi rounds stop once a round raises Psi by less than this, relative. A contact whose
// lower bound binds (it would press less, but less force means a shorter lever) lets each round
// move that bound by the 1e-6 relaxation only, so Psi creeps up by ~5e-7 relative a round for as
// many rounds as one allows; the creep's path depends on which of several optimal force sets
// the inner solver returned, so two solvers can only agree to about this.
constexpr double kLoopRiseRel = 1e-6;

double psi_floor_scale(const SpatialForceProblem& p, const SpatialSolveResult& best) {
  return std::max(std::abs(best.psi_m_rad), 1e-3 * spatial_psi_scale(p));
}

SpatialSolveResult tie_break(const SpatialForceProblem& p, const SpatialSolveResult& best,
                             const SpatialInnerSolver& inner) {
  SpatialForceProblem q = p;
  q.psi_floor = spatial_tie_break_floor(p, best.psi_m_rad);
  SpatialSolveResult least = inner(q, SpatialObjective::kMinForce, &best.x);
  if (!least.feasible || !least.converged) return best;
  least.newton_steps += best.newton_steps;
  return least;
}

SpatialSolveResult max_psi(SpatialForceProblem& p, const SpatialInnerSolver& inner) {
  SpatialSolveResult best = inner(p, SpatialObjective::kMaxPsi, nullptr);
  if (!best.feasible || !p.grasp.torsion()) return best;
  for (int round = 0; round < 6 && uses_torsion(p, best.x); ++round) {
    SpatialForceProblem q = p;
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      q.n_lo[i] = std::max(p.limits.n_min, best.x(p.grasp.normal_var(i)) * (1.0 - 1e-6));
      q.lever_m[i] = lever_at(q, q.n_lo[i]);
    }
    SpatialSolveResult next = inner(q, SpatialObjective::kMaxPsi, &best.x);
    // A solve that did not converge (the barrier's step limit) may end below the last answer,
    // which stays feasible here: keep that one.
    if (!next.feasible || !next.converged || next.psi_m_rad < best.psi_m_rad) break;
    next.newton_steps += best.newton_steps;
    const bool rising = next.psi_m_rad - best.psi_m_rad > kLoopRiseRel * psi_floor_scale(p, best);
    p = q;
    best = next;
    if (!rising) break;
  }
  return best;
}

SpatialSolveResult min_force(SpatialForceProblem& p, const SpatialInnerSolver& inner) {
  if (!p.grasp.torsion()) return inner(p, SpatialObjective::kMinForce, nullptr);
  const SpatialForceProblem conservative = p;  // levers at n_min: valid for every n_i >= n_min
  for (int i = 0; i < p.grasp.contact_count; ++i) p.lever_m[i] = lever_at(p, p.limits.f_max);
  SpatialSolveResult r = inner(p, SpatialObjective::kMinForce, nullptr);
  int steps = r.newton_steps;
  for (int round = 0; round < 8 && r.feasible; ++round) {
    if (meets_true_limit(p, r.x)) {
      r.newton_steps = steps;  // every solve's steps, as the other returns count them
      return r;
    }
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      p.lever_m[i] = lever_at(p, std::max(p.limits.n_min, r.x(p.grasp.normal_var(i))));
    }
    r = inner(p, SpatialObjective::kMinForce, nullptr);
    steps += r.newton_steps;
  }
  if (r.feasible) {
    SpatialForceProblem q = p;
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      q.n_lo[i] = std::max(p.limits.n_min, 0.9 * r.x(p.grasp.normal_var(i)));
      q.lever_m[i] = lever_at(q, q.n_lo[i]);
    }
    SpatialSolveResult safe = inner(q, SpatialObjective::kMinForce, nullptr);
    steps += safe.newton_steps;
    if (safe.feasible) {
      p = q;
      safe.newton_steps = steps;
      return safe;
    }
  }
  p = conservative;
  SpatialSolveResult safe = inner(p, SpatialObjective::kMinForce, nullptr);
  safe.newton_steps += steps;
  return safe;
}

}  // namespace

SpatialSolveResult solve_spatial_forces(SpatialForceProblem p, SpatialObjective objective,
                                        bool least_force_tie_break,
                                        const SpatialInnerSolver& inner) {
  if (objective == SpatialObjective::kMinForce) return min_force(p, inner);
  SpatialSolveResult best = max_psi(p, inner);
  if (best.feasible && least_force_tie_break) best = tie_break(p, best, inner);
  return best;
}

SpatialSolveResult solve_spatial_true_lever(SpatialForceProblem p, SpatialObjective objective,
                                            bool least_force_tie_break) {
  const SpatialInnerSolver barrier = [](const SpatialForceProblem& q, SpatialObjective o,
                                        const SpatialForces* start) {
    return solve_spatial_barrier(q, o, start);
  };
  if (!p.grasp.torsion()) return solve_spatial_forces(p, objective, least_force_tie_break, barrier);
  SpatialForceProblem exact = p;
  exact.exact_lever = true;
  SpatialSolveResult best = solve_spatial_barrier(exact, objective);
  // Max-Psi's rounds begin with the same phase I (levers at n_min), so their verdict on
  // feasibility is this one's; min-force's begin with the relaxation (levers at f_max).
  if (!best.feasible && objective == SpatialObjective::kMaxPsi) return best;
  if (!best.feasible || !best.converged || !meets_true_limit(exact, best.x)) {
    SpatialSolveResult rounds = solve_spatial_forces(p, objective, least_force_tie_break, barrier);
    rounds.newton_steps += best.newton_steps;
    return rounds;
  }
  if (objective == SpatialObjective::kMaxPsi && least_force_tie_break) {
    // The tie-break's primal-dual steps from the max-Psi answer (solve_spatial_barrier takes
    // them with the true lever): ~18 Newton steps a plan on the benchmark's prisms where the
    // barrier's centrings took ~28 (with intermediate centrings stopped at a decrement of
    // 1e-2) or 39; the same total force to 1e-10 f_max
    // (SpatialPlansRegression.TrueLeverTieBreak...).
    best = tie_break(exact, best, barrier);
  }
  return best;
}

}  // namespace graspkit::mechanics
