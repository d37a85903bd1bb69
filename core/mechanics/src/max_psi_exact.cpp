#include "graspkit/mechanics/max_psi_exact.hpp"

#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <cstdio>

#include "graspkit/mechanics/cone_diagnosis.hpp"

namespace graspkit::mechanics {
namespace {

// A convex polygon with a fixed capacity: the square start plus one vertex per clip at most.
struct Polygon {
  static constexpr int kCapacity = 24;
  std::array<Eigen::Vector2d, kCapacity> v;
  int size = 0;
};

// Keeps the part of `poly` where a.p + c >= 0 (Sutherland-Hodgman for one half-plane).
Polygon clip(const Polygon& poly, const Eigen::Vector2d& a, double c) noexcept {
  Polygon out;
  for (int k = 0; k < poly.size; ++k) {
    const Eigen::Vector2d& p = poly.v[k];
    const Eigen::Vector2d& q = poly.v[(k + 1) % poly.size];
    const double dp = a.dot(p) + c;
    const double dq = a.dot(q) + c;
    if (dp >= 0.0 && out.size < Polygon::kCapacity) out.v[out.size++] = p;
    if ((dp >= 0.0) != (dq >= 0.0) && out.size < Polygon::kCapacity) {
      out.v[out.size++] = p + (q - p) * (dp / (dp - dq));
    }
  }
  return out;
}

// The plane n_j(x) = f_max of the null-space coordinates, parametrised as x = origin + B (u, v).
struct Slice {
  bool usable = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
  Polygon q;  // the s-independent part: friction cones and n_i <= f_max

  // The half-plane of h.x + d >= 0 in (u, v), clipped into `poly`.
  Polygon cut(const Polygon& poly, const Eigen::Vector3d& h, double d) const noexcept {
    return clip(poly, B.transpose() * h, h.dot(origin) + d);
  }
  Eigen::Vector3d point(const Eigen::Vector2d& uv) const noexcept { return origin + B * uv; }
};

Eigen::Vector3d normal_row(const MaxPsiProblem& p, int i) {
  return p.Z.row(normal_slot(i)).transpose();
}
Eigen::Vector3d tangent_row(const MaxPsiProblem& p, int i) {
  return p.Z.row(tangent_slot(i)).transpose();
}

Slice make_slice(const MaxPsiProblem& p, int j) {
  Slice s;
  const Eigen::Vector3d zn = normal_row(p, j);
  const double norm = zn.norm();
  // n_j vanishes on every balanced force set: this finger cannot press at all.
  if (!(norm > 1e-12)) return s;
  s.origin = (p.f_max / (norm * norm)) * zn;
  const Eigen::Vector3d w = zn / norm;
  const Eigen::Vector3d helper =
      std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  s.B.col(0) = w.cross(helper).normalized();
  s.B.col(1) = w.cross(s.B.col(0));
  // |x| = |f| <= sqrt(3 (1 + mu^2)) f_max on the feasible set (Z is orthonormal): a square of
  // twice that half-width around the plane's origin contains every feasible point.
  const double half = 2.0 * std::sqrt(3.0 * (1.0 + p.mu * p.mu)) * p.f_max + 1.0;
  s.q.size = 4;
  s.q.v[0] = Eigen::Vector2d(-half, -half);
  s.q.v[1] = Eigen::Vector2d(half, -half);
  s.q.v[2] = Eigen::Vector2d(half, half);
  s.q.v[3] = Eigen::Vector2d(-half, half);
  for (int i = 0; i < kContactCount && s.q.size > 0; ++i) {
    const Eigen::Vector3d n = normal_row(p, i), t = tangent_row(p, i);
    s.q = s.cut(s.q, p.mu * n - t, 0.0);  // t_i <= mu n_i
    s.q = s.cut(s.q, p.mu * n + t, 0.0);  // -mu n_i <= t_i
    if (i != j) s.q = s.cut(s.q, -n, p.f_max);  // n_i <= f_max
  }
  s.usable = s.q.size > 0;
  return s;
}

// l_i(s): the least n_i with Phi_i(n_i) >= s, never below n_min.
double least_normal_force(const MaxPsiProblem& p, int i, double s) noexcept {
  const double root = (s - p.offset_m_rad[i]) / p.gain;
  return root > 0.0 ? std::max(p.n_min, root * root) : p.n_min;
}

// The part of slice j where every other finger reaches Phi >= s (empty if finger j cannot).
Polygon level_set(const MaxPsiProblem& p, const Slice& slice, int j, double s) noexcept {
  if (!slice.usable || phi_of(p, j, p.f_max) < s) return {};
  Polygon poly = slice.q;
  for (int i = 0; i < kContactCount && poly.size > 0; ++i) {
    if (i != j) poly = slice.cut(poly, normal_row(p, i), -least_normal_force(p, i, s));
  }
  return poly;
}

bool feasible_at(const MaxPsiProblem& p, const std::array<Slice, 3>& slices, double s) noexcept {
  for (int j = 0; j < kContactCount; ++j) {
    if (level_set(p, slices[j], j, s).size > 0) return true;
  }
  return false;
}

constexpr const char* kRowLabels[9] = {
    "n_1 > 0", "n_2 > 0", "n_3 > 0",
    "t_1 <= mu n_1", "-mu n_1 <= t_1", "t_2 <= mu n_2", "-mu n_2 <= t_2",
    "t_3 <= mu n_3", "-mu n_3 <= t_3"};

// Failure path only: which of the homogeneous constraints cannot hold together.
std::string infeasible_reason(const MaxPsiProblem& p) {
  std::array<Eigen::Vector3d, 9> rows;
  for (int i = 0; i < kContactCount; ++i) {
    rows[i] = normal_row(p, i);
    rows[3 + 2 * i] = p.mu * normal_row(p, i) - tangent_row(p, i);
    rows[4 + 2 * i] = p.mu * normal_row(p, i) + tangent_row(p, i);
  }
  const std::uint32_t subset = smallest_infeasible_subset(rows, 0x1ffu, 0b111u);
  if (subset == 0) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "balanced friction-feasible forces exist, but none with every n_i in "
                  "[n_min, f_max] = [%g, %g] N: lower n_min",
                  p.n_min, p.f_max);
    return text;
  }
  std::string reason = "no force closure: no balanced force set satisfies ";
  bool first = true;
  for (int k = 0; k < 9; ++k) {
    if (!(subset & (1u << k))) continue;
    reason += first ? "" : ", ";
    reason += kRowLabels[k];
    first = false;
  }
  char mu[64];
  std::snprintf(mu, sizeof mu, " together (mu = %g)", p.mu);
  return reason + mu;
}

}  // namespace

MaxPsiResult solve_max_psi_exact(const MaxPsiProblem& p) {
  MaxPsiResult result;
  std::array<Slice, 3> slices;
  for (int j = 0; j < kContactCount; ++j) slices[j] = make_slice(p, j);

  double s_hi = INFINITY;  // Psi <= min_i Phi_i(f_max)
  double s_lo = INFINITY;  // with every n_i = n_min allowed, any force set has Psi >= this
  for (int i = 0; i < kContactCount; ++i) {
    s_hi = std::min(s_hi, phi_of(p, i, p.f_max));
    s_lo = std::min(s_lo, phi_of(p, i, p.n_min));
  }
  if (!feasible_at(p, slices, s_lo)) {
    result.reason = infeasible_reason(p);
    return result;
  }
  if (feasible_at(p, slices, s_hi)) {
    s_lo = s_hi;
  } else {
    // Invariant: feasible at s_lo, infeasible at s_hi. Stops when the midpoint is one of them.
    while (result.iterations < 200) {
      const double mid = 0.5 * (s_lo + s_hi);
      if (mid <= s_lo || mid >= s_hi) break;
      ++result.iterations;
      (feasible_at(p, slices, mid) ? s_lo : s_hi) = mid;
    }
  }
  // Tie-break: the least total normal force among the vertices of the optimal level sets.
  double best_total = INFINITY;
  for (int j = 0; j < kContactCount; ++j) {
    const Polygon poly = level_set(p, slices[j], j, s_lo);
    for (int k = 0; k < poly.size; ++k) {
      const Eigen::Vector3d x = slices[j].point(poly.v[k]);
      const ForceVector f = p.Z * x;
      const double total = f(0) + f(2) + f(4);
      if (total < best_total) {
        best_total = total;
        result.f = f;
        result.f_max_finger = j;
      }
    }
  }
  result.psi_m_rad = psi_of(p, result.f);
  result.feasible = true;
  return result;
}

}  // namespace graspkit::mechanics
