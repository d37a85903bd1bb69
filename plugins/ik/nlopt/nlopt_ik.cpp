// IkSolver `nlopt`: numerical fingertip IK, one finger at a time, for any revolute chain with at
// least 3 joints.
//
// Per finger, from each start (below), two bound-constrained NLopt runs (LD_SLSQP or LD_LBFGS,
// analytic gradients from the position Jacobian, bounds = joint limits):
//   1. f(q) = |FK(q) - t|^2 + w |q - q_ref|^2   (w = posture_weight; q_ref = the seed if
//      given, else the preferred posture): pulls the start into the basin nearest q_ref and,
//      for redundant chains (> 3 joints), towards q_ref within the solution set;
//   2. f(q) = |FK(q) - t|^2 from there: removes the posture term's bias (it would otherwise
//      leave the tip ~ w |q - q_ref| / |J| short of the target, ~0.5 mm for w = 1e-4 m^2/rad^2),
//      stopping once |FK(q) - t| < reach_tolerance / 100.
// If that does not reach the target, run 2 alone from the same start: the posture term can pull
// a start towards a branch that the limits cut off (a local minimum on a bound) when the target
// is reachable only by the other branch.
// Starts, in order: q_ref, the preferred posture (if a seed was given), then `extra_starts`
// deterministic points of the joint box (a Halton sequence). The first start whose result
// reaches the target (|FK(q) - t| <= reach_tolerance) is taken; otherwise the smallest residual
// over all starts is reported: a local distance from the target to the reachable set within the
// limits (an upper bound on the true one).
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

struct Problem {
  const FingerModel* finger = nullptr;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  const double* q_ref = nullptr;
  double weight = 0;
  Eigen::Matrix3Xd J;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Best position-only cost seen (NLopt may end on an exception after a good point).
  double best_pos = std::numeric_limits<double>::infinity();
  std::vector<double> best_q;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& pb = *static_cast<Problem*>(data);
  ++pb.evaluations;
  const std::span<const double> q(x, n);
  kinematics::fingertip_and_jacobian(*pb.finger, q, pb.p, pb.J);
  const Eigen::Vector3d r = pb.p - pb.target;
  double f = r.squaredNorm();
  if (f < pb.best_pos) {
    pb.best_pos = f;
    pb.best_q.assign(x, x + n);
  }
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(grad, n);
    g = 2.0 * pb.J.transpose() * r;
  }
  if (pb.weight > 0) {
    for (unsigned k = 0; k < n; ++k) {
      const double d = x[k] - pb.q_ref[k];
      f += pb.weight * d * d;
      if (grad != nullptr) grad[k] += 2.0 * pb.weight * d;
    }
  }
  return f;
}

// Halton radical inverse: deterministic, well spread starts.
double halton(unsigned index, unsigned base) {
  double f = 1, r = 0;
  while (index > 0) {
    f /= base;
    r += f * (index % base);
    index /= base;
  }
  return r;
}

constexpr unsigned kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

class NloptIk final : public IkSolver {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "algorithm",
       .type = ParamType::kString,
       .default_yaml = "slsqp",
       .choices = "slsqp|lbfgs",
       .doc = "NLopt local gradient algorithm: LD_SLSQP or LD_LBFGS (both bound-constrained)"},
      {.name = "tolerance",
       .type = ParamType::kDouble,
       .default_yaml = "1e-12",
       .unit = "rad",
       .min = 0.0,
       .max = 1.0,
       .doc = "NLopt xtol_abs: stop when a step moves every joint less"},
      {.name = "max_eval",
       .type = ParamType::kInt,
       .default_yaml = "200",
       .min = 1.0,
       .max = 1e6,
       .doc = "objective evaluations per NLopt run (2 runs per start)"},
      {.name = "posture_weight",
       .type = ParamType::kDouble,
       .default_yaml = "1e-4",
       .unit = "m^2/rad^2",
       .min = 0.0,
       .max = 1.0,
       .doc = "w in |FK(q) - t|^2 + w |q - q_ref|^2 of the first run of each start; 1e-4 weighs "
              "1 rad of posture like 10 mm of position, enough to pick the basin near q_ref"},
      kinematics::kReachToleranceParam,
      {.name = "extra_starts",
       .type = ParamType::kInt,
       .default_yaml = "6",
       .min = 0.0,
       .max = 1000.0,
       .doc = "deterministic starts (Halton points of the joint box) after the seed/preferred "
              "posture, tried until one reaches the target"},
  };

  explicit NloptIk(const Params& params)
      : algorithm_(params.get_string("algorithm") == "lbfgs" ? nlopt::LD_LBFGS : nlopt::LD_SLSQP),
        xtol_(params.get_double("tolerance")),
        max_eval_(static_cast<int>(params.get_int("max_eval"))),
        weight_(params.get_double("posture_weight")),
        reach_tol_(params.get_double("reach_tolerance")),
        extra_starts_(static_cast<unsigned>(params.get_int("extra_starts"))) {}

  IkResult solve(const IkRequest& request) override {
    IkResult result;
    if (std::string why = kinematics::check_ik_request(request); !why.empty()) {
      return failed(result, std::move(why));
    }
    const HandModel& hand = *request.hand;
    const std::size_t nf = hand.fingers.size();
    const std::size_t dof = kinematics::joint_count(hand);
    for (const FingerModel& f : hand.fingers) {
      if (f.joints.size() < 3) {
        return failed(result, "finger " + f.name + " has " + std::to_string(f.joints.size()) +
                                  " joints; ik plugin nlopt needs at least 3 per finger");
      }
    }
    result.q_rad.resize(dof);
    result.reachable.assign(nf, false);
    result.residual_m.assign(nf, 0.0);
    std::string unreachable;
    for (std::size_t i = 0; i < nf; ++i) {
      const FingerModel& f = hand.fingers[i];
      const std::size_t n = f.joints.size();
      const std::size_t off = kinematics::joint_offset(hand, i);
      std::vector<double> q_pref(n, 0.0);
      if (i < hand.q_preferred_rad.size() && hand.q_preferred_rad[i].size() == n) {
        q_pref = hand.q_preferred_rad[i];
      }
      clamp(f, q_pref);
      std::vector<double> q_ref = q_pref;
      if (!request.q_seed_rad.empty()) {
        q_ref.assign(request.q_seed_rad.begin() + static_cast<std::ptrdiff_t>(off),
                     request.q_seed_rad.begin() + static_cast<std::ptrdiff_t>(off + n));
        clamp(f, q_ref);
      }
      double residual = 0;
      const std::vector<double> q = solve_finger(f, request.p_HF_targets[i], q_ref, q_pref,
                                                 !request.q_seed_rad.empty(), residual);
      std::copy(q.begin(), q.end(), result.q_rad.begin() + static_cast<std::ptrdiff_t>(off));
      result.residual_m[i] = residual;
      result.reachable[i] = residual <= reach_tol_;
      if (!result.reachable[i] && request.stop_at_unreachable) {
        return kinematics::stop_at_unreachable_finger(hand, i, result);
      }
      if (!result.reachable[i]) {
        std::ostringstream msg;
        msg << (unreachable.empty() ? "" : "; ") << "finger " << f.name
            << " cannot reach its target: " << residual
            << " m from the nearest point found within the joint limits";
        unreachable += msg.str();
      }
    }
    if (!unreachable.empty()) {
      result.status = StageStatus::kInfeasible;
      result.reason = unreachable;
    }
    return result;
  }

 private:
  static void clamp(const FingerModel& f, std::vector<double>& q) {
    for (std::size_t k = 0; k < q.size(); ++k) {
      q[k] = std::clamp(q[k], f.joints[k].lower_rad, f.joints[k].upper_rad);
    }
  }

  // One NLopt run from q (in place); returns the position-only residual |FK(q) - t|.
  double run(Problem& pb, std::vector<double>& q, double weight, bool polish) const {
    const unsigned n = static_cast<unsigned>(q.size());
    nlopt::opt opt(algorithm_, n);
    std::vector<double> lo(n), hi(n);
    for (unsigned k = 0; k < n; ++k) {
      lo[k] = pb.finger->joints[k].lower_rad;
      hi[k] = pb.finger->joints[k].upper_rad;
    }
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    pb.weight = weight;
    pb.best_pos = std::numeric_limits<double>::infinity();
    opt.set_min_objective(&objective, &pb);
    opt.set_xtol_abs(xtol_);
    opt.set_ftol_abs(polish ? 0.0 : 1e-16);
    opt.set_maxeval(max_eval_);
    if (polish) opt.set_stopval(std::pow(reach_tol_ / 100, 2));
    double f = 0;
    try {
      opt.optimize(q, f);
    } catch (const std::exception&) {
      // roundoff_limited and friends: keep the best point seen.
    }
    if (polish && !pb.best_q.empty()) q = pb.best_q;  // position-only: the best seen is the answer
    clamp(*pb.finger, q);
    return (kinematics::fingertip_position(*pb.finger, q) - pb.target).norm();
  }

  std::vector<double> solve_finger(const FingerModel& f, const Eigen::Vector3d& target,
                                   const std::vector<double>& q_ref,
                                   const std::vector<double>& q_pref, bool seeded,
                                   double& residual) const {
    const std::size_t n = f.joints.size();
    Problem pb;
    pb.finger = &f;
    pb.target = target;
    pb.q_ref = q_ref.data();
    pb.J.resize(3, static_cast<Eigen::Index>(n));
    std::vector<std::vector<double>> starts{q_ref};
    if (seeded) starts.push_back(q_pref);
    for (unsigned s = 1; s <= extra_starts_; ++s) {
      std::vector<double> q(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double u = halton(s, kPrimes[k % std::size(kPrimes)]);
        q[k] = f.joints[k].lower_rad + u * (f.joints[k].upper_rad - f.joints[k].lower_rad);
      }
      starts.push_back(std::move(q));
    }
    std::vector<double> best;
    residual = std::numeric_limits<double>::infinity();
    // Each start with the posture term first, then (if that did not reach) without it: the
    // posture term can pull a start into a branch that the limits cut off (a local minimum on a
    // bound) when the target is only reachable by the other branch.
    for (const std::vector<double>& start : starts) {
      for (const bool with_posture : {true, false}) {
        if (with_posture && !(weight_ > 0)) continue;
        std::vector<double> q = start;
        if (with_posture) run(pb, q, weight_, false);
        const double r = run(pb, q, 0.0, true);
        if (r < residual) {
          residual = r;
          best = q;
        }
        if (residual <= reach_tol_) return best;
      }
    }
    return best;
  }

  static IkResult& failed(IkResult& result, std::string reason) {
    result.status = StageStatus::kFailed;
    result.reason = std::move(reason);
    return result;
  }

  nlopt::algorithm algorithm_;
  double xtol_;
  int max_eval_;
  double weight_;
  double reach_tol_;
  unsigned extra_starts_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(graspkit::plugins::NloptIk, graspkit::IkSolver, "nlopt",
                                       "Numerical fingertip IK (NLopt SLSQP/L-BFGS, bounded, "
                                       "multi-start) for any chain of >= 3 revolute joints"))
