#include "graspkit/pipeline/palm_spatial_plan.hpp"

#include "graspkit/host/stage_guard.hpp"

namespace graspkit {

bool place_spatial_palm(const GraspProblem& problem, const SpatialPalmStages& stages,
                        PalmSearchBudget* budget, PlanResult& result) {
  result.palm_search = guarded(stages.ik_stage, [&] {
    return search_spatial_palm_pose(stages.hand, *stages.ik, *stages.collision,
                                    result.fingertip_targets_O, result.deformation_m,
                                    stages.options, budget);
  });
  PalmSearchResult& found = *result.palm_search;
  if (!found.found) {
    result.reason = "palm: " + found.reason;
    return false;
  }
  bool identity = true;
  for (std::size_t f = 0; f < found.finger_contact.size(); ++f)
    identity = identity && found.finger_contact[f] == static_cast<int>(f);
  if (!identity) {
    // Contact i is for finger i everywhere downstream (IK, index, execution), so the contacts
    // are put in finger order and their forces planned again rather than permuting each of the
    // plan's per-contact vectors.
    ContactSet ordered = result.contacts;
    ordered.contacts.clear();
    ordered.labels.clear();
    for (int c : found.finger_contact) {
      const auto i = static_cast<std::size_t>(c);
      ordered.contacts.push_back(result.contacts.contacts[i]);
      if (i < result.contacts.labels.size()) ordered.labels.push_back(result.contacts.labels[i]);
    }
    result.contacts = std::move(ordered);
    result.forces = guarded(stages.forces_stage,
                            [&] { return stages.forces->distribute(problem, result.contacts); });
    if (result.forces.status != StageStatus::kOk) {
      result.reason = "forces (contacts in finger order): " + result.forces.reason;
      return false;
    }
    result.fingertip_targets_O = fingertip_targets(problem.fingertip, result.contacts,
                                                   result.forces.normal_n, &result.deformation_m);
    IkRequest request;
    request.hand = stages.hand;
    const Eigen::Isometry3d X_HO = found.X_OH.inverse();
    for (const Eigen::Vector3d& p : result.fingertip_targets_O)
      request.p_HF_targets.push_back(X_HO * p);
    found.ik = guarded(stages.ik_stage, [&] { return stages.ik->solve(request); });
    if (found.ik.status != StageStatus::kOk) {
      result.reason = "ik (contacts in finger order): " + found.ik.reason;
      return false;
    }
    found.collision = stages.collision->check(found.X_OH, found.ik.q_rad, result.deformation_m);
    if (!found.collision.collision_free) {
      result.reason = "collision (contacts in finger order): " + found.collision.reason;
      return false;
    }
    found.joint_margin_rad = joint_limit_margin(*stages.hand, found.ik.q_rad);
  }
  result.X_OH = found.X_OH;
  result.palm_rpy = found.rpy;
  result.ik = found.ik;
  result.collision = found.collision;
  return true;
}

}  // namespace graspkit
