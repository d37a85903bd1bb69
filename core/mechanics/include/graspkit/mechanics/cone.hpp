#pragma once
// Homogeneous polyhedral cones in R^3, C = { x : H x >= 0 }, and their generators.
//
// The planner's solution region (paper Eqs. 7-8 and 14) is such a cone in Sigma_a, the coordinates
// a_e of the basis E. Its "polygon" is a cross-section and the polygon's vertices are the cone's
// extreme rays. Two independent enumerators are provided so that each can check the other:
// extreme_rays_exact (pairs of planes, allocation-free, used by the planner) and extreme_rays_cdd
// (cddlib's double-description method, allocating, for tests and cross-checks).
//
// Output convention, shared by both: the lineality space L = { x : H x = 0 } as an orthonormal
// basis (lines), and the extreme rays of C intersected with the orthogonal complement of L, as unit
// vectors (rays). So a pointed cone (L = {0}) gives its extreme rays; C = {0} gives no ray and no
// line; a cone containing a line gives its lines plus the rays of its pointed part.
//
// Numerical conventions of the exact enumerator (rows are normalised first, so all are relative):
// - only an exactly zero row is a zero row (0 >= 0, ignored). Every other row counts, whatever its
//   scale, so that positive scaling of rows cannot change the result. A caller that builds rows by
//   cancellation must zero the ones that are noise itself, because only it knows their scale (the
//   planner does: see build_solution_cone);
// - two unit rows whose cross product is below 1e-10 are parallel (they meet in no line);
// - a candidate ray x (unit) is feasible when every unit row h has h.x >= -(1e-12 + 8 eps / s),
//   s the norm of the cross product that produced x (the candidate's rounding error scales as 1/s);
// - rays closer than max(1e-9, 16 eps / s) are one ray.
// Positive scaling and reordering of rows therefore give the same rays (up to rounding and order).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace graspkit::mechanics {

inline constexpr int kMaxConeRows = 16;  // the planner uses at most 13 (Eqs. 7-8 and 14)
// A pointed 3-D cone has at most as many extreme rays as rows (each ray lies on >= 2 of the
// <= m facets, each facet holds exactly 2 rays); +2 for the rows that cut out the pointed part.
inline constexpr int kMaxConeRays = kMaxConeRows + 2;

// Fixed-capacity H-representation with a label per row. Labels are views: pass string literals or
// other storage that outlives the cone.
class HomogeneousCone3 {
 public:
  // False (and no change) when the cone is already full.
  bool add_row(const Eigen::Vector3d& h, std::string_view label = {}) noexcept;
  void clear() noexcept { size_ = 0; }

  [[nodiscard]] int size() const noexcept { return size_; }
  [[nodiscard]] const Eigen::Vector3d& row(int k) const noexcept { return rows_[k]; }
  [[nodiscard]] std::string_view label(int k) const noexcept { return labels_[k]; }
  [[nodiscard]] std::span<const Eigen::Vector3d> rows() const noexcept {
    return {rows_.data(), static_cast<std::size_t>(size_)};
  }

 private:
  std::array<Eigen::Vector3d, kMaxConeRows> rows_{};
  std::array<std::string_view, kMaxConeRows> labels_{};
  int size_ = 0;
};

enum class ConeShape : std::uint8_t {
  kZero,          // C = {0}: the region is empty in the paper's sense
  kPointed,       // C != {0} has no line: ray_count >= 1 extreme rays
  kContainsLine,  // not pointed: line_count >= 1, rays are those of the pointed part
  kInvalid,       // more than kMaxConeRows rows, a non-finite entry, or more rays than fit
};

struct ConeGenerators {
  ConeShape shape = ConeShape::kInvalid;
  int rank = 0;  // rank of H = 3 - line_count
  int ray_count = 0;
  std::array<Eigen::Vector3d, kMaxConeRays> rays{};  // unit
  int line_count = 0;
  std::array<Eigen::Vector3d, 3> lines{};  // orthonormal basis of the lineality space

  [[nodiscard]] std::span<const Eigen::Vector3d> ray_span() const noexcept {
    return {rays.data(), static_cast<std::size_t>(ray_count)};
  }
  [[nodiscard]] std::span<const Eigen::Vector3d> line_span() const noexcept {
    return {lines.data(), static_cast<std::size_t>(line_count)};
  }
};

// Exact-arithmetic-style enumeration by pairs of planes (see the conventions above). No heap use.
[[nodiscard]] ConeGenerators extreme_rays_exact(std::span<const Eigen::Vector3d> rows) noexcept;
[[nodiscard]] inline ConeGenerators extreme_rays_exact(const HomogeneousCone3& cone) noexcept {
  return extreme_rays_exact(cone.rows());
}

// cddlib (dd_ API, floating-point arithmetic, its own tolerance dd_almostzero = 1e-7). Rays are
// projected onto the complement of the lineality space and normalised, to match the convention.
// Allocates; returns kInvalid if cddlib reports an error.
[[nodiscard]] ConeGenerators extreme_rays_cdd(std::span<const Eigen::Vector3d> rows);
[[nodiscard]] inline ConeGenerators extreme_rays_cdd(const HomogeneousCone3& cone) {
  return extreme_rays_cdd(cone.rows());
}

}  // namespace graspkit::mechanics
