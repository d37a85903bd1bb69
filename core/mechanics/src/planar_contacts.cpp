#include "graspkit/mechanics/planar_contacts.hpp"

#include <cmath>
#include <cstdio>

namespace graspkit::mechanics {
namespace {

// Only on failure paths: builds the reason text.
template <typename... Args>
std::string format_reason(const char* fmt, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

bool all_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

PlanarizeResult planarize_contacts(std::span<const Eigen::Vector3d> points_m,
                                   std::span<const Eigen::Vector3d> normals,
                                   const PlanarizeTolerances& tol) {
  PlanarizeResult out;
  if (points_m.size() != kContactCount || normals.size() != kContactCount) {
    out.reason =
        format_reason("the planar method takes exactly 3 contacts; got %zu points and %zu normals",
                      points_m.size(), normals.size());
    return out;
  }
  for (int i = 0; i < kContactCount; ++i) {
    if (!all_finite(points_m[i]) || !all_finite(normals[i])) {
      out.reason = format_reason("contact %d: point or normal is not finite", i + 1);
      return out;
    }
  }
  for (int i = 1; i < kContactCount; ++i) {
    const double dz = points_m[i].z() - points_m[0].z();
    if (std::abs(dz) > tol.height_m) {
      out.reason = format_reason(
          "contact %d is at z = %.9g m, %.3g m from contact 1 (z = %.9g m); the planar method "
          "needs all contacts at one height (tolerance %.3g m)",
          i + 1, points_m[i].z(), dz, points_m[0].z(), tol.height_m);
      return out;
    }
  }
  for (int i = 0; i < kContactCount; ++i) {
    const double len = normals[i].norm();
    if (!(len > 0.0)) {
      out.reason = format_reason("contact %d: the normal has zero length", i + 1);
      return out;
    }
    const Eigen::Vector3d unit = normals[i] / len;
    if (std::abs(unit.z()) > tol.normal_z) {
      out.reason = format_reason(
          "contact %d: the unit normal has z component %.3g, out of the cross-section plane by "
          "more than %.3g",
          i + 1, unit.z(), tol.normal_z);
      return out;
    }
    out.contacts.p_OC[i] = points_m[i].head<2>();
    out.contacts.n_hat[i] = unit.head<2>().normalized();
  }
  out.height_m = (points_m[0].z() + points_m[1].z() + points_m[2].z()) / 3.0;
  out.ok = true;
  return out;
}

bool check_planar_contacts(const PlanarContacts& contacts, std::string* reason) {
  constexpr double kUnitTol = 1e-9;  // normals are expected normalised, not just roughly so
  for (int i = 0; i < kContactCount; ++i) {
    if (!contacts.p_OC[i].allFinite() || !contacts.n_hat[i].allFinite()) {
      if (reason) *reason = format_reason("contact %d: point or normal is not finite", i + 1);
      return false;
    }
    const double len = contacts.n_hat[i].norm();
    if (std::abs(len - 1.0) > kUnitTol) {
      if (reason) {
        *reason = format_reason("contact %d: n_hat has length %.12g, not 1 (tolerance %.0e)", i + 1,
                                len, kUnitTol);
      }
      return false;
    }
  }
  return true;
}

}  // namespace graspkit::mechanics
