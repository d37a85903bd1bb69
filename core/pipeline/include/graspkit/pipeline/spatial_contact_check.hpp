#pragma once
// The host's check of a spatial problem's contacts against the object's surface: every contact
// must lie on the closed solid (prism or mesh) within kContactOffSurfaceTolerance and its normal
// must point into the object within kContactNormalTolerance of the surface's inward normal there.
#include <string>

#include "graspkit/types.hpp"

namespace graspkit {

inline constexpr double kContactOffSurfaceTolerance = 1e-3;            // m
inline constexpr double kContactNormalTolerance = 0.5235987755982988;  // rad (30 deg)

// Empty when every contact passes; else which contact fails and by how much.
std::string check_spatial_contacts(const GraspProblem& problem, const ContactSet& contacts);

// The same check against the prism alone: for planar problems, whose contacts lie on the
// cross-section (the prism, or the convex outline of a mesh's slice) extruded.
std::string check_prism_contacts(const PrismShape& prism, const ContactSet& contacts);

}  // namespace graspkit
