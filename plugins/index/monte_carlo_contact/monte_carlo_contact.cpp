// IndexEvaluator `monte_carlo_contact`: the fraction of sampled object pose errors under which
// every fingertip, held at its Eq. 9 target, still touches the prism, by exact planar geometry
// (mechanics/pose_error_contact.hpp). A check of the paper's Eq. 10 bound; docs/indices.md.
#include <cmath>
#include <string>

#include "graspkit/core/planar.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/pose_error_contact.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class MonteCarloContact final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "samples",
       .type = ParamType::kInt,
       .default_yaml = "20000",
       .min = 1,
       .max = 1000000000,
       .doc = "pose errors sampled"},
      {.name = "max_translation",
       .type = ParamType::kDouble,
       .default_yaml = "0.002",
       .unit = "m",
       .min = 0.0,
       .max = 1.0,
       .doc = "radius of the disc the translation error is drawn from"},
      {.name = "phi",
       .type = ParamType::kDouble,
       .default_yaml = "-1",
       .unit = "rad",
       .min = -1.0,
       .max = 3.14159,
       .doc = "rotation errors in [-phi, phi]; negative: grasp.phi"},
      {.name = "distribution",
       .type = ParamType::kString,
       .default_yaml = "uniform",
       .choices = "uniform|gaussian",
       .doc = "uniform in the disc and the interval, or Gaussian (sigma = sigma_fraction x the "
              "bound, per coordinate) truncated to them"},
      {.name = "sigma_fraction",
       .type = ParamType::kDouble,
       .default_yaml = "0.5",
       .min = 1e-3,
       .max = 10.0,
       .doc = "Gaussian sigma as a fraction of max_translation and of phi"},
      {.name = "seed",
       .type = ParamType::kInt,
       .default_yaml = "1",
       .min = 0,
       .doc = "seed of the sample sequence (same samples for the same seed everywhere)"},
  };

  explicit MonteCarloContact(const Params& params) : phi_(params.get_double("phi")) {
    mc_.samples = static_cast<std::uint64_t>(params.get_int("samples"));
    mc_.max_translation_m = params.get_double("max_translation");
    mc_.distribution = params.get_string("distribution") == "gaussian"
                           ? mechanics::PoseDistribution::kGaussian
                           : mechanics::PoseDistribution::kUniform;
    mc_.sigma_fraction = params.get_double("sigma_fraction");
    mc_.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  }

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan& forces) override {
    IndexReport report;
    report.primary = "kept_fraction";
    const mechanics::PlanarizeResult planar = planar_contacts(contacts);
    if (!planar.ok) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs a planar 3-finger problem: " + planar.reason;
      return report;
    }
    if (forces.normal_n.size() != mechanics::kContactCount) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs one normal force per contact";
      return report;
    }
    if (problem.prism.polygon_O_m.size() < 3) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs the object's cross-section";
      return report;
    }
    std::array<double, mechanics::kContactCount> n{};
    for (int i = 0; i < mechanics::kContactCount; ++i) n[i] = forces.normal_n[i];
    const mechanics::FingertipTargets targets = mechanics::fingertip_targets(
        planar.contacts, n, problem.fingertip.radius_m, problem.fingertip.stiffness_n_per_m2);
    if (!targets.ok) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact: " + targets.reason;
      return report;
    }
    mechanics::MonteCarloParams mc = mc_;
    mc.phi_rad = phi_ < 0.0 ? problem.phi_rad : phi_;
    const mechanics::ConvexOutline outline(problem.prism.polygon_O_m);
    const mechanics::MonteCarloResult r =
        mechanics::monte_carlo_contact(outline, targets.p_OR, problem.fingertip.radius_m, mc);
    report.scalars["kept_fraction"] = r.fraction();
    report.scalars["kept_stderr"] = r.standard_error();
    report.scalars["samples"] = static_cast<double>(r.samples);
    report.scalars["phi_rad"] = mc.phi_rad;
    std::vector<double> per_finger;
    for (auto k : r.kept_finger) {
      per_finger.push_back(static_cast<double>(k) / static_cast<double>(r.samples));
    }
    report.per_contact["kept_fraction_finger"] = per_finger;
    return report;
  }

 private:
  mechanics::MonteCarloParams mc_;
  double phi_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::MonteCarloContact, graspkit::IndexEvaluator, "monte_carlo_contact",
    "Fraction of sampled object pose errors under which every fingertip keeps contact (exact "
    "geometry), with its standard error"))
