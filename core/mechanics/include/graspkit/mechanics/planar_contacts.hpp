#pragma once
// The planar grasp of the paper (Sec. 4.1): a prism held by exactly three fingertips whose contact
// points all lie at one height above its base, so the problem lives in the cross-section plane.
//
// Frame: the object frame O_obj, x-y spanning the cross-section (z along the prism axis). p_OC[i]
// is O_obj -> P_i in metres; n_hat[i] is the unit contact normal pointing from the fingertip INTO
// the object; the tangent t_hat[i] is n_hat[i] rotated by +pi/2 (counter-clockwise).

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

namespace graspkit::mechanics {

inline constexpr int kContactCount = 3;  // the paper's method is for three fingers only

struct PlanarContacts {
  std::array<Eigen::Vector2d, kContactCount> p_OC;   // m, object frame
  std::array<Eigen::Vector2d, kContactCount> n_hat;  // unit, into the object
};

// t_hat = n_hat rotated by +pi/2.
[[nodiscard]] inline Eigen::Vector2d tangent_of(const Eigen::Vector2d& n_hat) noexcept {
  return {-n_hat.y(), n_hat.x()};
}

struct PlanarizeTolerances {
  double height_m = 1e-9;  // max |z_i - z_1|: a nanometre is far below any fixture error but
                           // well above rounding of coordinates of metre-scale objects
  double normal_z = 1e-9;  // max |z| of the unit 3-D normal (about 1e-9 rad out of plane)
};

struct PlanarizeResult {
  bool ok = false;
  PlanarContacts contacts{};
  double height_m = 0.0;  // the shared z of the contacts (mean of the three), object frame
  std::string reason;     // empty when ok
};

// Projects 3-D contacts (points in m, normals of any nonzero length, both in the object frame with
// z along the prism axis) onto the cross-section. Fails, saying which contact and by how much, when
// the count is not 3, a value is not finite, a normal has zero length, the heights differ by more
// than tol.height_m, or a normal leaves the plane by more than tol.normal_z.
[[nodiscard]] PlanarizeResult planarize_contacts(std::span<const Eigen::Vector3d> points_m,
                                                 std::span<const Eigen::Vector3d> normals,
                                                 const PlanarizeTolerances& tol = {});

// Checks the PlanarContacts contract (finite values, | |n_hat| - 1 | <= 1e-9). Writes why into
// *reason (when non-null) only on failure.
[[nodiscard]] bool check_planar_contacts(const PlanarContacts& contacts, std::string* reason);

}  // namespace graspkit::mechanics
