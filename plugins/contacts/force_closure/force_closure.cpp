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

class ForceClosureSelector final : public ContactSelector {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "spacing",
       .type = ParamType::kDouble,
       .default_yaml = "0.002",
       .unit = "m",
       .min = 1e-4,
       .max = 1.0,
       .doc = "distance between candidate contacts along an edge"},
      {.name = "edge_margin",
       .type = ParamType::kDouble,
       .default_yaml = "0.001",
       .unit = "m",
       .min = 0.0,
       .max = 1.0,
       .doc = "distance kept from both ends of every edge"},
      {.name = "corner_angle",
       .type = ParamType::kDouble,
       .default_yaml = "0.35",
       .unit = "rad",
       .min = 0.0,
       .max = 3.2,
       .doc = "a vertex where the outline turns by more than this is a corner: the fingertip's "
              "contact disc must stay clear of it"},
      {.name = "respect_fingertip",
       .type = ParamType::kBool,
       .default_yaml = "true",
       .doc = "keep the contact disc half-width sqrt(dr_max (2 r - dr_max)) from corners"},
      {.name = "top_k",
       .type = ParamType::kInt,
       .default_yaml = "10",
       .min = 1,
       .max = 100000,
       .doc = "candidates returned, best first"},
      {.name = "min_separation",
       .type = ParamType::kDouble,
       .default_yaml = "0.005",
       .unit = "m",
       .min = 0.0,
       .max = 1.0,
       .doc = "drop a candidate whose every contact is this close to a better kept one (0: off)"},
      {.name = "assignments_tried",
       .type = ParamType::kInt,
       .default_yaml = "2",
       .min = 1,
       .max = 6,
       .doc = "finger orders tried for reachability, best angular match first"},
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
