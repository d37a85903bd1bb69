// ForceDistributor `min_force`: the balanced force set with the least total normal force inside
// the soft-finger cones (torsion, gravity) with n_i >= n_min: the classic grasp-force
// optimisation (Buss, Hashtrudi-Zaad and Moore; Boyd and Wegbreit), the baseline every
// Psi-planner is compared with. Same interior-point solver and cones as spatial_max_psi.
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/spatial_plan.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class MinForce final : public ForceDistributor {
 public:
  static constexpr ParamDecl kParams[] = {kMinNormalForceParam};

  explicit MinForce(const Params& params) : n_min_(params.get_double("n_min")) {}

  ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) override {
    // With soft torsion: one solve of the true problem, not the torsion rounds.
    return distribute_spatial_true_lever(
        problem, contacts, n_min_, mechanics::SpatialObjective::kMinForce, false, "min_force");
  }

 private:
  double n_min_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::MinForce, graspkit::ForceDistributor, "min_force",
    "Least total normal force in the soft-finger cones with gravity (Buss/Boyd), n_i >= n_min"))
