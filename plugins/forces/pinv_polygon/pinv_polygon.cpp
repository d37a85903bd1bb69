// ForceDistributor `pinv_polygon`: the paper's method (Sec. 4.2, Eqs. 4-8, and Eq. 14 for the
// index). The computation is graspkit::mechanics::plan_pinv_polygon; this adapts it to the
// interface: planar check, parameters, and the result with its reason.
#include <string>

#include "graspkit/planning/planar.hpp"
#include "graspkit/mechanics/pinv_polygon.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class PinvPolygon final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "maximize_psi",
       .type = ParamType::kBool,
       .default_yaml = "true",
       .doc = "add Eq. 14's four inequalities, which make the ray sum maximise Psi"},
      {.name = "fallback",
       .type = ParamType::kString,
       .default_yaml = "balance",
       .choices = "none|balance",
       .doc = "when Eq. 14 leaves no solution: none = infeasible, balance = use the "
              "equilibrium-only (Eqs. 7-8) solution and say so"},
  };

  explicit PinvPolygon(const Params& params)
      : maximize_psi_(params.get_bool("maximize_psi")),
        fallback_(params.get_string("fallback") == "balance" ? mechanics::Eq14Fallback::kBalance
                                                             : mechanics::Eq14Fallback::kNone) {}

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    ForcePlan plan;
    if (refuse_spatial(problem, "pinv_polygon", plan)) return plan;
    const mechanics::PlanarizeResult planar = planar_contacts(contacts);
    if (!planar.ok) {
      plan.status = StageStatus::kInfeasible;
      plan.reason = "pinv_polygon needs a planar 3-finger problem: " + planar.reason;
      return plan;
    }
    mechanics::PinvPolygonParams params;
    params.friction_coefficient = problem.friction;
    params.max_normal_force_N = problem.f_max_n;
    params.stiffness_N_per_m2 = problem.fingertip.stiffness_n_per_m2;
    params.phi_rad = problem.phi_rad;
    params.maximize_psi = maximize_psi_;
    params.fallback = fallback_;
    const mechanics::PinvPolygonPlan result = mechanics::plan_pinv_polygon(planar.contacts, params);
    plan.reason = result.reason;
    plan.method_used = std::string(result.method_used);
    plan.solver_status = result.feasible ? "solved" : "empty cone";
    plan.diagnostics["equilibrium_residual_rel"] = result.equilibrium_residual;
    plan.diagnostics["cone_rows"] = result.row_count;
    plan.diagnostics["cone_rays"] = result.rays.ray_count;
    plan.diagnostics["f_norm_n"] = result.f_norm;
    plan.diagnostics["used_eq14"] = result.used_eq14 ? 1.0 : 0.0;
    if (result.alpha >= 0) plan.diagnostics["alpha"] = result.alpha + 1;  // 1-based, as the paper
    if (!result.feasible) {
      plan.status = StageStatus::kInfeasible;
      return plan;
    }
    for (int i = 0; i < mechanics::kContactCount; ++i) {
      plan.normal_n.push_back(result.n_N[i]);
      plan.tangential_n.push_back(result.t_N[i]);
      plan.force_O_n.push_back(
          planar_force(planar.contacts.n_hat[i], result.n_N[i], result.t_N[i]));
    }
    return plan;
  }

 private:
  bool maximize_psi_;
  mechanics::Eq14Fallback fallback_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::PinvPolygon, graspkit::ForceDistributor, "pinv_polygon",
    "The paper's method: pseudo-inverse basis, friction cone, sum of unit extreme rays (Eqs. 4-8, "
    "14)"))
