// ForceDistributor `exact_max_psi`: the largest Psi over every balanced, friction-feasible force
// set, by bisection on Psi with an exact polygon test per step (mechanics/max_psi_exact.hpp).
// No general solver; the reference the Ipopt and NLopt planners are tested against.
#include <chrono>

#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/planar.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class ExactMaxPsi final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {kMinNormalForceParam};

  explicit ExactMaxPsi(const Params& params) : n_min_(params.get_double("n_min")) {}

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    const auto start = std::chrono::steady_clock::now();
    ForcePlan plan;
    plan.method_used = "exact_max_psi";
    if (refuse_spatial(problem, "exact_max_psi", plan)) return plan;
    const MaxPsiSetup setup = max_psi_setup(problem, contacts, n_min_);
    if (!setup.ok) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = "exact_max_psi " + setup.reason;
      return plan;
    }
    const mechanics::MaxPsiResult result = mechanics::solve_max_psi_exact(setup.problem);
    plan.iterations = result.iterations;
    plan.solver_status = result.feasible ? "optimal" : "infeasible";
    if (!result.feasible) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = result.reason;
    } else {
      fill_force_plan(setup.problem, result.f, 1e-9, plan);
      plan.diagnostics["f_max_finger"] = result.f_max_finger + 1;
    }
    plan.diagnostics["solve_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return plan;
  }

 private:
  double n_min_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::ExactMaxPsi, graspkit::ForceDistributor, "exact_max_psi",
    "Largest Psi over all balanced friction-feasible forces: exact bisection, no solver"))
