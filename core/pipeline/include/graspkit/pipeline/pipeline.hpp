#pragma once
// The planning pipeline: contacts -> forces -> fingertip targets (Eq. 9) -> index.
// Built from a config: each stage's plugin is found, its `with:` block bound to the declared
// parameters, and an instance created. Running it is a pure function of the config.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"

namespace graspkit {

struct RankingStages;  // contact_ranking.hpp

struct StageInfo {
  std::string stage;   // "contacts", "forces", "index"
  std::string plugin;  // class name
  std::filesystem::path library;
  Params params;  // bound, defaults included
  // What the class declares it reports (IndexEvaluators, graspkit/plugin.hpp kOutputs); empty
  // when it declares nothing.
  std::vector<OutputInfo> outputs = {};
};

struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

struct PlanResult {
  GraspProblem problem;
  std::vector<StageInfo> stages;
  bool feasible = false;
  std::string reason;  // why infeasible; empty when feasible
  ContactSelection selection;
  ContactSet contacts;  // the candidate the plan used
  ForcePlan forces;
  std::vector<double> deformation_m;                 // dr_i = sqrt(n_i / k_e)
  std::vector<Eigen::Vector3d> fingertip_targets_O;  // Eq. 9, fingertip centres in O
  std::optional<IndexReport> index;
  // With a hand: the palm pose in O and the IK stage's result (joint targets per finger).
  std::string hand_name;
  std::shared_ptr<const HandModel> hand;  // for execution (ActuatorSetup)
  std::filesystem::path hand_file;        // the hand YAML (hand.model), absolute
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::Vector3d palm_rpy = Eigen::Vector3d::Zero();  // as configured: X_OH's rotation
  std::optional<IkResult> ik;
  std::optional<PalmSearchResult> palm_search;   // hand.palm_pose: auto
  std::optional<HandCollisionReport> collision;  // the hand at the joint targets vs the object
  std::vector<std::size_t> joints_per_finger;
  // Per finger, in O at the joint targets: each joint's origin, then the fingertip centre (for
  // plots and for checking the plan by eye).
  std::vector<std::vector<Eigen::Vector3d>> finger_points_O;
  std::vector<StageTiming> timing;
};

// Fingertip centre targets from forces (Eq. 9): p_OF = p_OC - (r - dr) n_hat, dr = sqrt(n/k_e).
std::vector<Eigen::Vector3d> fingertip_targets(const FingertipModel& tip,
                                               const ContactSet& contacts,
                                               const std::vector<double>& normal_n,
                                               std::vector<double>* deformation_m = nullptr);

class Pipeline {
 public:
  static const std::vector<std::string>& stage_names();

  Pipeline(const Config& config, const PluginLoader& loader);
  PlanResult plan() const;
  const GraspProblem& problem() const { return problem_; }
  // The optional `actuator` stage (null without one): built and validated, never run by plan().
  const std::shared_ptr<Actuator>& actuator() const { return actuator_; }

 private:
  GraspProblem problem_;
  std::vector<StageInfo> stages_;
  std::shared_ptr<ContactSelector> contacts_;
  std::shared_ptr<const RankingStages> ranking_;  // stages.contacts.rank; null for `fixed`
  std::shared_ptr<ForceDistributor> forces_;
  std::shared_ptr<IndexEvaluator> index_;
  std::shared_ptr<IkSolver> ik_;
  std::shared_ptr<const HandModel> hand_;
  std::filesystem::path hand_file_;
  std::shared_ptr<Actuator> actuator_;
  Eigen::Isometry3d X_OH_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d palm_rpy_ = Eigen::Vector3d::Zero();
  bool palm_auto_ = false;
  PalmSearchOptions palm_search_;
  SpatialPalmOptions spatial_palm_;  // grasp.model: spatial (palm_spatial.hpp)
  double palm_time_limit_s_ = 10.0;
  std::shared_ptr<const HandCollisionChecker> collision_;
};

// Loader options for a config: its plugin_paths plus the environment and default folders.
LoaderOptions loader_options(const Config& config);

}  // namespace graspkit
