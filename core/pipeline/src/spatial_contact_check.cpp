#include "graspkit/pipeline/spatial_contact_check.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "graspkit/simulation/contact_geometry.hpp"

namespace graspkit {
namespace {

// `mesh` null: against the prism.
std::string check_contacts_on_surface(const PrismShape& prism, const MeshShape* mesh,
                                      const ContactSet& contacts) {
  for (std::size_t i = 0; i < contacts.contacts.size(); ++i) {
    const Contact& c = contacts.contacts[i];
    // A sphere of radius 0 at the contact: its nearest surface point and the outward normal.
    const simulation::SurfaceContact s = mesh ? simulation::sphere_mesh(*mesh, c.p_OC, 0.0)
                                              : simulation::sphere_prism(prism, c.p_OC, 0.0);
    const double off = (c.p_OC - s.p_OC).norm();
    if (!(off <= kContactOffSurfaceTolerance)) {
      return fmt::format(
          "contact {} at ({:.1f}, {:.1f}, {:.1f}) mm is {:.2f} mm {} the object's surface (more "
          "than {:g} mm)",
          i + 1, c.p_OC.x() * 1e3, c.p_OC.y() * 1e3, c.p_OC.z() * 1e3, off * 1e3,
          s.depth_m > 0.0 ? "inside" : "off", kContactOffSurfaceTolerance * 1e3);
    }
    const double angle = std::acos(std::clamp(-s.n_out_O.dot(c.n_hat_O), -1.0, 1.0));
    if (!(angle <= kContactNormalTolerance)) {
      return fmt::format(
          "contact {}: its normal ({:.3f}, {:.3f}, {:.3f}) is {:.0f} deg from the surface's inward "
          "normal there ({:.3f}, {:.3f}, {:.3f}); a normal points from the fingertip into the "
          "object (at most {:.0f} deg off)",
          i + 1, c.n_hat_O.x(), c.n_hat_O.y(), c.n_hat_O.z(), angle * 180 / std::numbers::pi,
          -s.n_out_O.x(), -s.n_out_O.y(), -s.n_out_O.z(),
          kContactNormalTolerance * 180 / std::numbers::pi);
    }
  }
  return "";
}

}  // namespace

std::string check_spatial_contacts(const GraspProblem& problem, const ContactSet& contacts) {
  return check_contacts_on_surface(
      problem.prism, problem.mesh.triangles.empty() ? nullptr : &problem.mesh, contacts);
}

std::string check_prism_contacts(const PrismShape& prism, const ContactSet& contacts) {
  return check_contacts_on_surface(prism, nullptr, contacts);
}

}  // namespace graspkit
