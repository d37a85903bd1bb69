#pragma once
// The 6-D L1 epsilon without the whole hull: the expanding-polytope method (the EPA of GJK's
// penetration depth, as Zheng and Qian use it for Q1). epsilon = min over the hull's facets of
// the origin's distance; an inner polytope P_in of the hull, containing the origin, gives the
// lower bound min over its facets, and its nearest facet F (normal u, distance b) is a hull facet
// exactly when the wrenches' support h(u) = max_k w_k . u equals b; otherwise the supporting
// wrench is added to P_in (beneath-beyond: visible facets out, a cone of new facets from the
// horizon in) and the nearest facet is looked at again. Only facets nearer than epsilon are ever
// expanded, a few dozen of a full hull's hundreds.
//
// P_in starts as a small simplex about the origin (r e_0 .. r e_5 and -r (1, .., 1), r =
// kSeedRadius). The seed need not lie inside the hull: every seed vertex is within r sqrt(6) of
// the origin, so any nearest facet found farther than that is bounded by hull points alone (the
// ball it bounds cannot reach past a hull facet nearer than the seed), and any distance or
// support at or below kZeroBelow >= r sqrt(6) bounds epsilon by it: reported as 0 (no force
// closure, or none that matters: wrench entries are O(1)).
#include <Eigen/Core>

namespace graspkit::mechanics::detail {

inline constexpr double kSeedRadius = 1e-7;
inline constexpr double kZeroBelow = 1e-6;
static_assert(kZeroBelow >= 2.45 * kSeedRadius);

struct ExpandingResult {
  bool ok = false;  // false: a numerical degeneracy (a flat new facet, a broken horizon): the
                    // caller falls back to the full hull
  double epsilon = 0.0;
  int facets_created = 0;
  int wrenches_added = 0;
  const char* failure = "";  // why ok is false
};

[[nodiscard]] ExpandingResult epsilon_by_expansion(
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& W);

}  // namespace graspkit::mechanics::detail
