#pragma once
// The box model of Harada et al. [5] for a planar cross-section: the minimum-area bounding
// rectangle, the rectangle face each candidate contact belongs to, and the contact triples of
// the face patterns (docs/contacts.md says which parts are from [5] and which are graspkit's).
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "graspkit/mechanics/edge_candidates.hpp"

namespace graspkit::mechanics {

// Faces 0..3 are the sides at +u, +v, -u, -v; face k's inward normal is -(u, v, -u, -v)[k].
struct BoundingRectangle {
  Eigen::Vector2d centre_O = Eigen::Vector2d::Zero();
  Eigen::Vector2d u_hat = Eigen::Vector2d::UnitX();  // along the first side; v_hat = u_hat + 90 deg
  double half_u_m = 0.0;
  double half_v_m = 0.0;
  [[nodiscard]] double area() const noexcept { return 4.0 * half_u_m * half_v_m; }
  [[nodiscard]] Eigen::Vector2d inward_normal(int face) const noexcept;
};

// One side of the minimum-area rectangle lies along an edge of the convex polygon (Freeman and
// Shapira 1975), so every edge direction is tried: O(n^2), n is small. Empty polygon: zero box.
[[nodiscard]] BoundingRectangle min_area_rectangle(
    std::span<const Eigen::Vector2d> polygon_O) noexcept;

// The face whose inward normal is within normal_tolerance_rad of the candidate's normal, or -1.
[[nodiscard]] int box_face_of(const BoundingRectangle& box, const Eigen::Vector2d& n_hat,
                              double normal_tolerance_rad) noexcept;

enum class BoxPattern : int {
  kOneVersusTwo = 0,  // one contact on a face, two on the opposite face
  kOpposingPlusSide,  // one on each of two opposite faces, one on a face between them
};

struct BoxTriple {
  std::array<int, 3> candidate{};  // indices into the candidate list, increasing
  BoxPattern pattern = BoxPattern::kOneVersusTwo;
};

// Every triple of candidates (faces given per candidate, -1 = on no face) that fits one of the
// patterns, each unordered triple once.
[[nodiscard]] std::vector<BoxTriple> box_pattern_triples(std::span<const int> face_of_candidate,
                                                         bool one_versus_two,
                                                         bool opposing_plus_side);

}  // namespace graspkit::mechanics
