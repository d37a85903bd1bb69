#pragma once
// Mass, centre of mass and inertia of a uniform-density object, from its prism or its mesh.
// Frames follow docs/notation.md: everything is in the object frame O.
#include <Eigen/Core>

#include "graspkit/types.hpp"

namespace graspkit::simulation {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d p_OBcm = Eigen::Vector3d::Zero();       // centre of mass in O, m
  Eigen::Matrix3d I_Bcm_O = Eigen::Matrix3d::Identity();  // inertia about Bcm, O's axes, kg m^2
};

// The convex polygon (counter-clockwise) extruded from z = 0 to height_m. Throws
// std::invalid_argument for a degenerate shape (fewer than 3 vertices, zero area or height) or a
// non-positive mass.
[[nodiscard]] MassProperties prism_mass_properties(const PrismShape& prism, double mass_kg);

// A closed, outward-oriented triangle mesh (divergence theorem over the tetrahedra spanned with
// the origin). Throws std::invalid_argument when the enclosed volume is not positive.
[[nodiscard]] MassProperties mesh_mass_properties(const MeshShape& mesh, double mass_kg);

}  // namespace graspkit::simulation
