#pragma once
// Bridges the 3-D interface types and the planar mechanics of the paper, for planar plugins.
#include <string>

#include "graspkit/mechanics/planar_contacts.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

// The contacts as a planar three-finger problem, or the reason they are not one (wrong count,
// different heights, a normal out of the plane).
mechanics::PlanarizeResult planar_contacts(const ContactSet& contacts);

// n n_hat + t t_hat in 3-D, with t_hat = n_hat rotated +pi/2 about z.
Eigen::Vector3d planar_force(const Eigen::Vector2d& n_hat, double normal_n, double tangential_n);

}  // namespace graspkit
