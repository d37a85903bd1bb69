// IndexEvaluator `ferrari_canny`: the L1 epsilon quality of Ferrari and Canny in the planar
// wrench space (f_x, f_y, tau / rho) (mechanics/epsilon_quality.hpp; docs/indices.md). It depends
// on the contacts only, not on the planned forces.
#include <algorithm>
#include <cmath>
#include <string>

#include "graspkit/mechanics/epsilon_quality.hpp"
#include "graspkit/mechanics/force_closure.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class FerrariCanny final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "cone_edges",
       .type = ParamType::kInt,
       .default_yaml = "2",
       .min = 2,
       .max = 32,
       .doc = "unit force directions per friction cone, evenly spaced in angle over the cone (2: "
              "its two edges; more approach the |f| <= 1 arc)"},
      {.name = "torque_scale",
       .type = ParamType::kDouble,
       .default_yaml = "0",
       .unit = "m",
       .min = 0.0,
       .max = 100.0,
       .doc = "rho of tau / rho; 0: the largest distance from O_obj to a cross-section vertex "
              "(or to a contact when there is no cross-section)"},
  };

  explicit FerrariCanny(const Params& params)
      : edges_(static_cast<int>(params.get_int("cone_edges"))),
        rho_(params.get_double("torque_scale")) {}

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan&) override {
    IndexReport report;
    report.primary = "epsilon_l1";
    std::vector<Eigen::Vector2d> p, n;
    for (std::size_t i = 0; i < contacts.contacts.size(); ++i) {
      const Contact& c = contacts.contacts[i];
      // Planar method: a normal out of the cross-section plane would be silently flattened.
      if (std::abs(c.n_hat_O.z()) > 1e-9 * c.n_hat_O.norm() || !(c.n_hat_O.norm() > 0.0)) {
        report.status = StageStatus::kInfeasible;
        report.reason = "ferrari_canny is planar: contact " + std::to_string(i + 1) +
                        " has a normal out of the x-y plane or of zero length";
        return report;
      }
      p.emplace_back(c.p_OC.x(), c.p_OC.y());
      n.emplace_back(Eigen::Vector2d(c.n_hat_O.x(), c.n_hat_O.y()).normalized());
    }
    double rho = rho_;
    if (rho == 0.0) {
      for (const auto& v : problem.prism.polygon_O_m) rho = std::max(rho, v.norm());
      if (problem.prism.polygon_O_m.empty()) {
        for (const auto& q : p) rho = std::max(rho, q.norm());
      }
      if (!(rho > 0.0)) rho = 1.0;
    }
    mechanics::EpsilonParams params;
    params.friction_coefficient = problem.friction;
    params.cone_edges = edges_;
    params.torque_scale_m = rho;
    const mechanics::EpsilonResult r = mechanics::epsilon_l1(p, n, params);
    if (!r.ok) {
      report.status = StageStatus::kFailed;
      report.reason = "ferrari_canny: " + r.reason;
      return report;
    }
    report.scalars["epsilon_l1"] = r.epsilon;
    report.scalars["torque_scale_m"] = rho;
    report.scalars["hull_facets"] = r.facets;
    report.scalars["cone_edges"] = edges_;
    report.scalars["force_closure"] = mechanics::force_closure(p, n, problem.friction) ? 1.0 : 0.0;
    return report;
  }

 private:
  int edges_;
  double rho_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::FerrariCanny, graspkit::IndexEvaluator, "ferrari_canny",
    "L1 epsilon quality (Ferrari-Canny): largest origin-centred ball in the hull of the contact "
    "wrenches (f_x, f_y, tau / rho)"))
