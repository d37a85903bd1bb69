// ContactSelector `surface_sampler`: contacts sampled on a spatial problem's surface
// (area-weighted, seeded, where the fingertip's disc fits on a near-flat patch), tuples of
// finger_count of them pruned by cheap point-contact tests and the weight bound, confirmed
// force-closed by the 6-D epsilon, scored by the host's ranking, the best K returned
// (core/surface_selection.hpp; docs/spatial.md).
#include "graspkit/planning/surface_selection.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class SurfaceSampler final : public ContactSelector {
 public:
  static constexpr auto kParams = kSurfaceSelectionParams;

  explicit SurfaceSampler(const Params& params) : settings_(surface_selection_settings(params)) {}

  ContactSelection select(const GraspProblem& problem, const SelectionContext& context) override {
    return select_on_surface(problem, context, settings_, "surface_sampler");
  }

 private:
  SurfaceSelectionSettings settings_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::SurfaceSampler, graspkit::ContactSelector, "surface_sampler",
    "Contacts sampled on a spatial problem's surface; force-closure tuples ranked by the host's "
    "score"))
