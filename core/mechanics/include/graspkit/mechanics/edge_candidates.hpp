#pragma once
// Candidate contacts along the edges of a convex cross-section (counter-clockwise, object frame).
//
// Each edge is sampled at `spacing_m` (the samples centred in the usable part of the edge),
// keeping `edge_margin_m` from both ends. At a sharp corner (the boundary turns by more than
// `corner_angle_rad` there) the fingertip's flattened contact disc must also stay on the face:
// a soft hemisphere of radius r pressed dr deep touches a disc of half-width
// a = sqrt(dr (2 r - dr)) (dr = sqrt(f_max / k_e) at the largest force), so a further `a` is kept
// from that end. Ends where the outline only bends slightly (a polygonal approximation of a
// curved surface, e.g. a sliced cylinder) get the edge margin only.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace graspkit::mechanics {

struct EdgeCandidate {
  Eigen::Vector2d p_OC = Eigen::Vector2d::Zero();    // m, object frame
  Eigen::Vector2d n_hat = Eigen::Vector2d::UnitX();  // unit, into the object
  int edge = 0;                                      // 0-based: from vertex edge to edge + 1
  double s_m = 0.0;                                  // distance from the edge's first vertex
  double edge_length_m = 0.0;
  // Distance to the nearer end of the edge, m.
  [[nodiscard]] double end_clearance() const noexcept {
    return s_m < edge_length_m - s_m ? s_m : edge_length_m - s_m;
  }
};

struct EdgeSampling {
  double spacing_m = 0.002;
  double edge_margin_m = 0.001;
  double corner_angle_rad = 0.35;   // ~20 deg
  double corner_clearance_m = 0.0;  // a, see above (contact_disc_half_width)
  // The sampling budget: more candidates than this fails before anything is allocated (a
  // polygon written in mm as if in m would otherwise ask for billions). 0: no limit.
  std::size_t max_candidates = 0;
};

// a = sqrt(dr (2 r - dr)); 0 for dr <= 0, r for dr >= r.
[[nodiscard]] double contact_disc_half_width(double radius_m, double depth_m) noexcept;

// Fails (empty, with *reason) when the polygon has fewer than 3 vertices, is not
// counter-clockwise, the spacing is not positive, or the samples would exceed max_candidates.
[[nodiscard]] std::vector<EdgeCandidate> sample_edge_candidates(
    std::span<const Eigen::Vector2d> polygon_O, const EdgeSampling& sampling, std::string* reason);

}  // namespace graspkit::mechanics
