#pragma once
// The spatial palm search inside Pipeline::plan(), after the forces: search the palm pose for
// the plan's fingertip targets; when the search assigns the contacts to the fingers in another
// order than the selector's, put the contacts in finger order (contact i is for finger i) and
// plan their forces again, then solve IK and check collisions at the chosen pose with the new
// targets. Fills result.palm_search, X_OH, palm_rpy, ik, collision; on failure result.reason.
#include <memory>

#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {

struct SpatialPalmStages {
  std::shared_ptr<const HandModel> hand;
  IkSolver* ik = nullptr;
  StageInfo ik_stage;
  ForceDistributor* forces = nullptr;
  StageInfo forces_stage;
  const HandCollisionChecker* collision = nullptr;
  SpatialPalmOptions options;
};

// false (with result.reason) when no pose is found or the reordered plan fails.
bool place_spatial_palm(const GraspProblem& problem, const SpatialPalmStages& stages,
                        PalmSearchBudget* budget, PlanResult& result);

}  // namespace graspkit
