#pragma once
// The host's side of contact selection: the SelectionContext a ContactSelector gets.
//
// Scoring (stages.contacts.rank): a ForceDistributor, then an IndexEvaluator, whose named scalar
// is the score (default pinv_polygon + contact_margin + psi). Reachability: with a hand and an ik
// stage, the fingertip targets of Eq. 9 (from the ranking distributor's normal forces) go to the
// IK solver in the palm frame, exactly as Pipeline::plan() does for the chosen grasp.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

#include "graspkit/config/config.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {

// stages.contacts.rank, read and checked: the stage nodes (given or the defaults) and the scalar.
struct RankingSpec {
  YAML::Node forces;  // {plugin: NAME, with: {...}}
  YAML::Node index;
  std::string scalar = "psi";
  // order: min (true, the least scalar ranks first) or max (false); unset: the index's declared
  // direction when `scalar` is its declared primary (OutputDecl::better), else max.
  std::optional<bool> minimize;
};

// Checks the keys of stages.contacts.rank (forces, index, scalar, order; all optional) and fills in
// the defaults: forces {plugin: pinv_polygon}, index {plugin: contact_margin, with: {samples: 0}}
// (no curves: they cost time and nothing ranks by them), scalar psi; for a spatial problem
// forces {plugin: min_force}, index {plugin: ferrari_canny}, scalar epsilon_l1.
RankingSpec ranking_spec(const Config& config, const YAML::Node& rank,
                         GraspModel model = GraspModel::kPlanar);

struct RankingStages {
  std::shared_ptr<ForceDistributor> forces;
  StageInfo forces_stage;
  std::shared_ptr<IndexEvaluator> index;
  StageInfo index_stage;
  std::string scalar = "psi";
  // order: min. Selectors rank larger scores first, so the score is then the scalar negated and
  // score_name says so ("-force_sum (order: min; ...)").
  bool minimize = false;
};

// With a collision checker, a reachable candidate must also be collision-free at its joint
// targets. With palm_auto the palm pose is searched per candidate (on palm_search's grid, which
// the pipeline makes coarser than the final search's: selection checks many candidates).
struct ReachabilityStages {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<IkSolver> ik;
  StageInfo ik_stage;
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  std::shared_ptr<const HandCollisionChecker> collision;
  bool palm_auto = false;
  PalmSearchOptions palm_search;
  SpatialPalmOptions spatial_palm;           // spatial problems
  std::shared_ptr<PalmSearchBudget> budget;  // spatial problems; null: no limit
};

// Either pointer may be null (then that part of the context is empty). The returned functions
// hold shared_ptr copies of the stages, so they stay valid however long the context lives.
SelectionContext make_selection_context(const GraspProblem& problem,
                                        std::shared_ptr<const RankingStages> ranking,
                                        std::shared_ptr<const ReachabilityStages> reach);

}  // namespace graspkit
