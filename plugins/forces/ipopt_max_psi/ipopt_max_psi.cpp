// ForceDistributor `ipopt_max_psi`: the max-Psi problem (graspkit/mechanics/max_psi_problem.hpp)
// solved by Ipopt with exact first and second derivatives (max_psi_tnlp.hpp).
//
// 1. maximize s subject to s <= Phi_i(n_i), A f = 0, |t_i| <= mu n_i, n_min <= n_i <= f_max
//    (the epigraph form; convex, so Ipopt's local optimum is the global one);
// 2. tie_break = least_force: minimize sum_i n_i subject to the same constraints and
//    Phi_i(n_i) >= s* - kTieBreakSlackRel |s*| (keep Psi, press no harder than needed); when that
//    second solve fails, the first solution is kept and the reason says so.
//    tie_break = central (the default) skips it: an interior-point method's iterates follow the
//    central path, so among several maximizers Ipopt ends near the analytic centre of the optimal
//    set (as far from every friction-cone edge and force bound as the log barrier puts it). That
//    is a secondary goal too, and saves the second solve (about 4 ms, the bulk of the cost).
// The result is projected onto exact equilibrium and checked by fill_force_plan.
//
// Spatial problems (grasp.model: spatial):
// - soft torsion (without warm_start: barrier): one Ipopt solve of the true problem, the
//   torsion limit with the lever as the function of n_i it is (SpatialTnlp::Lever::kExact). Its
//   optimum is at least the torsion loop's (whose answers are feasible for it) and on some
//   grasps well above it (docs/spatial.md). If that solve does not converge, or ends outside a
//   true cone, Ipopt solves again from the barrier's true-lever answer; if that fails too, the
//   loop below decides. (No parameter selects the loop instead: a new parameter would show in the
//   parameters every plan echoes, planar ones included, which stay byte-identical.);
// - no torsion, or warm_start: barrier: the same torsion-lever loop as
//   spatial_max_psi (solve_spatial_forces) with Ipopt as its convex inner solver
//   (spatial_tnlp.hpp). Each torsion round after the first starts from the last round's
//   primal-dual point; warm_start: barrier starts the other solves from the barrier's own answer
//   (solve_spatial).
// tie_break least_force adds the least-total-force solve (on the same constraints) to either.
#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <string>

#include "graspkit/mechanics/pinv_polygon.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/planar.hpp"
#include "graspkit/planning/spatial_plan.hpp"
#include "graspkit/plugin.hpp"
#include "max_psi_tnlp.hpp"
#include "spatial_tnlp.hpp"

namespace graspkit::plugins {
namespace {

using mechanics::ForceVector;
using mechanics::MaxPsiProblem;
using mechanics::normal_slot;

// fill_force_plan's acceptance of the final forces, relative to f_max (after projection onto
// exact equilibrium): Ipopt's constr_viol_tol is `tolerance` (1e-10 N by default), so 1e-9 of
// f_max leaves a margin of 5x-50x for f_max in 0.5..5 N.
constexpr double kAcceptRel = 1e-9;

const char* status_text(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt status";
}

template <class... Args>
std::string format(const char* pattern, Args... args) {
  char text[320];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

bool solved(Ipopt::ApplicationReturnStatus status) {
  // Acceptable-level solutions still go through fill_force_plan's constraint check.
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

class IpoptMaxPsi final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {
      kMinNormalForceParam,
      {.name = "tie_break",
       .type = ParamType::kString,
       .default_yaml = "central",
       .choices = "central|least_force",
       .doc = "secondary goal among the maximizers: central = one solve, ending near the "
              "analytic centre of the optimal set; least_force = a second solve minimizing "
              "sum n_i with Psi kept to 1e-10 relative (about twice the time)"},
      {.name = "tolerance",
       .type = ParamType::kDouble,
       .default_yaml = "1e-10",
       .min = 1e-300,
       .max = 1e-2,
       .doc = "Ipopt's tol and constr_viol_tol (N); the epigraph variable is in sqrt(N), so Psi "
              "comes out to about this, relative"},
      {.name = "max_iter",
       .type = ParamType::kInt,
       .default_yaml = "200",
       .min = 1,
       .max = 10000,
       .doc = "Ipopt iteration limit per solve"},
      {.name = "print_level",
       .type = ParamType::kInt,
       .default_yaml = "0",
       .min = 0,
       .max = 12,
       .doc = "Ipopt's print_level (0 = silent, 5 = Ipopt's usual iteration log, on stdout: "
              "it mixes with graspkit's own output, --json included)"},
      {.name = "warm_start",
       .type = ParamType::kString,
       .default_yaml = "none",
       .choices = "none|pinv_polygon|barrier",
       .doc = "starting point: none = n_i = (n_min + f_max)/2, t_i = 0 projected onto "
              "equilibrium; pinv_polygon (planar) = the paper planner's forces (Eqs. 4-8) when "
              "they satisfy every constraint; barrier (spatial) = spatial_max_psi's barrier "
              "answer to each convex solve of spatial_max_psi's torsion rounds, which Ipopt "
              "then verifies and polishes (no longer an independent check of the barrier; "
              "without it soft torsion is one Ipopt solve with the exact lever)"},
  };

  explicit IpoptMaxPsi(const Params& params)
      : n_min_(params.get_double("n_min")),
        least_force_(params.get_string("tie_break") == "least_force"),
        tolerance_(params.get_double("tolerance")),
        max_iter_(static_cast<int>(params.get_int("max_iter"))),
        warm_start_pinv_(params.get_string("warm_start") == "pinv_polygon"),
        warm_start_barrier_(params.get_string("warm_start") == "barrier"),
        exact_lever_(!warm_start_barrier_),
        app_(new Ipopt::IpoptApplication()) {
    // One application per instance: constructing it registers every option (expensive).
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", static_cast<int>(params.get_int("print_level")));
    o.SetStringValue("sb", "yes");  // the banner; print_level 0 alone does not silence it
    o.SetNumericValue("tol", tolerance_);
    o.SetNumericValue("constr_viol_tol", tolerance_);
    o.SetIntegerValue("max_iter", max_iter_);
    // Ipopt relaxes bounds by 1e-8 (absolute, for |bound| < 1) by default, which would let n_i
    // fall 1e-8 N below n_min and break the 1e-9 f_max acceptance; the problem is small and well
    // conditioned, so the exact bounds cost nothing.
    o.SetNumericValue("bound_relax_factor", 0.0);
    // Speed (measured on this machine, Ipopt 3.11.9 + MUMPS 5.5): an iteration costs ~0.5 ms
    // whatever the problem size, mostly fixed overhead (Ipopt 3.11 times every task with
    // getrusage, ~100 calls an iteration; MUMPS's per-call setup). So fewer, cheaper iterations:
    // - max-Psi solve: monotone mu, one linear solve per iteration; Ipopt's default adaptive
    //   quality-function oracle needs about as many iterations here but makes 3x the timed
    //   calls (~1.5x the time), and is ~2x slower on infeasible problems (restoration); the
    //   tie-break LP: see solve();
    // - mumps_mem_percent 0: MUMPS's default 1000 % workspace is allocated and freed at every
    //   factorization, and glibc returns it to the kernel each time (brk, page faults: ~25 % of
    //   the time); Ipopt enlarges the workspace itself if MUMPS reports it too small.
    // (mehrotra_algorithm yes with monotone mu crashed Ipopt 3.11 here: not used.)
    o.SetIntegerValue("mumps_mem_percent", 0);
    o.SetStringValue("jac_c_constant", "yes");  // A f = 0
    // Initialize("") reads no ipopt.opt from the working directory: the declared parameters
    // are the whole configuration.
    init_status_ = app_->Initialize("");
  }

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    ForcePlan plan;
    plan.method_used = "ipopt_max_psi";
    if (problem.model == GraspModel::kSpatial) {
      if (init_status_ != Ipopt::Solve_Succeeded) return not_initialized(plan);
      if (exact_lever_ && problem.torsion == TorsionModel::kSoft) {
        return distribute_exact_lever(problem, contacts);
      }
      return distribute_rounds(problem, contacts);
    }
    const MaxPsiSetup setup = max_psi_setup(problem, contacts, n_min_);
    if (!setup.ok) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = "ipopt_max_psi " + setup.reason;
      return plan;
    }
    if (init_status_ != Ipopt::Solve_Succeeded) return not_initialized(plan);
    const MaxPsiProblem& p = setup.problem;
    bool warm = false;
    const ForceVector f0 = starting_forces(p, &warm);
    plan.diagnostics["warm_started"] = warm ? 1.0 : 0.0;

    // Solve 1: maximize Psi.
    Eigen::Matrix<double, 7, 1> start;
    start.head<6>() = f0;
    start(6) = mechanics::psi_of(p, f0) / p.gain;  // s0 = Psi(f0), in sqrt(N) units
    const std::array<double, 3> unused{};
    const Solve first = solve(p, MaxPsiTnlp::Mode::kMaxPsi, start, unused);
    plan.iterations = first.iterations;
    plan.solver_status = status_text(first.status);
    plan.diagnostics["solves"] = 1;
    if (!solved(first.status)) return failed(first, plan);
    ForceVector f = first.f;

    // Solve 2: least total normal force at (almost) that Psi.
    if (least_force_) {
      const double s_star = mechanics::psi_of(p, mechanics::project_to_equilibrium(p, f));
      const double s_target = s_star - kTieBreakSlackRel * std::abs(s_star);
      std::array<double, 3> lower{};
      for (int i = 0; i < 3; ++i) {
        const double root = (s_target - p.offset_m_rad[i]) / p.gain;
        lower[i] = std::clamp(root > 0.0 ? root * root : 0.0, p.n_min, p.f_max);
      }
      start.head<6>() = f;
      const Solve second = solve(p, MaxPsiTnlp::Mode::kLeastForce, start, lower);
      plan.iterations += second.iterations;
      plan.diagnostics["solves"] = 2;
      if (solved(second.status)) {
        f = second.f;
      } else {
        plan.reason = format(
            "the least-force tie-break solve ended with %s; the max-Psi solution is returned",
            status_text(second.status));
        plan.solver_status += std::string(" (tie-break: ") + status_text(second.status) + ")";
      }
    }
    fill_force_plan(p, f, kAcceptRel, plan);
    return plan;
  }

 private:
  ForcePlan& not_initialized(ForcePlan& plan) const {
    plan.status = StageStatus::kFailed;
    plan.solver_status = status_text(init_status_);
    plan.reason = std::string("Ipopt did not initialize: ") + plan.solver_status;
    return plan;
  }

  // The torsion loop of convex solves (solve_spatial_forces) with Ipopt as its inner solver.
  ForcePlan distribute_rounds(const GraspProblem& problem, const ContactSet& contacts) {
    return distribute_spatial(
        problem, contacts, n_min_, mechanics::SpatialObjective::kMaxPsi, least_force_,
        "ipopt_max_psi",
        [this](const mechanics::SpatialForceProblem& p, mechanics::SpatialObjective objective,
               const mechanics::SpatialForces* start) {
          return solve_spatial(p, objective, start);
        });
  }

  // How a solve starts: kCold = Ipopt's defaults (mu 0.1, bounds pushed 1e-2 inside);
  // kDuals = the last torsion round's primal-dual point; kPrimal = a near-optimal strictly
  // feasible point without multipliers (bound multipliers mu / slack, consistent with the small
  // mu; constraint multipliers by Ipopt's least-squares estimate).
  enum class Start { kCold, kDuals, kPrimal };

  // Soft torsion, no barrier start. One solve of the true problem (SpatialTnlp::Lever::kExact)
  // replaces the torsion loop's rounds; tie_break least_force adds the loop's least-force solve
  // (Psi kept above mechanics::spatial_tie_break_floor) on the same exact-lever constraints,
  // from the max-Psi answer.
  ForcePlan distribute_exact_lever(const GraspProblem& problem, const ContactSet& contacts) {
    const auto t0 = std::chrono::steady_clock::now();
    ForcePlan plan;
    plan.method_used = "ipopt_max_psi";
    const SpatialSetup setup = spatial_force_setup(problem, contacts, n_min_);
    if (!setup.ok) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = "ipopt_max_psi: " + setup.reason;
      return plan;
    }
    const mechanics::SpatialForceProblem& p = setup.problem;
    mechanics::SpatialSolveResult best =
        solve_exact(p, mechanics::SpatialObjective::kMaxPsi, nullptr, Start::kCold);
    int retried = 0;
    if (!usable(p, best)) {
      // The cold solve did not converge (grasp 251 of the test's 400: its iterates left the
      // cones at iteration 11 and restoration never recovered), or stopped at an acceptable
      // point outside a true cone (grasp 397: Solved_To_Acceptable_Level 1.2e-8 outside, which
      // the plan would carry into the torsion/friction limit). The true problem is not convex,
      // so a different start can succeed: the barrier's true-lever answer (strictly inside every
      // true cone, within its gap of a local optimum; ~40 us), which Ipopt then polishes from a
      // small barrier parameter, as warm_start: barrier does for the convex solves.
      const mechanics::SpatialSolveResult b =
          mechanics::solve_spatial_true_lever(p, mechanics::SpatialObjective::kMaxPsi, false);
      if (b.feasible) {
        mechanics::SpatialSolveResult polished =
            solve_exact(p, mechanics::SpatialObjective::kMaxPsi, &b.x, Start::kPrimal);
        polished.newton_steps += best.newton_steps;
        retried = 1;
        if (usable(p, polished)) best = polished;
      }
    }
    if (!usable(p, best)) {
      // Not solved (the problem is not convex, so Ipopt's infeasibility verdict is not final
      // either): the torsion loop's convex solves decide, with every iteration counted.
      ForcePlan rounds = distribute_rounds(problem, contacts);
      rounds.iterations += best.newton_steps;
      rounds.diagnostics["exact_lever"] = 0.0;
      rounds.diagnostics["exact_lever_retried"] = retried;
      return rounds;
    }
    if (least_force_) {
      mechanics::SpatialForceProblem q = p;
      q.psi_floor = mechanics::spatial_tie_break_floor(p, best.psi_m_rad);
      mechanics::SpatialSolveResult least =
          solve_exact(q, mechanics::SpatialObjective::kMinForce, &best.x, Start::kCold);
      if (usable(q, least)) {
        least.newton_steps += best.newton_steps;
        best = least;
      }
    }
    fill_spatial_force_plan(problem, p, best, "ipopt_max_psi", plan);
    plan.diagnostics["exact_lever"] = 1.0;
    plan.diagnostics["exact_lever_retried"] = retried;
    plan.diagnostics["solve_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return plan;
  }

  // An exact-lever answer the plan may carry: converged, and strictly inside every true cone
  // (cone_violation_n < 0; a normal solve ends ~1e-9 N inside, by SpatialTnlp::kConeMargin).
  static bool usable(const mechanics::SpatialForceProblem& p,
                     const mechanics::SpatialSolveResult& r) {
    if (!r.feasible || !r.converged) return false;
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      if (!(mechanics::cone_violation_n(p.grasp, r.x, i, p.limits.mu, p.limits.stiffness_N_per_m2,
                                        p.limits.radius_m) < 0.0))
        return false;
    }
    return true;
  }

  // A warm-started convex solve's answer is kept only strictly inside the round's own cones
  // (levers p.lever_m): Solved_To_Acceptable_Level can end outside them (the agreement test's
  // grasp 366 of 400 with warm_start: barrier: a round warm-started from the last round's duals
  // stopped there, and the plan was 6.4e-7 N outside its true cone; the rounds' guarantee
  // assumes each round's answer is inside that round's cones). Otherwise the cold solve
  // decides, as for a warm solve that fails.
  static bool inside_round_cones(const mechanics::SpatialForceProblem& p,
                                 const mechanics::SpatialForces& x) {
    const mechanics::SpatialGrasp& g = p.grasp;
    for (int i = 0; i < g.contact_count; ++i) {
      const int v = g.normal_var(i);
      double sq = x(v + 1) * x(v + 1) + x(v + 2) * x(v + 2);
      if (g.torsion()) sq += (x(v + 3) / p.lever_m[i]) * (x(v + 3) / p.lever_m[i]);
      if (!(std::sqrt(sq) < p.limits.mu * x(v))) return false;
    }
    return true;
  }

  // start_kind: kCold (from start, or Ipopt's default start), or kPrimal from a strictly
  // feasible, near-optimal start.
  mechanics::SpatialSolveResult solve_exact(const mechanics::SpatialForceProblem& p,
                                            mechanics::SpatialObjective objective,
                                            const mechanics::SpatialForces* start,
                                            Start start_kind) {
    Ipopt::SmartPtr<SpatialTnlp> nlp =
        new SpatialTnlp(p, objective, start, nullptr, SpatialTnlp::Lever::kExact);
    const Ipopt::ApplicationReturnStatus status = optimize_spatial(nlp, start_kind, true);
    last_.valid = false;  // its variables are scaled by e_ref: no warm start for the rounds
    return spatial_result(p, status, *nlp, 0);
  }

  // One convex solve of the spatial problem (the inner solver of solve_spatial_forces).
  mechanics::SpatialSolveResult solve_spatial(const mechanics::SpatialForceProblem& p,
                                              mechanics::SpatialObjective objective,
                                              const mechanics::SpatialForces* start) {
    // The torsion loop passes the last answer as the start of the next round: then (same
    // objective, same rows) Ipopt starts from that solve's multipliers too. The start is
    // feasible for the round, so its optimum is at least the start's Psi: a warm solve that
    // fails or ends below it (it happened on 3 of 100 test grasps: the loop would stop there,
    // up to 11 % short) is done again cold, as before the warm start. 1e-9 of the start's Psi
    // is below what the torsion loop distinguishes (it stops on rises under 1e-6).
    const bool warm = start && last_.valid && last_.objective == objective &&
                      last_.forces.size() == start->size() && last_.forces == *start;
    int warm_iterations = 0;
    if (warm) {
      Ipopt::SmartPtr<SpatialTnlp> nlp = new SpatialTnlp(p, objective, start, &last_);
      const Ipopt::ApplicationReturnStatus status = optimize_spatial(nlp, Start::kDuals);
      const double psi_start = mechanics::spatial_psi(p, *start);
      if (solved(status) && inside_round_cones(p, nlp->forces()) &&
          mechanics::spatial_psi(p, nlp->forces()) >= psi_start - 1e-9 * std::abs(psi_start)) {
        return spatial_result(p, status, *nlp, 0);
      }
      warm_iterations = nlp->iterations();
    } else if (warm_start_barrier_) {
      // warm_start: barrier. The barrier's answer is strictly feasible and within its 1e-9 gap
      // of the optimum, so Ipopt starts at a barrier parameter near its own end. When the
      // barrier finds no feasible point, or Ipopt does not converge from its answer, the cold
      // solve below decides (Ipopt's own infeasibility verdict).
      const mechanics::SpatialSolveResult b = mechanics::solve_spatial_barrier(p, objective, start);
      if (b.feasible) {
        Ipopt::SmartPtr<SpatialTnlp> nlp = new SpatialTnlp(p, objective, &b.x);
        const Ipopt::ApplicationReturnStatus status = optimize_spatial(nlp, Start::kPrimal);
        if (solved(status) && inside_round_cones(p, nlp->forces()))
          return spatial_result(p, status, *nlp, 0);
        warm_iterations = nlp->iterations();
      }
    }
    Ipopt::SmartPtr<SpatialTnlp> nlp = new SpatialTnlp(p, objective, start);
    const Ipopt::ApplicationReturnStatus status = optimize_spatial(nlp, Start::kCold);
    return spatial_result(p, status, *nlp, warm_iterations);
  }

  void set_start_options(Start start) {
    // Only on a change: the application starts with Ipopt's defaults, which are kCold's.
    if (start == start_options_) return;
    start_options_ = start;
    Ipopt::OptionsList& o = *app_->Options();
    o.SetStringValue("warm_start_init_point", start == Start::kDuals ? "yes" : "no");
    o.SetNumericValue("mu_init", start == Start::kCold ? 0.1 : kWarmMuInit);
    o.SetStringValue("bound_mult_init_method", start == Start::kPrimal ? "mu-based" : "constant");
    const double push = start == Start::kPrimal ? kWarmPush : 1e-2;
    o.SetNumericValue("bound_push", push);
    o.SetNumericValue("bound_frac", push);
    o.SetNumericValue("slack_bound_push", push);
    o.SetNumericValue("slack_bound_frac", push);
    o.SetNumericValue("warm_start_bound_push", kWarmPush);
    o.SetNumericValue("warm_start_bound_frac", kWarmPush);
    o.SetNumericValue("warm_start_slack_bound_push", kWarmPush);
    o.SetNumericValue("warm_start_slack_bound_frac", kWarmPush);
    o.SetNumericValue("warm_start_mult_bound_push", kWarmPush);
  }

  // adaptive_mu: Ipopt's adaptive barrier update with Mehrotra's probing oracle instead of the
  // monotone one (bench_spatial_forces' 64 prisms, exact lever: 19.8 -> 15.4 iterations a plan,
  // 9.0 -> 8.6 ms in one run each, and the one of the 100 test grasps that hit max_iter with
  // monotone mu converges in 60; on the convex solves without torsion it was slower,
  // 5.1 -> 6.2 ms).
  Ipopt::ApplicationReturnStatus optimize_spatial(const Ipopt::SmartPtr<SpatialTnlp>& nlp,
                                                  Start start, bool adaptive_mu = false) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetStringValue("jac_d_constant", "no");
    o.SetStringValue("hessian_constant", "no");
    o.SetStringValue("mu_strategy", adaptive_mu ? "adaptive" : "monotone");
    o.SetStringValue("mu_oracle", adaptive_mu ? "probing" : "quality-function");
    // No iterative refinement unless the residual asks for it (Ipopt's default is at least one
    // step): each refinement is one more MUMPS solve, and MUMPS 5.5 computes its save/restore
    // size (dmumps_compute_memory_save, Fortran string compares) on every call, over half of
    // the instructions of a plan. callgrind over spatial_planners_test's grasps: 3.93e9 ->
    // 3.19e9 instructions in ipopt_max_psi on the 100 with torsion, 4.55e9 -> 3.51e9 on the 200
    // without, the same iterations. (The planar solves keep Ipopt's default: their outputs
    // stay byte-identical.)
    o.SetIntegerValue("min_refinement_steps", 0);
    set_start_options(start);
    const Ipopt::ApplicationReturnStatus status =
        optimize(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    last_ = nlp->duals();  // the next round starts from this answer's forces, if at all
    return status;
  }

  mechanics::SpatialSolveResult spatial_result(const mechanics::SpatialForceProblem& p,
                                               Ipopt::ApplicationReturnStatus status,
                                               const SpatialTnlp& nlp, int extra_iterations) const {
    mechanics::SpatialSolveResult out;
    out.newton_steps = nlp.iterations() + extra_iterations;
    if (solved(status)) {
      out.feasible = out.converged = true;
      out.x = nlp.forces();
      out.psi_m_rad = mechanics::spatial_psi(p, out.x);
    } else if (status == Ipopt::Infeasible_Problem_Detected) {
      out.reason = format(
          "Ipopt found no balanced force set inside the soft-finger cones (mu = %g) with "
          "n_min <= n_i <= f_max = %g N (Infeasible_Problem_Detected after %d iterations)",
          p.limits.mu, p.limits.f_max, out.newton_steps);
    } else {
      out.reason = format("Ipopt stopped with %s after %d iterations (max_iter %d)",
                          status_text(status), out.newton_steps, max_iter_);
    }
    return out;
  }

  // OptimizeTNLP catches Ipopt's and other exceptions and returns them as a status. Ipopt 3.11
  // (Debian 12) calls MUMPS without a lock of its own and MUMPS keeps Fortran module state, so
  // instances on different threads (`graspkit compare --threads`) solve one at a time.
  Ipopt::ApplicationReturnStatus optimize(Ipopt::SmartPtr<Ipopt::TNLP> nlp) {
    static std::mutex solver_mutex;
    const std::lock_guard<std::mutex> lock(solver_mutex);
    return app_->OptimizeTNLP(nlp);
  }

  struct Solve {
    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    ForceVector f = ForceVector::Zero();
    int iterations = 0;
  };

  Solve solve(const MaxPsiProblem& p, MaxPsiTnlp::Mode mode,
              const Eigen::Matrix<double, 7, 1>& start, const std::array<double, 3>& lower) {
    Ipopt::SmartPtr<MaxPsiTnlp> nlp = new MaxPsiTnlp(p, mode, start, lower);
    const bool lp = mode == MaxPsiTnlp::Mode::kLeastForce;
    app_->Options()->SetStringValue("jac_d_constant", lp ? "yes" : "no");
    app_->Options()->SetStringValue("hessian_constant", lp ? "yes" : "no");
    // See the constructor: monotone mu for the max-Psi solve; for the linear tie-break the
    // adaptive strategy with Mehrotra's probing oracle (made for LPs) takes ~8 iterations
    // instead of ~20.
    app_->Options()->SetStringValue("mu_strategy", lp ? "adaptive" : "monotone");
    app_->Options()->SetStringValue("mu_oracle", lp ? "probing" : "quality-function");
    set_start_options(Start::kCold);  // the spatial path changes them on this application
    app_->Options()->SetIntegerValue("min_refinement_steps", 1);  // Ipopt's default
    Solve result;
    result.status = optimize(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    result.f = nlp->x().head<6>();
    result.iterations = nlp->iterations();
    return result;
  }

  ForcePlan& failed(const Solve& solve, ForcePlan& plan) const {
    if (solve.status == Ipopt::Infeasible_Problem_Detected) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = format(
          "Ipopt found no force set with A f = 0, |t_i| <= mu n_i and %g <= n_i <= f_max N "
          "(Infeasible_Problem_Detected after %d iterations): the contacts admit no balanced "
          "grasp within the friction cones",
          n_min_, solve.iterations);
    } else {
      plan.status = StageStatus::kFailed;
      plan.reason = format("Ipopt stopped with %s after %d iterations (max_iter %d)",
                           status_text(solve.status), solve.iterations, max_iter_);
    }
    return plan;
  }

  ForceVector starting_forces(const MaxPsiProblem& p, bool* warm) const {
    return max_psi_start(p, warm_start_pinv_, kAcceptRel, warm);
  }

  double n_min_;
  bool least_force_;
  double tolerance_;
  int max_iter_;
  bool warm_start_pinv_;
  bool warm_start_barrier_;
  bool exact_lever_;
  // Warm start of a torsion round from the last round's primal-dual point (bench_spatial_forces'
  // 64 prisms with soft torsion: ~76 -> ~44 Ipopt iterations a plan). The round only raises n_lo
  // to 1 - 1e-6 of the last n_i and lengthens the levers, so that point stays feasible and
  // nearly optimal: start at a barrier parameter near the last solve's final one (~1e-11; over
  // the benchmark's first ~25 plans 1e-8 took 47 iterations a plan and 1e-6 54, against 43) and
  // push it off its bounds by no more than 1e-10 (Ipopt's default 1e-3 would undo the 1e-6 step
  // and the round's progress). The same for a start at the barrier's answer (warm_start:
  // barrier; mu 1e-6 or 1e-4 there took 2-3x the iterations of 1e-9).
  static constexpr double kWarmMuInit = 1e-10;
  static constexpr double kWarmPush = 1e-10;
  SpatialTnlp::Duals last_;  // the last spatial solve's point, for the next torsion round
  Start start_options_ = Start::kCold;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::ApplicationReturnStatus init_status_ = Ipopt::Internal_Error;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::IpoptMaxPsi, graspkit::ForceDistributor, "ipopt_max_psi",
    "Maximizes Psi = min_i Phi_i over balanced, friction-feasible forces with Ipopt (interior "
    "point, exact Hessian); planar and spatial problems"))
