// ContactSelector `force_closure`: candidate contacts sampled along the cross-section's edges,
// every triple tested for frictional force closure, the survivors scored by the host's ranking
// (stages.contacts.rank) and filtered by reachability; the best K are returned (docs/contacts.md).
#include <cmath>
#include <string>

#include "graspkit/core/triple_selection.hpp"
#include "graspkit/mechanics/edge_candidates.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

// After the shared parameters: the triples considered.
constexpr ParamDecl kForceClosureParams[] = {
    {.name = "distinct_edges",
     .type = ParamType::kBool,
     .default_yaml = "true",
     .doc = "one contact per edge (the paper's grasp; the paper's planner cannot distribute "
            "forces on two contacts of one straight edge)"},
    {.name = "max_triples",
     .type = ParamType::kInt,
     .default_yaml = "0",
     .min = 0,
     .max = 100000000,
     .doc = "0: every triple; else a random subset of this many (seeded)"},
    {.name = "seed",
     .type = ParamType::kInt,
     .default_yaml = "1",
     .min = 0,
     .doc = "seed of the max_triples subset"},
};

class ForceClosureSelector final : public ContactSelector {
 public:
  static constexpr auto kParams = concat_params(kTripleSelectionParams, kForceClosureParams);

  explicit ForceClosureSelector(const Params& params)
      : respect_fingertip_(params.get_bool("respect_fingertip")) {
    sampling_.spacing_m = params.get_double("spacing");
    sampling_.edge_margin_m = params.get_double("edge_margin");
    sampling_.corner_angle_rad = params.get_double("corner_angle");
    options_.top_k = static_cast<std::size_t>(params.get_int("top_k"));
    options_.min_separation_m = params.get_double("min_separation");
    options_.assignments_tried = static_cast<int>(params.get_int("assignments_tried"));
    options_.distinct_edges = params.get_bool("distinct_edges");
    options_.max_triples = static_cast<std::size_t>(params.get_int("max_triples"));
    options_.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  }

  ContactSelection select(const GraspProblem& problem, const SelectionContext& context) override {
    ContactSelection empty;
    if (problem.finger_count != 3) {
      empty.status = StageStatus::kInfeasible;
      empty.reason = "force_closure chooses three contacts; the problem has " +
                     std::to_string(problem.finger_count) + " fingers";
      return empty;
    }
    mechanics::EdgeSampling sampling = sampling_;
    if (respect_fingertip_) {
      const double dr_max = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
      sampling.corner_clearance_m =
          mechanics::contact_disc_half_width(problem.fingertip.radius_m, dr_max);
    }
    std::string why;
    const auto candidates =
        mechanics::sample_edge_candidates(problem.prism.polygon_O_m, sampling, &why);
    if (candidates.empty()) {
      empty.status = StageStatus::kInfeasible;
      empty.reason = "no candidate contacts: " + why;
      return empty;
    }
    TripleSearchResult result = search_triples(
        problem, context, candidates, all_triples(static_cast<int>(candidates.size())), options_);
    result.selection.score_name =
        context.score ? context.score_name : "psi_bound (Eq. 11 at dr_max, geometric)";
    return std::move(result.selection);
  }

 private:
  mechanics::EdgeSampling sampling_;
  bool respect_fingertip_;
  TripleSearchOptions options_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::ForceClosureSelector, graspkit::ContactSelector, "force_closure",
    "Contacts sampled on the cross-section's edges; force-closure triples ranked by the host's "
    "score, filtered by reachability"))
