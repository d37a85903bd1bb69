#pragma once
// Force planning on spatial soft-finger grasps (docs/spatial.md): the convex problems the
// spatial planners solve, and a fast interior-point solver for them.
//
// Over the balanced force sets x = x_p + Z y (G x + w_ext = 0; Z an orthonormal null-space basis,
// x_p the least-norm particular solution) the constraints of contact i are
//   ||(t1_i, t2_i, m_i / e_i)|| <= mu n_i        (friction and torsion, one second-order cone)
//   n_lo_i <= n_i <= f_max
// with the torsion lever e_i held fixed within one solve (see plan_spatial_forces for how it
// follows the planned force). Objectives:
//   kMaxPsi   maximize s subject to Phi_i(n_i) = gain_i sqrt(n_i / k_e) + offset_i >= s;
//   kMinForce minimize sum n_i, optionally subject to Phi_i(n_i) >= psi_floor.
// Both are convex (Phi_i is concave in n_i, the cones are convex), so the solver's answer is the
// global optimum of each.
//
// Solver: a primal log-barrier method on (y, s) with damped Newton steps and the standard barrier
// -log(mu^2 n^2 - |v|^2) of the second-order cone; a phase I (minimize a common shift u of all
// constraints) finds a strictly feasible start or proves there is none. Every iterate is strictly
// feasible and exactly balanced (the equality is built into x = x_p + Z y), so a returned force
// set satisfies every constraint; the objective is within `gap_rel` of the optimum.
#include <array>
#include <functional>
#include <limits>
#include <string>

#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/mechanics/spatial_margin.hpp"

namespace graspkit::mechanics {

using NullSpaceBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                     kMaxSpatialForceVars, kMaxSpatialForceVars>;

enum class SpatialObjective { kMaxPsi, kMinForce };

struct SpatialForceLimits {
  double mu = 0.5;      // friction coefficient, >= 0
  double f_max = 5.0;   // N, > 0
  double n_min = 0.01;  // N, 0 < n_min <= f_max
  double stiffness_N_per_m2 = 4.2e5;
  double radius_m = 0.012;
};

struct SpatialForceProblem {
  SpatialGrasp grasp;
  SpatialForceLimits limits;
  std::array<SpatialMarginTerms, kMaxSpatialContacts> margin{};  // Phi_i terms
  std::array<double, kMaxSpatialContacts> lever_m{};             // e_i of the cones (torsion only)
  std::array<double, kMaxSpatialContacts> n_lo{};                // lower bounds, >= n_min
  double psi_floor = -std::numeric_limits<double>::infinity();   // kMinForce only
  // With torsion: the main stage's cones use the true lever e(n_i) of each iterate's own depth
  // (lever_m then only serves phase I, where e(n_lo_i) is a valid lower bound); the problem is
  // then not convex (see solve_spatial_true_lever).
  bool exact_lever = false;
  // From the grasp map, by make_spatial_force_problem:
  SpatialForces x_p;
  NullSpaceBasis Z;
  int rank = 0;
};

struct SpatialForceProblemResult {
  bool ok = false;
  SpatialForceProblem problem;
  std::string reason;
};

// Equilibrium part (x_p, Z) and the margin terms over `axes` (the index's rotation axes).
// Fails when the limits are out of range or the contacts cannot balance the external wrench at
// all (it lies outside the span of G).
[[nodiscard]] SpatialForceProblemResult make_spatial_force_problem(
    const SpatialGrasp& grasp, const SpatialForceLimits& limits, double phi_rad,
    std::span<const Eigen::Vector3d> axes);

[[nodiscard]] double spatial_phi(const SpatialForceProblem& p, int contact, double n_N) noexcept;
[[nodiscard]] double spatial_psi(const SpatialForceProblem& p, const SpatialForces& x) noexcept;

// The Psi scale of p: max_i gain_i sqrt(f_max / k_e), the largest Phi_i term any force reaches.
[[nodiscard]] double spatial_psi_scale(const SpatialForceProblem& p) noexcept;

// The least-force tie-break's floor below the largest Psi psi_star:
// psi_star - kTieBreakPsiSlack max(|psi_star|, the Psi scale). Every tie-break (the barrier
// planners', ipopt_max_psi's) keeps Psi >= this. 1e-8, not tighter: the set it leaves is that
// thin, and at 1e-9 the Psi row's value (a difference of O(Psi) terms) kept too few digits for
// any barrier solve to reach the least total (docs/spatial.md, "The tie-break's floor").
inline constexpr double kTieBreakPsiSlack = 1e-8;
[[nodiscard]] double spatial_tie_break_floor(const SpatialForceProblem& p,
                                             double psi_star) noexcept;

struct SpatialSolveOptions {
  double gap_rel = 1e-9;  // duality gap bound, relative to the objective's scale
  int max_newton_steps = 400;
  // false: the main stage (and phase I) by the barrier's centrings only, never the primal-dual
  // steps: the reference path the tests hold the primal-dual one to (both end at the central
  // point of the same t_final).
  bool primal_dual = true;
};

struct SpatialSolveResult {
  bool feasible = false;
  bool converged = false;  // false: step limit hit (x is still feasible when feasible is true)
  std::string reason;
  SpatialForces x;
  double psi_m_rad = 0.0;
  int newton_steps = 0;
};

// `start` (optional) must be strictly feasible for p, else it is ignored and phase I runs.
[[nodiscard]] SpatialSolveResult solve_spatial_barrier(const SpatialForceProblem& p,
                                                       SpatialObjective objective,
                                                       const SpatialForces* start = nullptr,
                                                       const SpatialSolveOptions& options = {});

// The true soft-torsion problem in one barrier solve (spatial_max_psi's and min_force's path):
// exact_lever set, so every iterate's cones use e(n_i) at its own depth. The barrier
// -log(mu^2 n^2 - |t|^2 - m^2 / e(n)^2) is not convex there (m^2 / (n e(n)^2) is not, for
// dr < 3r/4); the Newton steps use its exact Hessian where that is positive definite, else its
// convex part (the lever's curvature term dropped), with the line search on the true barrier, so
// the answer is a local optimum of the true problem (a KKT point within the barrier's gap).
// Phase I keeps the levers at n_lo (a strictly feasible start for the true problem). With
// least_force_tie_break, a max-Psi answer is followed by the least total force with
// Psi >= spatial_tie_break_floor(Psi*) on the same exact cones. Without torsion it is
// solve_spatial_barrier. When the one solve does not converge, or (min-force) finds no feasible
// point (phase I's levers at n_lo are conservative; the min-force rounds start from the relaxation
// with the levers at f_max), the torsion rounds (solve_spatial_forces with the barrier) decide.
[[nodiscard]] SpatialSolveResult solve_spatial_true_lever(SpatialForceProblem p,
                                                          SpatialObjective objective,
                                                          bool least_force_tie_break);

}  // namespace graspkit::mechanics

namespace graspkit::mechanics {

// One convex solve of p (the barrier above, or another solver with the same contract).
using SpatialInnerSolver = std::function<SpatialSolveResult(
    const SpatialForceProblem&, SpatialObjective, const SpatialForces* start)>;

// The torsion lever depends on the planned force (e_i grows with dr_i = sqrt(n_i / k_e)), which
// makes the true problem non-convex. This drives a sequence of convex solves whose levers are
// always valid for the answer they give, so the result satisfies the torsion limit at its own
// depths (cone_violation_n <= 0):
// - kMaxPsi: start with e_i at n_min (valid for any n_i >= n_min); then repeatedly raise n_lo_i to
//   the last solution's n_i and e_i to its lever. The last solution stays feasible, so Psi never
//   falls; stop when Psi stops rising or no contact uses its torsion (then a larger lever cannot
//   change the optimum: the cone's gradient in m is zero there).
// - kMinForce: first the relaxation with e_i at f_max (the largest lever): if its answer meets the
//   true limit it is optimal. Otherwise fixed-point steps e_i <- e(n_i); a last conservative solve
//   (n_i >= 0.9 of the last n_i, e_i at that bound) guarantees the limit.
// Without torsion it is one solve. With least_force_tie_break, a max-Psi answer is followed by the
// least total normal force with Psi >= spatial_tie_break_floor(Psi*): no finger presses harder
// than Psi needs.
[[nodiscard]] SpatialSolveResult solve_spatial_forces(SpatialForceProblem p,
                                                      SpatialObjective objective,
                                                      bool least_force_tie_break,
                                                      const SpatialInnerSolver& inner);

}  // namespace graspkit::mechanics
