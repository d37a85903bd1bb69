#include "graspkit/planning/planar.hpp"

#include <vector>

namespace graspkit {

mechanics::PlanarizeResult planar_contacts(const ContactSet& contacts) {
  std::vector<Eigen::Vector3d> points, normals;
  for (const Contact& c : contacts.contacts) {
    points.push_back(c.p_OC);
    normals.push_back(c.n_hat_O);
  }
  return mechanics::planarize_contacts(points, normals);
}

std::string planar_only(const GraspProblem& problem, const std::string& plugin) {
  if (problem.model != GraspModel::kSpatial) return "";
  return plugin +
         " plans the paper's planar problem only (a cross-section, no gravity); this problem is "
         "grasp.model: spatial: use spatial_max_psi or min_force for forces, "
         "spatial_margin for the index (docs/spatial.md)";
}

Eigen::Vector3d planar_force(const Eigen::Vector2d& n_hat, double normal_n, double tangential_n) {
  const Eigen::Vector2d f = normal_n * n_hat + tangential_n * mechanics::tangent_of(n_hat);
  return {f.x(), f.y(), 0.0};
}

}  // namespace graspkit
