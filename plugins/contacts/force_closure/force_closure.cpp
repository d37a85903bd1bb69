// ContactSelector `force_closure`: candidate contacts sampled along the cross-section's edges,
// every triple tested for frictional force closure, the survivors scored by the host's ranking
// (stages.contacts.rank) and filtered by reachability; the best K are returned (docs/contacts.md).
#include <string>

#include "graspkit/planning/triple_selection.hpp"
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
      : settings_(triple_selection_settings(params)) {
    settings_.options.distinct_edges = params.get_bool("distinct_edges");
    settings_.options.max_triples = static_cast<std::size_t>(params.get_int("max_triples"));
    settings_.options.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  }

  ContactSelection select(const GraspProblem& problem, const SelectionContext& context) override {
    SampledCandidates sampled = sample_candidates("force_closure", problem, settings_);
    if (sampled.failed) return std::move(*sampled.failed);
    const auto& candidates = sampled.candidates;
    TripleSearchResult result =
        search_triples(problem, context, candidates,
                       all_triples(static_cast<int>(candidates.size())), settings_.options);
    result.selection.score_name =
        context.score ? context.score_name : "psi_bound (Eq. 11 at dr_max, geometric)";
    return std::move(result.selection);
  }

 private:
  TripleSelectionSettings settings_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::ForceClosureSelector, graspkit::ContactSelector, "force_closure",
    "Contacts sampled on the cross-section's edges; force-closure triples ranked by the host's "
    "score, filtered by reachability"))
