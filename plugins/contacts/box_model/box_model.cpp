// ContactSelector `box_model`: Harada-style selection on the minimum-area bounding rectangle of
// the cross-section. Candidates are sampled on the real edges (as force_closure does) and each is
// assigned to the rectangle face whose inward normal it matches; only triples that fit the face
// patterns are considered, then the same force-closure test, ranking and reachability filter
// (docs/contacts.md: what is and is not from Harada et al. [5]).
#include <string>

#include "graspkit/planning/triple_selection.hpp"
#include "graspkit/mechanics/box_model.hpp"
#include "graspkit/mechanics/edge_candidates.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

// Before the shared parameters: which triples fit the box.
constexpr ParamDecl kBoxModelParams[] = {
    {.name = "patterns",
     .type = ParamType::kString,
     .default_yaml = "both",
     .choices = "both|one_versus_two|opposing_plus_side",
     .doc = "face patterns: one_versus_two = one contact on a face and two on the opposite "
            "one; opposing_plus_side = one on each of two opposite faces and one between"},
    {.name = "normal_tolerance",
     .type = ParamType::kDouble,
     .default_yaml = "0.35",
     .unit = "rad",
     .min = 0.0,
     .max = 0.785,
     .doc = "a candidate is on a box face when its normal is within this of the face's"},
};

class BoxModelSelector final : public ContactSelector {
 public:
  static constexpr auto kParams =
      concat_params(kBoxModelParams, with_doc(kTripleSelectionParams, "corner_angle",
                                              "turning angle above which a vertex is a corner"));

  explicit BoxModelSelector(const Params& params)
      : settings_(triple_selection_settings(params)),
        normal_tolerance_(params.get_double("normal_tolerance")) {
    const std::string patterns = params.get_string("patterns");
    one_versus_two_ = patterns != "opposing_plus_side";
    opposing_plus_side_ = patterns != "one_versus_two";
    settings_.options.distinct_edges = false;  // one_versus_two puts two contacts on a face
  }

  ContactSelection select(const GraspProblem& problem, const SelectionContext& context) override {
    SampledCandidates sampled = sample_candidates("box_model", problem, settings_);
    if (sampled.failed) return std::move(*sampled.failed);
    const auto& candidates = sampled.candidates;
    const auto& polygon = problem.prism.polygon_O_m;
    const mechanics::BoundingRectangle box = mechanics::min_area_rectangle(polygon);
    std::vector<int> face(candidates.size());
    std::size_t off_box = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      face[i] = mechanics::box_face_of(box, candidates[i].n_hat, normal_tolerance_);
      off_box += face[i] < 0;
    }
    const auto pattern_triples =
        mechanics::box_pattern_triples(face, one_versus_two_, opposing_plus_side_);
    std::vector<std::array<int, 3>> triples;
    for (const auto& t : pattern_triples) triples.push_back(t.candidate);
    TripleSearchResult result =
        search_triples(problem, context, candidates, triples, settings_.options);
    ContactSelection& sel = result.selection;
    if (off_box > 0) sel.dropped["candidate contacts on no box face"] = off_box;
    sel.score_name = context.score ? context.score_name : "psi_bound (Eq. 11 at dr_max, geometric)";
    static constexpr const char* kFace[] = {"+u", "+v", "-u", "-v"};
    for (std::size_t k = 0; k < sel.candidates.size(); ++k) {
      ContactSet& set = sel.candidates[k];
      for (int f = 0; f < 3; ++f) {
        set.labels[f] += std::string(" (box face ") + kFace[face[result.chosen[k][f]]] + ")";
      }
      set.scores["box_u_m"] = 2.0 * box.half_u_m;
      set.scores["box_v_m"] = 2.0 * box.half_v_m;
    }
    if (sel.candidates.empty() && triples.empty()) {
      sel.reason = "no triple of candidates fits the box patterns (" + std::to_string(off_box) +
                   " of " + std::to_string(candidates.size()) + " candidates on no box face)";
    }
    return std::move(result.selection);
  }

 private:
  TripleSelectionSettings settings_;
  double normal_tolerance_;
  bool one_versus_two_ = true;
  bool opposing_plus_side_ = true;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::BoxModelSelector, graspkit::ContactSelector, "box_model",
    "Harada-style: contacts on opposing faces of the minimum-area bounding rectangle, ranked and "
    "filtered like force_closure"))
