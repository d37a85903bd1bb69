#include "polygon_winding.hpp"

#include <cmath>
#include <numbers>

namespace graspkit {

double polygon_winding_turns(std::span<const Eigen::Vector2d> polygon) {
  const std::size_t n = polygon.size();
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d b = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    total += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return total / (2.0 * std::numbers::pi);
}

}  // namespace graspkit
