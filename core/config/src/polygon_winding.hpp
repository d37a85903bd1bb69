#pragma once
// How many times a closed polygon's boundary turns around: the sum of its exterior angles over
// 2 pi. A polygon whose every vertex turns left is convex and simple only when this is 1; a
// pentagram, or a pentagon listed twice, turns left everywhere and winds 2 times.
#include <Eigen/Core>

#include <span>

namespace graspkit {

double polygon_winding_turns(std::span<const Eigen::Vector2d> polygon);

}  // namespace graspkit
