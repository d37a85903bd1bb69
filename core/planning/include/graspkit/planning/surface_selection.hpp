#pragma once
// Contact selection on the surface of a spatial problem's solid (ContactSelector
// `surface_sampler`, docs/spatial.md "Contact selection on surfaces"):
//  1. candidate contacts sampled on the surface, area-weighted and seeded, each kept only where
//     the fingertip's contact disc (radius edge_margin) lies on one near-flat patch: the normals
//     of the triangles within edge_margin of the point spread by at most max_normal_spread about
//     their area-weighted mean, which becomes the contact normal (into the solid), and the
//     fingertip stays above the support plane;
//  2. every tuple of finger_count (2 or 3) samples through the cheap point-contact tests of
//     mechanics/spatial_closure.hpp (collinear, cone/plane, planar closure or antipodal) and the
//     weight bound (the most the cones can lift at f_max, when gravity is on);
//  3. the survivors, most promising first (cone margin and lift surplus), through the 6-D epsilon
//  (> 0: force closure, with
//     the soft fingertip's torsion when grasp.torsion is soft) and the host's score
//     (SelectionContext::score: stages.contacts.rank), at most max_scored of them;
//     Between 2 and 3, the span test: the tuple's fingertip centres must fit the hand (every
//     pairwise distance within hand_span, their smallest enclosing ball within hand_reach);
//  4. best score first, near duplicates dropped, reachability (when the host gives it), top_k.
//     The reachability checks go in score order, except that a tuple sharing samples with tuples
//     already found unreachable waits behind those that do not (a per-sample count of failed
//     checks, the least sum first); while none is reachable, further batches of max_scored
//     tuples are scored and checked (reach_batches). The kept candidates are reported best
//     score first.
// Each test counts what it drops (ContactSelection::dropped). Deterministic for a seed unless
// time_limit stops the scoring early.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "graspkit/interfaces.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

inline constexpr auto kSurfaceSelectionParams = std::to_array<ParamDecl>({
    {.name = "samples",
     .type = ParamType::kInt,
     .default_yaml = "150",
     .min = 3,
     .max = 2000,
     .doc = "candidate contacts sampled on the surface (the triples grow as its cube: 150 give "
            "5.5e5)"},
    {.name = "seed",
     .type = ParamType::kInt,
     .default_yaml = "1",
     .min = 0,
     .doc = "sampling seed"},
    {.name = "edge_margin",
     .type = ParamType::kDouble,
     .default_yaml = "-1",
     .unit = "m",
     .min = -1.0,
     .max = 1.0,
     .doc = "radius of the patch that must be near-flat around a contact; negative: the "
            "fingertip's contact disc at f_max, sqrt(dr_max (2 r - dr_max)) (8.4 mm for r = 12 mm, "
            "k_e = 4.2e5 N/m^2, f_max = 5 N)"},
    {.name = "max_normal_spread",
     .type = ParamType::kDouble,
     .default_yaml = "0.35",
     .unit = "rad",
     .min = 0.0,
     .max = 1.5708,
     .doc = "how far the normals within edge_margin of a contact may spread: the area-weighted "
            "mean of their unit normals must be at least cos(this) long (1 on a flat patch; "
            "cos 0.35 = 0.94 passes cylinders of radius >= 14 mm and spheres >= 17 mm at the "
            "default edge_margin, and fails a 90 deg edge under more than ~5 % of the disc)"},
    {.name = "min_spacing",
     .type = ParamType::kDouble,
     .default_yaml = "0.004",
     .unit = "m",
     .min = 0.0,
     .max = 1.0,
     .doc =
         "a sample closer than this to an earlier kept one is drawn again (spreads the samples)"},
    {.name = "support_plane",
     .type = ParamType::kBool,
     .default_yaml = "true",
     .doc = "the object stands on a table at z = 0 of O: no contact whose fingertip sphere "
            "(centre p - r n_hat) would reach below it"},
    {.name = "max_scored",
     .type = ParamType::kInt,
     .default_yaml = "200",
     .min = 1,
     .max = 1000000,
     .doc = "tuples past the cheap tests that get the 6-D epsilon test and the host's score, "
            "most promising first (each score is a force solve and an index)"},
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
    {.name = "hand_span",
     .type = ParamType::kDouble,
     .default_yaml = "-1",
     .unit = "m",
     .min = -1.0,
     .max = 10.0,
     .doc = "span test: the farthest two fingertip centres of the hand can be apart; a tuple "
            "whose fingertip targets lie farther apart is dropped before scoring. -1: the host's "
            "hand (the pipeline sets it from the fingers' reach spheres, max over finger pairs of "
            "|b_i - b_j| + R_i + R_j: 0.340 m for the reference hand); 0: no span test"},
    {.name = "hand_reach",
     .type = ParamType::kDouble,
     .default_yaml = "-1",
     .unit = "m",
     .min = -1.0,
     .max = 10.0,
     .doc = "span test: the radius of a ball about the fingers' base centroid c that holds every "
            "fingertip centre, max_i |b_i - c| + R_i; a tuple whose targets' smallest enclosing "
            "ball is larger is dropped. -1: the host's hand (0.176 m for the reference hand); 0: "
            "off"},
    {.name = "reach_batches",
     .type = ParamType::kInt,
     .default_yaml = "8",
     .min = 0,
     .max = 1000,
     .doc = "with the host's reachability check: while no checked tuple is reachable, score up "
            "to this many further batches of max_scored tuples (the next most promising) and "
            "check those (0: only the first max_scored)"},
    {.name = "reach_patience",
     .type = ParamType::kInt,
     .default_yaml = "16",
     .min = 0,
     .max = 1000000,
     .doc = "with the host's reachability check: once one candidate is reachable, stop looking "
            "for the rest of top_k after this many checks in a row fail (0: no limit)"},
    {.name = "reach_axis",
     .type = ParamType::kDouble,
     .default_yaml = "0.85",
     .min = 0.0,
     .max = 1.0,
     .doc = "with the host's reachability check: tuples whose contact normals lie near one axis "
            "are checked first, those where the largest eigenvalue of (1/k) sum n n^T is at "
            "least this (1: every normal along +-one axis, two fingers against one; 0.5: three "
            "normals 120 deg apart in a plane); 0: score order only"},
    {.name = "time_limit",
     .type = ParamType::kDouble,
     .default_yaml = "0",
     .unit = "s",
     .min = 0.0,
     .max = 1e6,
     .doc = "stop scoring after this long and keep the best so far (0: no limit)"},
});

struct SurfaceSelectionSettings {
  std::size_t samples = 150;
  std::uint64_t seed = 1;
  double edge_margin_m = -1.0;  // < 0: the contact disc radius at f_max
  double max_normal_spread_rad = 0.35;
  double min_spacing_m = 0.004;
  bool support_plane = true;
  std::size_t max_scored = 200;
  std::size_t top_k = 10;
  double min_separation_m = 0.005;
  double time_limit_s = 0.0;
  // Reachability (with the host's check): further scored batches while nothing is reachable, and
  // the failed checks in a row after the first reachable one that end the search (0: no limit).
  std::size_t reach_batches = 8;
  std::size_t reach_patience = 16;
  double reach_axis = 0.85;
  // The span test (<= 0: off); the pipeline fills both from the hand (hand_span_bounds).
  double hand_span_m = -1.0;
  double hand_reach_m = -1.0;
};
SurfaceSelectionSettings surface_selection_settings(const Params& params);

// The radius edge_margin stands for when negative: the contact disc of the fingertip pressed to
// f_max, sqrt(dr (2r - dr)) with dr = sqrt(f_max / k_e) (m).
double contact_disc_radius_at_f_max(const GraspProblem& problem);

// A candidate contact on the surface.
struct SurfaceCandidate {
  Eigen::Vector3d p_OC;
  Eigen::Vector3d n_hat;  // patch mean, into the solid
  int triangle = -1;
};

// The samples kept for a problem (step 1), and the drops of sampling by reason.
struct SurfaceSamples {
  std::vector<SurfaceCandidate> candidates;
  std::map<std::string, std::size_t> dropped;
  std::string error;  // non-empty: no surface (why)
};
SurfaceSamples sample_surface_candidates(const GraspProblem& problem,
                                         const SurfaceSelectionSettings& settings);

// The whole selection; `selector` names the plugin in reasons.
ContactSelection select_on_surface(const GraspProblem& problem, const SelectionContext& context,
                                   const SurfaceSelectionSettings& settings,
                                   const char* selector = "surface_sampler");

}  // namespace graspkit
