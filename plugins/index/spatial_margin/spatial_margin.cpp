// IndexEvaluator `spatial_margin`: the paper's robustness index carried to 3-D
// (mechanics/spatial_margin.hpp, docs/spatial.md). Phi_i is the mean over grasp.rotation_axes of
// the area under r - d_i(theta) for rotations about each axis; Psi = min Phi. On a planar problem
// (or with rotation_axes: [z] and contacts at one height) it equals contact_margin (Eq. 11).
#include <cmath>
#include <string>

#include "graspkit/mechanics/spatial_margin.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class SpatialMargin final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "samples",
       .type = ParamType::kInt,
       .default_yaml = "0",
       .min = 0,
       .max = 100000,
       .doc = "points of the r - d_i(theta) curves per rotation axis (0: no curves)"},
  };
  static constexpr OutputDecl kOutputs[] = {
      {.name = "psi",
       .unit = "m rad",
       .doc = "Psi = min_i Phi_i: the weakest finger's margin",
       .primary = true,
       .better = Better::kLarger},
      {.name = "psi_finger", .unit = "1", .doc = "the finger whose Phi_i is Psi (1-based)"},
      {.name = "phi",
       .kind = OutputKind::kPerContact,
       .unit = "m rad",
       .doc = "Phi_i: area under r - d_i(theta), averaged over grasp.rotation_axes"},
  };

  explicit SpatialMargin(const Params& params) : samples_(params.get_int("samples")) {
    if (samples_ == 1) throw ParamError("samples", "needs 0 (no curves) or at least 2 points");
  }

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan& forces) override {
    IndexReport report;
    report.primary = "psi";
    const std::size_t k = contacts.contacts.size();
    if (k == 0 || forces.normal_n.size() != k) {
      report.status = StageStatus::kInfeasible;
      report.reason = "spatial_margin needs one normal force per contact";
      return report;
    }
    const std::vector<Eigen::Vector3d> z_only = {Eigen::Vector3d::UnitZ()};
    const std::vector<Eigen::Vector3d>& axes =
        problem.model == GraspModel::kSpatial ? problem.rotation_axes_O : z_only;
    const double r = problem.fingertip.radius_m;
    std::vector<double> phi(k), depth(k);
    double psi = HUGE_VAL;
    int argmin = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const Contact& c = contacts.contacts[i];
      depth[i] =
          std::sqrt(std::max(0.0, forces.normal_n[i]) / problem.fingertip.stiffness_n_per_m2);
      const mechanics::SpatialMarginTerms terms =
          mechanics::spatial_margin_terms(c.p_OC, c.n_hat_O, r, problem.phi_rad, axes);
      phi[i] = terms.gain * depth[i] + terms.offset;
      if (phi[i] < psi) {
        psi = phi[i];
        argmin = static_cast<int>(i);
      }
    }
    report.scalars["psi"] = psi;
    report.scalars["psi_finger"] = argmin + 1;
    report.per_contact["phi"] = phi;
    if (samples_ >= 2) add_curves(problem, contacts, depth, axes, report);
    return report;
  }

 private:
  // r - d_i(theta) per axis: curve "dr_m_axis<k>" over theta_rad, one row per contact.
  void add_curves(const GraspProblem& problem, const ContactSet& contacts,
                  const std::vector<double>& depth, const std::vector<Eigen::Vector3d>& axes,
                  IndexReport& report) const {
    const auto n = static_cast<std::size_t>(samples_);
    for (std::size_t a = 0; a < axes.size(); ++a) {
      Curve curve;
      curve.name = "dr_m_axis" + std::to_string(a + 1);
      curve.x_name = "theta_rad";
      for (std::size_t s = 0; s < n; ++s) {
        curve.x.push_back(-problem.phi_rad + 2.0 * problem.phi_rad * static_cast<double>(s) /
                                                 static_cast<double>(n - 1));
      }
      for (std::size_t i = 0; i < contacts.contacts.size(); ++i) {
        std::vector<double> dr;
        for (double theta : curve.x) {
          dr.push_back(mechanics::spatial_depth_margin_at(
              contacts.contacts[i].p_OC, contacts.contacts[i].n_hat_O, problem.fingertip.radius_m,
              depth[i], axes[a], theta));
        }
        curve.y.push_back(std::move(dr));
      }
      report.curves.push_back(std::move(curve));
    }
  }

  std::int64_t samples_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::SpatialMargin, graspkit::IndexEvaluator, "spatial_margin",
    "Spatial Psi: Phi_i averaged over rotation axes (closed form); the paper's Eq. 11 about z"))
