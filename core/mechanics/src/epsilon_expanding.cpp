#include "epsilon_expanding.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace graspkit::mechanics::detail {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// A simplicial facet: six vertices, neighbour j across the ridge without vertex j, outward unit
// normal u and offset b = u . v > 0 (the origin is strictly inside P_in).
struct Facet {
  std::array<int, 6> v;
  std::array<int, 6> nbr;
  Vec6 u;
  double b;
  bool alive;
};

// Tolerances relative to the largest wrench norm (wrench entries are O(1)): a point counts as
// beyond a facet plane by more than kBeyond; hull facets are accepted within kBeyond too, so the
// result is exact to ~1e-12 of the wrench scale.
constexpr double kBeyond = 1e-12;
// Elimination pivots below this (unit rows) mean a flat (degenerate) facet.
// A plane from the pencil of its parents must pass through its six vertices to this (relative to
// the wrench scale), else it is recomputed from the points.
constexpr double kPencilResidual = 1e-13;
constexpr double kFlat = 1e-10;

// Unit normal of the hyperplane through six points (apex last), or false when they are
// affinely dependent: Gaussian elimination with full pivoting on the five unit edge directions
// from the apex (D u = 0), the free unknown set to 1, back substitution. A pivot below kFlat
// (of unit rows) means the edges span fewer than 5 dimensions.
bool hyperplane(const std::vector<Vec6>& pts, const std::array<int, 6>& v, Vec6& u) {
  double a[5][6];
  for (int k = 0; k < 5; ++k) {
    const Vec6 d = pts[v[k]] - pts[v[5]];
    const double length = d.norm();
    if (!(length > 0.0)) return false;
    for (int j = 0; j < 6; ++j) a[k][j] = d(j) / length;
  }
  int col[6] = {0, 1, 2, 3, 4, 5};
  for (int k = 0; k < 5; ++k) {
    int pr = k, pc = k;
    double big = 0.0;
    for (int r = k; r < 5; ++r) {
      for (int c = k; c < 6; ++c) {
        const double x = std::abs(a[r][col[c]]);
        if (x > big) {
          big = x;
          pr = r;
          pc = c;
        }
      }
    }
    if (!(big > kFlat)) return false;
    if (pr != k) {
      for (int j = 0; j < 6; ++j) std::swap(a[k][j], a[pr][j]);
    }
    std::swap(col[k], col[pc]);
    const double pivot = a[k][col[k]];
    for (int r = k + 1; r < 5; ++r) {
      const double f = a[r][col[k]] / pivot;
      for (int c = k; c < 6; ++c) a[r][col[c]] -= f * a[k][col[c]];
    }
  }
  double x[6] = {0, 0, 0, 0, 0, 0};
  x[col[5]] = 1.0;
  for (int k = 4; k >= 0; --k) {
    double sum = 0.0;
    for (int c = k + 1; c < 6; ++c) sum += a[k][col[c]] * x[col[c]];
    x[col[k]] = -sum / a[k][col[k]];
  }
  for (int j = 0; j < 6; ++j) u(j) = x[j];
  u.normalize();
  return u.allFinite();
}

ExpandingResult fail(ExpandingResult& out, const char* why) {
  out.ok = false;
  out.failure = why;
  return out;
}

}  // namespace

ExpandingResult epsilon_by_expansion(const Eigen::Matrix<double, 6, Eigen::Dynamic>& W) {
  ExpandingResult out;
  const int m = static_cast<int>(W.cols());
  double scale = 0.0;
  for (int k = 0; k < m; ++k) scale = std::max(scale, W.col(k).norm());
  if (!(scale > 0.0)) return fail(out, "all wrenches zero");
  const double beyond = kBeyond * scale;

  // Points: the seed simplex (r e_0 .. r e_5 and -r (1, .., 1): their mean is the origin, so it
  // is strictly inside), then the wrenches.
  constexpr int kSeed = 7;
  std::vector<Vec6> pts(kSeed + m);
  for (int i = 0; i < 6; ++i) pts[i] = kSeedRadius * Vec6::Unit(i);
  pts[6] = -kSeedRadius * Vec6::Ones();
  for (int k = 0; k < m; ++k) pts[kSeed + k] = W.col(k);
  std::vector<bool> added(m, false);

  // The simplex's 7 facets: facet j omits vertex j; across the ridge without vertex k it meets
  // facet k.
  std::vector<Facet> facets;
  facets.reserve(1024);
  for (int j = 0; j < kSeed; ++j) {
    Facet f{};
    int c = 0;
    for (int k = 0; k < kSeed; ++k) {
      if (k == j) continue;
      f.v[c] = k;
      f.nbr[c] = k;
      ++c;
    }
    if (!hyperplane(pts, f.v, f.u)) return fail(out, "a flat seed");
    f.b = f.u.dot(pts[f.v[0]]);
    if (f.b < 0.0) {
      f.u = -f.u;
      f.b = -f.b;
    }
    f.alive = true;
    facets.push_back(f);
  }
  // The smallest seed facet distance: a new facet nearer the origin than half of it is flat.
  double seed_distance = std::numeric_limits<double>::infinity();
  for (const Facet& f : facets) seed_distance = std::min(seed_distance, f.b);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> nearest;
  for (int i = 0; i < kSeed; ++i) nearest.push({facets[i].b, i});

  std::vector<char> visible;
  std::vector<int> stack, visible_list;
  struct RidgeKey {
    std::uint64_t key;  // the four vertex indices other than the apex, sorted, 16 bits each
    int facet;
    int slot;
  };
  std::vector<RidgeKey> ridges;
  std::vector<int> created;

  for (int iteration = 0; iteration <= m + 1; ++iteration) {
    while (!nearest.empty() && !facets[nearest.top().second].alive) nearest.pop();
    if (nearest.empty()) return fail(out, "no facet left");
    const int fi = nearest.top().second;
    const Facet& F = facets[fi];
    int best = 0;
    double h = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; ++k) {
      const double s = W.col(k).dot(F.u);
      if (s > h) {
        h = s;
        best = k;
      }
    }
    // Some direction's support at the seed's scale: epsilon <= h is below what the seed resolves.
    if (h <= kZeroBelow) {
      out.ok = true;
      out.epsilon = 0.0;
      return out;
    }
    // F's plane supports every wrench: the nearest hull facet (or, with F.b at the seed's scale,
    // a bound that says epsilon is below kZeroBelow; a support below F.b can only happen there).
    if (h - F.b <= beyond) {
      out.ok = true;
      out.epsilon = F.b > kZeroBelow ? F.b : 0.0;
      return out;
    }
    // A vertex of P_in beyond one of P_in's facets: rounding trouble.
    if (added[best]) return fail(out, "a vertex beyond its own facet");
    added[best] = true;
    ++out.wrenches_added;
    const int apex = kSeed + best;
    const Vec6& s = pts[apex];

    // Facets that see the new point, connected to F (beneath-beyond).
    visible.assign(facets.size(), 0);
    visible_list.clear();
    stack.assign(1, fi);
    visible[fi] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      visible_list.push_back(f);
      for (int j = 0; j < 6; ++j) {
        const int g = facets[f].nbr[j];
        if (visible[g]) continue;
        if (facets[g].u.dot(s) - facets[g].b > beyond) {
          visible[g] = 1;
          stack.push_back(g);
        }
      }
    }
    // The horizon: ridges between a visible and a hidden facet, each coned to the new point.
    ridges.clear();
    created.clear();
    for (const int f : visible_list) {
      for (int j = 0; j < 6; ++j) {
        const int g = facets[f].nbr[j];
        if (visible[g]) continue;
        Facet nf{};
        int c = 0;
        for (int k = 0; k < 6; ++k) {
          if (k != j) nf.v[c++] = facets[f].v[k];
        }
        nf.v[5] = apex;
        // The new plane contains the ridge f and g share, so it is in their pencil:
        // -h_g (u_f . x - b_f) + h_f (u_g . x - b_g) = 0 passes through the apex too (h = u . s -
        // b; h_f > 0 >= h_g up to the tolerance, both weights >= 0: no cancellation). Checked on
        // the facet's vertices; elimination from the points when rounding has drifted.
        const Facet& vf = facets[f];
        const Facet& hg = facets[g];
        const double h_f = vf.u.dot(s) - vf.b, h_g = std::min(0.0, hg.u.dot(s) - hg.b);
        const Vec6 pencil = -h_g * vf.u + h_f * hg.u;
        const double length = pencil.norm();
        bool exact = length > 0.0;
        if (exact) {
          nf.u = pencil / length;
          nf.b = (-h_g * vf.b + h_f * hg.b) / length;
          for (int k = 0; k < 6 && exact; ++k) {
            exact = std::abs(nf.u.dot(pts[nf.v[k]]) - nf.b) <= kPencilResidual * scale;
          }
        }
        if (!exact) {
          if (!hyperplane(pts, nf.v, nf.u)) return fail(out, "a flat new facet");
          nf.b = nf.u.dot(s);
          if (nf.b < 0.0) {
            nf.u = -nf.u;
            nf.b = -nf.b;
          }
        }
        if (!(nf.b > 0.5 * seed_distance)) return fail(out, "a new facet through the origin");
        nf.nbr[5] = g;
        nf.alive = true;
        const int ni = static_cast<int>(facets.size());
        // g's neighbour across this ridge was f; it becomes the new facet.
        int back = -1;
        for (int k = 0; k < 6; ++k) {
          if (facets[g].nbr[k] == f) back = k;
        }
        if (back < 0) return fail(out, "a broken neighbour link");
        facets[g].nbr[back] = ni;
        std::array<int, 5> sorted;
        std::copy(nf.v.begin(), nf.v.begin() + 5, sorted.begin());
        std::sort(sorted.begin(), sorted.end());
        for (int k = 0; k < 5; ++k) {
          std::uint64_t key = 0;
          for (int q = 0; q < 5; ++q) {
            if (sorted[q] != nf.v[k]) key = (key << 16) | static_cast<std::uint64_t>(sorted[q]);
          }
          ridges.push_back({key, ni, k});
        }
        facets.push_back(nf);
        visible.push_back(0);
        created.push_back(ni);
      }
    }
    for (const int f : visible_list) facets[f].alive = false;
    // New facets meet pairwise across the ridges through the apex.
    std::sort(ridges.begin(), ridges.end(),
              [](const RidgeKey& a, const RidgeKey& b) { return a.key < b.key; });
    if (ridges.size() % 2 != 0) return fail(out, "an open horizon");
    for (std::size_t i = 0; i < ridges.size(); i += 2) {
      if (ridges[i].key != ridges[i + 1].key ||
          (i + 2 < ridges.size() && ridges[i + 2].key == ridges[i].key)) {
        return fail(out, "an open horizon");  // the cone does not close (rounding)
      }
      facets[ridges[i].facet].nbr[ridges[i].slot] = ridges[i + 1].facet;
      facets[ridges[i + 1].facet].nbr[ridges[i + 1].slot] = ridges[i].facet;
    }
    for (const int ni : created) nearest.push({facets[ni].b, ni});
    out.facets_created += static_cast<int>(created.size());
  }
  return fail(out, "more iterations than wrenches");
}

}  // namespace graspkit::mechanics::detail
