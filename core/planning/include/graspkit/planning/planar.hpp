#pragma once
// Bridges the 3-D interface types and the planar mechanics of the paper, for planar plugins.
#include <string>

#include "graspkit/mechanics/planar_contacts.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

// The contacts as a planar three-finger problem, or the reason they are not one (wrong count,
// different heights, a normal out of the plane).
mechanics::PlanarizeResult planar_contacts(const ContactSet& contacts);

// Why a planar-only plugin cannot plan `problem` (grasp.model: spatial), naming the plugin and
// what it needs; empty for a planar problem.
std::string planar_only(const GraspProblem& problem, const std::string& plugin);

// For a stage result (ForcePlan, IndexReport, ContactSelection): marks it infeasible with the
// planar_only reason and returns true when the problem is spatial.
template <class StageResult>
bool refuse_spatial(const GraspProblem& problem, const std::string& plugin, StageResult& out) {
  std::string why = planar_only(problem, plugin);
  if (why.empty()) return false;
  out.status = StageStatus::kInfeasible;
  out.reason = std::move(why);
  return true;
}

// n n_hat + t t_hat in 3-D, with t_hat = n_hat rotated +pi/2 about z.
Eigen::Vector3d planar_force(const Eigen::Vector2d& n_hat, double normal_n, double tangential_n);

}  // namespace graspkit
