// Extreme rays of {x in R^3 : H x >= 0} by pairs of planes: in 3-D every extreme ray of a pointed
// cone lies on two independent facet planes, so it is +-(h_i x h_j) for some pair, and a feasible
// candidate on two independent planes is always extreme. Cost: m(m-1)/2 candidates times m checks.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "graspkit/mechanics/cone.hpp"

namespace graspkit::mechanics {

bool HomogeneousCone3::add_row(const Eigen::Vector3d& h, std::string_view label) noexcept {
  if (size_ >= kMaxConeRows) return false;
  rows_[size_] = h;
  labels_[size_] = label;
  ++size_;
  return true;
}

namespace {

constexpr double kParallel = 1e-10;
constexpr double kFeasAbs = 1e-12;
constexpr double kDedupe = 1e-9;
constexpr double kEps = std::numeric_limits<double>::epsilon();

struct UnitRows {
  std::array<Eigen::Vector3d, kMaxConeRows + 2> u;
  int m = 0;
};

// Appends x unless an equal ray (within tol) is already there. False when out of room.
bool add_unique(ConeGenerators& g, const Eigen::Vector3d& x, double tol) noexcept {
  for (int k = 0; k < g.ray_count; ++k) {
    if ((g.rays[k] - x).squaredNorm() <= tol * tol) return true;
  }
  if (g.ray_count >= kMaxConeRays) return false;
  g.rays[g.ray_count++] = x;
  return true;
}

// Rays of a cone whose rows have rank 3 (so it is pointed). False on overflow.
bool enumerate_pointed(const UnitRows& rows, ConeGenerators& g) noexcept {
  const int m = rows.m;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      const Eigen::Vector3d c = rows.u[i].cross(rows.u[j]);
      const double s = c.norm();
      if (s < kParallel) continue;
      const Eigen::Vector3d x = c / s;
      const double tol = kFeasAbs + 8.0 * kEps / s;
      bool plus_ok = true;
      bool minus_ok = true;
      for (int k = 0; k < m && (plus_ok || minus_ok); ++k) {
        const double d = rows.u[k].dot(x);
        plus_ok = plus_ok && d >= -tol;
        minus_ok = minus_ok && d <= tol;
      }
      const double dedupe = std::max(kDedupe, 16.0 * kEps / s);
      if (plus_ok && !add_unique(g, x, dedupe)) return false;
      if (minus_ok && !add_unique(g, -x, dedupe)) return false;
    }
  }
  return true;
}

// Any unit vector orthogonal to unit a.
Eigen::Vector3d orthogonal_to(const Eigen::Vector3d& a) noexcept {
  const Eigen::Vector3d e =
      std::abs(a.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(e).normalized();
}

}  // namespace

ConeGenerators extreme_rays_exact(std::span<const Eigen::Vector3d> rows) noexcept {
  ConeGenerators g;
  if (rows.size() > static_cast<std::size_t>(kMaxConeRows)) return g;  // kInvalid

  UnitRows unit;
  for (const auto& h : rows) {
    if (!h.allFinite()) return g;
    // Dividing by the largest entry first keeps the norm free of overflow and underflow, so any
    // positive scale of a row gives the same unit row; only an exactly zero row is dropped.
    const double big = h.cwiseAbs().maxCoeff();
    if (big == 0.0) continue;
    const Eigen::Vector3d scaled = h / big;
    unit.u[unit.m++] = scaled / scaled.norm();
  }
  if (unit.m == 0) {  // 0 >= 0 everywhere: C = R^3
    g.shape = ConeShape::kContainsLine;
    g.rank = 0;
    g.line_count = 3;
    g.lines = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    return g;
  }

  // Rank of H by greedy pivoting on unit rows: a, then the row farthest from a's line, then the row
  // farthest from their plane.
  const Eigen::Vector3d a = unit.u[0];
  int jb = -1;
  double best = 0.0;
  for (int j = 1; j < unit.m; ++j) {
    const double s = a.cross(unit.u[j]).norm();
    if (s > best) {
      best = s;
      jb = j;
    }
  }
  if (best < kParallel) {
    // Rank 1: every row is +-a. L is the plane orthogonal to a; the pointed part is the ray a if
    // no row is -a, else {0} (C is then the plane itself).
    g.shape = ConeShape::kContainsLine;
    g.rank = 1;
    g.line_count = 2;
    g.lines[0] = orthogonal_to(a);
    g.lines[1] = a.cross(g.lines[0]);
    bool any_negative = false;
    for (int k = 0; k < unit.m; ++k) any_negative = any_negative || unit.u[k].dot(a) < 0.0;
    if (!any_negative) g.rays[g.ray_count++] = a;
    return g;
  }
  const Eigen::Vector3d normal = a.cross(unit.u[jb]).normalized();
  double off_plane = 0.0;
  for (int k = 1; k < unit.m; ++k) off_plane = std::max(off_plane, std::abs(unit.u[k].dot(normal)));

  if (off_plane < kParallel) {
    // Rank 2: L is the line along `normal`; cut it out with normal.x >= 0 and -normal.x >= 0 so
    // that the remaining system has rank 3 and describes C intersected with L's complement.
    g.shape = ConeShape::kContainsLine;
    g.rank = 2;
    g.line_count = 1;
    g.lines[0] = normal;
    unit.u[unit.m++] = normal;
    unit.u[unit.m++] = -normal;
    if (!enumerate_pointed(unit, g)) g.shape = ConeShape::kInvalid;
    return g;
  }

  g.rank = 3;
  if (!enumerate_pointed(unit, g)) return g;  // kInvalid: more rays than a cone can have
  g.shape = g.ray_count == 0 ? ConeShape::kZero : ConeShape::kPointed;
  return g;
}

}  // namespace graspkit::mechanics
