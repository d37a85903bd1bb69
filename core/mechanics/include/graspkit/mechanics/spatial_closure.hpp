#pragma once
// Cheap tests of spatial contact tuples, run before any force solve (the surface selector,
// docs/spatial.md "Contact selection on surfaces"). Point contacts with Coulomb friction
// (coefficient mu, cone half-angle alpha = atan mu); the fingertip's torsion is not counted on.
//
// Three contacts. In equilibrium without an external wrench (the internal forces every
// force-closure grasp has strictly inside its cones), the moment about the line through P_j and
// P_k comes from f_i alone, so f_i lies in the plane of the three contacts. Two necessary
// conditions follow, both exact:
//  1. every friction cone meets the contacts' plane in more than its apex: the angle theta_i of
//     n_hat_i out of that plane is below alpha (|n_hat_i . u| < sin alpha);
//  2. the planar grasp of the cones' sections has planar force closure. A plane through the apex
//     at angle theta from the axis cuts the cone in the 2-D cone about the in-plane projection of
//     n_hat_i with half-angle beta_i, cos beta_i = cos alpha / cos theta_i (tan beta_i is the
//     section's friction coefficient). For every planar wrench (in-plane force, moment about the
//     plane normal) the 3-D forces resisting it must lie in the plane too, so 3-D force closure
//     implies this planar closure. (Li, Liu and Cai, IEEE T-RA 19(1) 2003, show the converse for
//     non-collinear contacts; the selector still confirms each tuple with the 6-D epsilon.)
// Two contacts: the antipodal condition, the segment P_0 P_1 inside both cones (angle < alpha),
// necessary for two-finger closure with any contact model.
//
// Weight. Contact i can push against gravity by at most f_max (c_i + mu sqrt(1 - c_i^2)) when
// that is positive (c_i = n_hat_i . up, the cone's best direction within alpha of the normal,
// with n_i <= f_max), so a tuple whose sum of these is below the weight cannot hold it whatever
// the moments: an upper bound from the cones alone, never from a failed solve.
#include <Eigen/Core>
#include <span>

namespace graspkit::mechanics {

enum class TupleVerdict {
  kPasses,
  kCollinear,        // three contacts (nearly) on one line, or two at one point
  kConeMissesPlane,  // condition 1
  kNoPlanarClosure,  // condition 2
  kNotAntipodal,     // two contacts
};
[[nodiscard]] const char* to_string(TupleVerdict verdict) noexcept;

struct TupleTest {
  TupleVerdict verdict = TupleVerdict::kPasses;
  // Smallest alpha - theta_i over the contacts (rad): how deep the contacts' plane cuts the
  // narrowest cone (two contacts: alpha minus the larger angle between a normal and the
  // segment). Only meaningful when the tuple passes.
  double cone_margin_rad = 0.0;
};

// Three (points, inward unit normals) or two; any other count fails as kCollinear.
[[nodiscard]] TupleTest point_contact_closure_prune(std::span<const Eigen::Vector3d> p_OC,
                                                    std::span<const Eigen::Vector3d> n_hat,
                                                    double mu) noexcept;

// The most one contact with inward normal n_hat can push along `up` (unit): f_max times
// max(0, c + mu sqrt(1 - c^2)), c = n_hat . up.
[[nodiscard]] double contact_lift_bound_n(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& up,
                                          double mu, double f_max) noexcept;

}  // namespace graspkit::mechanics
