// ForceDistributor `spatial_max_psi`: the largest spatial Psi over every balanced force set inside
// the soft-finger cones, with gravity (docs/spatial.md). An interior-point method on the
// null-space coordinates of the grasp map, exact second-order cones (no linearisation); the
// torsion lever follows the planned force (mechanics/spatial_forces.hpp). On a planar problem it
// solves the paper's problem (no gravity, rotations about z) and matches exact_max_psi's Psi.
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/spatial_plan.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class SpatialMaxPsi final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {kMinNormalForceParam, kLeastForceTieBreakParam};

  explicit SpatialMaxPsi(const Params& params)
      : n_min_(params.get_double("n_min")), tie_break_(params.get_bool("least_force_tie_break")) {}

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    // With soft torsion: one solve of the true problem, not the torsion rounds.
    return distribute_spatial_true_lever(problem, contacts, n_min_,
                                         mechanics::SpatialObjective::kMaxPsi, tie_break_,
                                         "spatial_max_psi");
  }

 private:
  double n_min_;
  bool tie_break_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::SpatialMaxPsi, graspkit::ForceDistributor, "spatial_max_psi",
    "Largest spatial Psi: soft-finger cones with torsion, gravity; interior-point, exact cones"))
