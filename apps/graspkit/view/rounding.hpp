#pragma once
// Fixed precision for the numbers the page gets: the scene data is rounded before it is written,
// so the HTML is small and the same input always gives the same bytes (nlohmann::json writes
// the shortest form that reads back as the same double, so a rounded value prints short).
#include <cmath>
#include <nlohmann/json.hpp>

namespace graspkit::view {

// To 1e-9 (nm for lengths, nrad for angles, nN for forces): far below what a page can show.
inline double rounded(double v) {
  if (!std::isfinite(v)) return v;
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

inline nlohmann::json rounded_json(double v) {
  if (!std::isfinite(v)) return nullptr;
  return rounded(v);
}

}  // namespace graspkit::view
