#pragma once
// Frictional force closure of planar point contacts (Coulomb friction, no torsion).
//
// Wrench space: w = (f_x, f_y, tau / rho) with tau = p x f about O_obj and rho a length (the
// torque scale). A contact with inward normal n_hat and friction coefficient mu can apply any
// f = n (n_hat + s mu t_hat), n >= 0, |s| <= 1: in the plane its friction cone is generated
// exactly by its two edges n_hat +- mu t_hat, so no linearization is involved here.
//
// The grasp has force closure when the edge wrenches of all contacts positively span R^3, i.e.
// the dual cone { x : w_k . x >= 0 for all k } is {0}. That dual cone, when not {0}, has rank-3
// wrenches and an extreme ray on two of the planes w_i . x = 0 (so x is parallel to w_i x w_j),
// or rank < 3 wrenches (no interior at all). The test therefore checks every pair: O(m^2) planes
// times m dot products, m = 2 * contacts, no allocation. Force closure is decided strictly: a
// plane that all wrenches touch or lie on one side of within 1e-12 (unit wrenches) is a
// separating plane, so boundary cases (antipodal with mu = 0, an exactly flat hull) are not
// force closure. rho does not change the answer (scaling a coordinate maps cones to cones); it
// only conditions the numbers, so it is taken as the largest |p_i| (or 1 m if all are 0).
#include <Eigen/Core>
#include <array>
#include <span>

#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

using PlanarWrench = Eigen::Vector3d;  // (f_x, f_y, tau / rho): N, N, N

inline constexpr int kMaxClosureWrenches = 32;

// True when the wrenches positively span R^3 (see above). More than kMaxClosureWrenches: false.
[[nodiscard]] bool positively_spanning(std::span<const PlanarWrench> wrenches) noexcept;

// The two friction-edge wrenches n_hat +- mu t_hat (normal component 1) of each contact, with
// tau / rho; wrench 2i is the + edge of contact i.
void friction_edge_wrenches(const PlanarContacts& contacts, double mu, double rho_m,
                            std::array<PlanarWrench, 2 * kContactCount>& out) noexcept;

// Force closure of three planar contacts with friction coefficient mu >= 0.
[[nodiscard]] bool force_closure(const PlanarContacts& contacts, double mu) noexcept;

// Any number of contacts (points, inward unit normals), for two-finger and other tests.
[[nodiscard]] bool force_closure(std::span<const Eigen::Vector2d> p_OC,
                                 std::span<const Eigen::Vector2d> n_hat, double mu) noexcept;

}  // namespace graspkit::mechanics
