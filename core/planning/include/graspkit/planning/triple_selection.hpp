#pragma once
// The search shared by the triple-based ContactSelectors (force_closure, box_model): given
// candidate contacts and the triples to consider, keep the force-closure ones, assign fingers,
// score them with the host's ranking (SelectionContext::score), then walk them best first
// through the reachability filter until K are kept. Cheap tests run first: force closure
// (~0.1 us) on every triple, the score on the survivors, IK only on the best until K are kept.
//
// Ties: scores within 1e-9 (relative) of each other are ordered by the triple's smallest
// distance from a contact to the end of its edge, larger first (the paper's Psi often ties
// exactly: it depends on the limiting finger's edge only, not on where along it), then by the
// candidates' indices, so the order is deterministic.
//
// Dropped counts (ContactSelection::dropped) per reason: "not force closure", "score: <why>",
// "unreachable: <why>", "near duplicate of a better candidate", "below the top K" (scored,
// never needed), "not sampled (max_triples)", "two contacts on one edge". Reasons lose their
// parenthesised parts and the details after their first ": " (after the second for scores,
// which begin with the plugin's name) so that candidates failing alike count together.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "graspkit/interfaces.hpp"
#include "graspkit/mechanics/edge_candidates.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

// The parameters every triple-based selector declares, in this order (the candidate sampling
// of mechanics::EdgeSampling, the fingertip's corner clearance, and TripleSearchOptions' top_k,
// min_separation and assignments_tried); each selector's kParams extends this table with
// concat_params (graspkit/params.hpp).
inline constexpr auto kTripleSelectionParams = std::to_array<ParamDecl>({
    {.name = "spacing",
     .type = ParamType::kDouble,
     .default_yaml = "0.002",
     .unit = "m",
     .min = 1e-4,
     .max = 1.0,
     .doc = "distance between candidate contacts along an edge"},
    {.name = "max_candidates",
     .type = ParamType::kInt,
     .default_yaml = "400",
     .min = 3,
     .max = 2000,
     .doc = "sampling budget: more candidate contacts than this is an error, not a search "
            "(the triples grow as its cube: 400 give 1.1e7)"},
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
});

struct TripleSearchOptions {
  std::size_t top_k = 10;
  // A candidate whose every contact is within this of the same finger's contact in a better
  // kept candidate is a near duplicate (0: keep all). Keeps the top K from being one grasp
  // shifted by one sample spacing.
  double min_separation_m = 0.0;
  int assignments_tried = 2;  // finger orders tried (best angular match first) before unreachable
  // Skip triples with two contacts on one edge ("two contacts on one edge"): the paper's grasp
  // has one finger per face, and the paper's planner cannot distribute forces there (two
  // contacts on one straight edge make the tangent lines concurrent: E of Eq. 5 is singular).
  bool distinct_edges = true;
  std::size_t max_triples = 0;  // 0: all; else a seeded random subset of this size
  std::uint64_t seed = 1;
};

struct TripleSearchResult {
  ContactSelection selection;
  std::vector<std::array<int, 3>> chosen;  // per kept candidate: candidate index per finger
};

// Every unordered triple of 0..count-1 (i < j < k).
std::vector<std::array<int, 3>> all_triples(int count);

// The contacts' own geometric score when the host gives none: the paper's Psi (Eq. 11) with
// every finger at the largest depth dr_max = sqrt(f_max / k_e), an upper bound of Psi for any
// forces, in m rad.
double geometric_psi_bound(const GraspProblem& problem,
                           const std::array<const mechanics::EdgeCandidate*, 3>& contacts);

TripleSearchResult search_triples(const GraspProblem& problem, const SelectionContext& context,
                                  std::span<const mechanics::EdgeCandidate> candidates,
                                  std::vector<std::array<int, 3>> triples,
                                  const TripleSearchOptions& options);

// What the shared parameters (kTripleSelectionParams) say: the candidate sampling, whether the
// fingertip's corner clearance applies, and the search options they cover (a selector sets the
// rest of TripleSearchOptions itself).
struct TripleSelectionSettings {
  mechanics::EdgeSampling sampling;
  bool respect_fingertip = true;
  TripleSearchOptions options;
};
TripleSelectionSettings triple_selection_settings(const Params& params);

// The candidate contacts on the problem's cross-section, or in `failed` the infeasible selection
// that says why there are none (not three fingers, nothing sampled); `selector` names the plugin
// in that reason.
struct SampledCandidates {
  std::vector<mechanics::EdgeCandidate> candidates;
  std::optional<ContactSelection> failed;
};
SampledCandidates sample_candidates(const char* selector, const GraspProblem& problem,
                                    const TripleSelectionSettings& settings);

// "edge 2 at 13.0 mm": 1-based edge (from vertex k to k + 1) and the distance from its start.
std::string candidate_label(const mechanics::EdgeCandidate& c);

}  // namespace graspkit
