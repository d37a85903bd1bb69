#include "graspkit/mechanics/box_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::mechanics {

Eigen::Vector2d BoundingRectangle::inward_normal(int face) const noexcept {
  const Eigen::Vector2d v_hat(-u_hat.y(), u_hat.x());
  switch (face & 3) {
    case 0:
      return -u_hat;
    case 1:
      return -v_hat;
    case 2:
      return u_hat;
    default:
      return v_hat;
  }
}

BoundingRectangle min_area_rectangle(std::span<const Eigen::Vector2d> polygon_O) noexcept {
  BoundingRectangle best;
  const std::size_t n = polygon_O.size();
  double best_area = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < n; ++e) {
    const Eigen::Vector2d d = polygon_O[(e + 1) % n] - polygon_O[e];
    if (!(d.norm() > 0.0)) continue;
    const Eigen::Vector2d u = d.normalized();
    const Eigen::Vector2d v(-u.y(), u.x());
    double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_v = lo_u, hi_v = -lo_u;
    for (const auto& p : polygon_O) {
      lo_u = std::min(lo_u, p.dot(u));
      hi_u = std::max(hi_u, p.dot(u));
      lo_v = std::min(lo_v, p.dot(v));
      hi_v = std::max(hi_v, p.dot(v));
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (area < best_area * (1.0 - 1e-12)) {  // ties: the first edge, so the result is stable
      best_area = area;
      best.u_hat = u;
      best.half_u_m = 0.5 * (hi_u - lo_u);
      best.half_v_m = 0.5 * (hi_v - lo_v);
      best.centre_O = 0.5 * (lo_u + hi_u) * u + 0.5 * (lo_v + hi_v) * v;
    }
  }
  return best;
}

int box_face_of(const BoundingRectangle& box, const Eigen::Vector2d& n_hat,
                double normal_tolerance_rad) noexcept {
  const double cos_tol = std::cos(normal_tolerance_rad);
  for (int f = 0; f < 4; ++f) {
    if (box.inward_normal(f).dot(n_hat) >= cos_tol) return f;
  }
  return -1;
}

std::vector<BoxTriple> box_pattern_triples(std::span<const int> face_of_candidate,
                                           bool one_versus_two, bool opposing_plus_side) {
  std::vector<BoxTriple> out;
  const int n = static_cast<int>(face_of_candidate.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        const int fa = face_of_candidate[a], fb = face_of_candidate[b], fc = face_of_candidate[c];
        if (fa < 0 || fb < 0 || fc < 0) continue;
        std::array<int, 4> count{};
        ++count[fa];
        ++count[fb];
        ++count[fc];
        for (int f = 0; f < 2; ++f) {  // opposite pairs (0, 2) and (1, 3)
          const int g = f + 2, side0 = (f + 1) & 3, side1 = (f + 3) & 3;
          const bool on_pair = count[f] >= 1 && count[g] >= 1;
          if (one_versus_two && on_pair && count[f] + count[g] == 3) {
            out.push_back({{a, b, c}, BoxPattern::kOneVersusTwo});
          } else if (opposing_plus_side && count[f] == 1 && count[g] == 1 &&
                     count[side0] + count[side1] == 1) {
            out.push_back({{a, b, c}, BoxPattern::kOpposingPlusSide});
          }
        }
      }
    }
  }
  return out;
}

}  // namespace graspkit::mechanics
