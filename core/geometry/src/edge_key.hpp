#pragma once
// An undirected mesh edge as one hashable key, the same for (a, b) and (b, a): how the mesh
// checks, the slicer and the collision set-up find the triangles that share an edge.
#include <algorithm>
#include <cstdint>

namespace graspkit::geometry {

[[nodiscard]] inline std::uint64_t edge_key(int a, int b) noexcept {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

}  // namespace graspkit::geometry
