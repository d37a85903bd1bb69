#include "graspkit/mechanics/cone_diagnosis.hpp"

#include <bit>

namespace graspkit::mechanics {

bool positive_somewhere(const ConeGenerators& gens, const Eigen::Vector3d& h) noexcept {
  const double big = h.cwiseAbs().maxCoeff();
  if (!(big > 0.0)) return false;
  const Eigen::Vector3d scaled = h / big;  // scale-free, like the enumerator's own rows
  const Eigen::Vector3d unit = scaled / scaled.norm();
  // h >= 0 on C, hence h = 0 on the lineality space: only the rays can make it positive.
  for (const auto& r : gens.ray_span()) {
    if (unit.dot(r) > kStrictPositivityTol) return true;
  }
  return false;
}

namespace {

struct Selection {
  std::array<Eigen::Vector3d, kMaxConeRows> rows;
  std::array<int, kMaxConeRows> index;
  int m = 0;
};

Selection select(std::span<const Eigen::Vector3d> rows, std::uint32_t mask) noexcept {
  Selection s;
  for (int k = 0; k < static_cast<int>(rows.size()) && k < kMaxConeRows; ++k) {
    if (mask & (1u << k)) {
      s.rows[s.m] = rows[k];
      s.index[s.m] = k;
      ++s.m;
    }
  }
  return s;
}

}  // namespace

bool strictly_feasible(std::span<const Eigen::Vector3d> rows, std::uint32_t mask,
                       std::uint32_t strict_mask) noexcept {
  const Selection s = select(rows, mask);
  const ConeGenerators gens =
      extreme_rays_exact(std::span<const Eigen::Vector3d>(s.rows.data(), s.m));
  if (gens.shape == ConeShape::kInvalid) return false;
  for (int k = 0; k < s.m; ++k) {
    if ((strict_mask & (1u << s.index[k])) && !positive_somewhere(gens, s.rows[k])) return false;
  }
  return true;
}

std::uint32_t smallest_infeasible_subset(std::span<const Eigen::Vector3d> rows, std::uint32_t mask,
                                         std::uint32_t strict_mask) noexcept {
  const int n =
      static_cast<int>(rows.size()) < kMaxConeRows ? static_cast<int>(rows.size()) : kMaxConeRows;
  const std::uint32_t universe = (n == 32 ? ~0u : ((1u << n) - 1u)) & mask;
  const int m = std::popcount(universe);
  // Subsets of the selected rows are enumerated as subsets of 0..m-1 (Gosper's hack, increasing
  // order for each size) and mapped back, so the search cost depends only on m.
  std::array<int, kMaxConeRows> pos{};
  for (int k = 0, j = 0; k < n; ++k) {
    if (universe & (1u << k)) pos[j++] = k;
  }
  for (int size = 1; size <= m; ++size) {
    const std::uint32_t last = 1u << m;
    for (std::uint32_t c = (1u << size) - 1u; c < last;) {
      std::uint32_t subset = 0;
      for (int j = 0; j < m; ++j) {
        if (c & (1u << j)) subset |= 1u << pos[j];
      }
      // Without a strict row the origin satisfies everything, so only those can be infeasible.
      if ((subset & strict_mask) && !strictly_feasible(rows, subset, strict_mask)) return subset;
      const std::uint32_t lowest = c & (~c + 1u);
      const std::uint32_t ripple = c + lowest;
      c = (((ripple ^ c) >> 2) / lowest) | ripple;
    }
  }
  return 0;
}

}  // namespace graspkit::mechanics
