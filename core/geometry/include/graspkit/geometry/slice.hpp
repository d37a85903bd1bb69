#pragma once
// Horizontal cross-sections of a mesh and the 2-D polygon tools the planar planners need.
//
// Coordinates are (x, y) of the object frame O in metres; the cutting plane is z = z_m of O.
// Polygons are vectors of vertices without a repeated closing vertex.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {

struct Contour {
  std::vector<Eigen::Vector2d> points_m;  // closed (last connects to first), no repeat
  bool is_hole = false;                   // inside an odd number of the other contours of the slice
  double area_m2 = 0.0;  // signed shoelace area: > 0 (counter-clockwise) outer, < 0 hole
  int depth = 0;         // number of other contours containing it
};

struct SliceResult {
  double z_m = 0.0;
  // Outer contours counter-clockwise, holes clockwise, whatever the mesh's orientation (the
  // classification is by nesting, not by the triangles' winding).
  std::vector<Contour> contours;
  // Chains that did not close (the plane crosses a boundary or non-manifold edge). Kept for
  // diagnosis, not in `contours`.
  std::vector<std::vector<Eigen::Vector2d>> open_chains;
  int largest_outer = -1;  // index into contours of the outer contour of largest area, or -1
  int contour_count = 0;   // closed contours (outer + holes)
  int hole_count = 0;
  int open_chain_count = 0;
  // Closed chains that collapsed to fewer than 3 distinct points or zero area (the plane only
  // touches a vertex or an edge, e.g. a tilted cube cut at its top vertex): dropped.
  int degenerate_contours = 0;
  int crossed_triangles = 0;  // triangles that produced a segment

  [[nodiscard]] const Contour* largest_outer_contour() const noexcept {
    return largest_outer >= 0 ? &contours[static_cast<std::size_t>(largest_outer)] : nullptr;
  }
};

// Intersects the mesh with the plane z = z_m and chains the segments into contours.
//
// Vertices exactly on the plane: symbolic perturbation. A vertex with z >= z_m counts as above
// the plane, so the result is the limit of the slices at z_m - eps as eps -> 0+. Each triangle
// that has vertices on both sides then gives exactly one segment between two of its edges, and
// the segments are chained through the mesh's edges (topologically, by edge index, never by
// comparing coordinates), so contours close whenever the mesh is closed and manifold along the
// cut. Consequences: slicing a prism at z = height gives its top polygon; at z = 0 (its base) or
// anywhere at or below the lowest vertex, an empty result; a cut through a single top vertex
// (tilted cube at its highest vertex) collapses to a point and is counted in
// degenerate_contours. Consecutive coincident points (the plane through a vertex) are merged.
//
// Triangles with repeated indices are skipped (they add no area; the mug scan has some). Cost:
// O(V + T) for the classification plus O(k log k) in the k crossed triangles, no allocation per
// triangle: ~0.1 ms for a 16k-triangle YCB scan, ~0.6 ms for a 10k-triangle cylinder cut through
// all of its 5000 side triangles (RelWithDebInfo, one core).
[[nodiscard]] SliceResult slice_mesh(const TriangleMesh& mesh, double z_m);

// Signed shoelace area: > 0 for counter-clockwise.
[[nodiscard]] double polygon_area(std::span<const Eigen::Vector2d> polygon);

// Winding-number test; points on the boundary may go either way.
[[nodiscard]] bool point_in_polygon(const Eigen::Vector2d& p,
                                    std::span<const Eigen::Vector2d> polygon);

// Convex hull by Andrew's monotone chain: counter-clockwise, starting at the lowest-x (then
// lowest-y) point, without collinear points or duplicates. Fewer than 3 distinct points give the
// distinct points (0, 1 or 2), sorted.
[[nodiscard]] std::vector<Eigen::Vector2d> convex_hull(std::span<const Eigen::Vector2d> points);

// Simplifies a closed polygon with Douglas-Peucker (closed form: anchored at the lowest-x point
// and the point farthest from it, both strict corners of the hull, so neither can be a collinear
// vertex). It removes collinear vertices and vertices closer than tolerance_m to a kept one: every
// removed vertex lies within tolerance_m of the output segment that replaced it. Keeps order and
// orientation. The result is a subsequence of the input, so a convex input stays convex. A
// polygon thinner than the tolerance may come back with fewer than 3 vertices.
[[nodiscard]] std::vector<Eigen::Vector2d> simplify_polygon(
    std::span<const Eigen::Vector2d> polygon, double tolerance_m);

// The cross-section the planar planners use: the convex hull of the largest outer contour,
// simplified with tolerance_m (counter-clockwise, each hull vertex within tolerance_m of it).
// Empty when the slice has no outer contour.
//
// Why convex: the planners (pinv_polygon and the paper's Sec. 4-6) take one convex polygon whose
// edges carry the contact normals. A hemispherical fingertip of radius 12 mm cannot enter the
// sub-millimetre dents of a scan, and a scan contour has thousands of tiny edges whose normals
// are noise; the hull is what a fingertip pressing from outside touches, its edge normals are
// stable, and simplifying a convex polygon by dropping vertices keeps it convex. Concave objects
// (a mug's handle gap, a banana's inner curve) lose their concavities here by design; use the
// full contours when that matters. Other outer contours (the mug's handle) are ignored.
[[nodiscard]] std::vector<Eigen::Vector2d> planar_outline(const SliceResult& slice,
                                                          double tolerance_m);

}  // namespace graspkit::geometry
