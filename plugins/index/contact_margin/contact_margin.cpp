// IndexEvaluator `contact_margin`: the paper's robustness index (Sec. 5.1). Phi(i) (Eq. 11) is
// the area under r - d_i(theta) over [-phi, phi]; Psi = min Phi; the curves are Eq. 10 sampled.
#include <cmath>
#include <string>

#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/planning/planar.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class ContactMargin final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "samples",
       .type = ParamType::kInt,
       .default_yaml = "101",
       .min = 0,
       .max = 100000,
       .doc = "points of the dr_i(theta) curves over [-phi, phi] (0: no curves; odd includes 0)"},
  };
  static constexpr OutputDecl kOutputs[] = {
      {.name = "psi",
       .unit = "m rad",
       .doc = "Psi = min_i Phi(i) (Sec. 5.1): the weakest finger's margin",
       .primary = true,
       .better = Better::kLarger},
      {.name = "psi_finger", .unit = "1", .doc = "the finger whose Phi is Psi (1-based)"},
      {.name = "phi",
       .kind = OutputKind::kPerContact,
       .unit = "m rad",
       .doc = "Phi(i) (Eq. 11): area under r - d_i(theta) over [-phi, phi]"},
  };

  explicit ContactMargin(const Params& params) : samples_(params.get_int("samples")) {
    if (samples_ == 1) throw ParamError("samples", "needs 0 (no curves) or at least 2 points");
  }

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan& forces) override {
    IndexReport report;
    report.primary = "psi";
    if (refuse_spatial(problem, "contact_margin", report)) return report;
    const mechanics::PlanarizeResult planar = planar_contacts(contacts);
    if (!planar.ok) {
      report.status = StageStatus::kInfeasible;
      report.reason = "contact_margin needs a planar 3-finger problem: " + planar.reason;
      return report;
    }
    if (forces.normal_n.size() != mechanics::kContactCount) {
      report.status = StageStatus::kInfeasible;
      report.reason = "contact_margin needs one normal force per contact";
      return report;
    }
    const double r = problem.fingertip.radius_m;
    std::array<double, mechanics::kContactCount> depth{};
    for (int i = 0; i < mechanics::kContactCount; ++i) {
      depth[i] =
          std::sqrt(std::max(0.0, forces.normal_n[i]) / problem.fingertip.stiffness_n_per_m2);
    }
    const mechanics::ContactMargins margins =
        mechanics::contact_margins(planar.contacts, depth, r, problem.phi_rad);
    report.scalars["psi"] = margins.psi_m_rad;
    report.scalars["psi_finger"] = margins.argmin + 1;
    report.per_contact["phi"] =
        std::vector<double>(margins.phi_m_rad.begin(), margins.phi_m_rad.end());
    if (samples_ >= 2) {
      Curve curve;
      curve.name = "dr_m";
      curve.x_name = "theta_rad";
      curve.x.resize(static_cast<std::size_t>(samples_));
      for (int i = 0; i < mechanics::kContactCount; ++i) {
        std::vector<double> dr(static_cast<std::size_t>(samples_));
        (void)mechanics::sample_depth_margin(
            planar.contacts.p_OC[i], planar.contacts.n_hat[i], r, depth[i], problem.phi_rad, dr,
            i == 0 ? std::span<double>(curve.x) : std::span<double>());
        curve.y.push_back(std::move(dr));
      }
      report.curves.push_back(std::move(curve));
    }
    return report;
  }

 private:
  std::int64_t samples_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::ContactMargin, graspkit::IndexEvaluator, "contact_margin",
    "The paper's index: Phi(i) per finger (Eq. 11), Psi = min Phi, and dr_i(theta) (Eq. 10)"))
