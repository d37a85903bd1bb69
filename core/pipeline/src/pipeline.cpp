#include "graspkit/pipeline/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <variant>

#include "graspkit/config/problem_config.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/host/stage_guard.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/pipeline/contact_ranking.hpp"
#include "graspkit/pipeline/palm_spatial_plan.hpp"
#include "graspkit/pipeline/result_checks.hpp"
#include "graspkit/util/did_you_mean.hpp"

namespace graspkit {
namespace {

// The selector's reachability checks (whether, not where): a pose is skipped without FCL when a
// distal link leaves its fingertip into its contact's surface steeper than 30 deg below the
// tangent plane (SpatialPalmOptions::outward_min_cos), and the stand-offs are 20 mm apart, not
// the final search's 10 mm. Measured on the five YCB scans (docs/spatial.md, "Reaching"): the same
// tuples are found reachable with 20 mm as with 10 mm, in a third less CPU; 30 mm, or 6 rolls
// instead of 12, lose reachable tuples of the cracker box and the mustard bottle.
constexpr double kSelectorOutwardMinCos = -0.5;
constexpr double kSelectorStandoffStepM = 0.02;

struct StageSpec {
  const char* name;
  const char* interface_name;
  bool required;
};

// Stages in the order they run; the actuator is only built (validated): execution.cpp runs it.
constexpr StageSpec kStages[] = {
    {"contacts", ContactSelector::kInterfaceName, true},
    {"forces", ForceDistributor::kInterfaceName, true},
    {"index", IndexEvaluator::kInterfaceName, false},
    {"ik", IkSolver::kInterfaceName, false},
    {"actuator", Actuator::kInterfaceName, false},
};

constexpr ParamDecl kHandKeys[] = {
    {.name = "model",
     .type = ParamType::kString,
     .default_yaml = nullptr,
     .doc = "hand YAML (names the URDF, the finger chains, fingertips, servos), relative to the "
            "config"},
    {.name = "palm_pose",
     .type = ParamType::kString,
     .default_yaml = "fixed",
     .choices = "fixed|auto",
     .doc = "fixed: palm_xyz and palm_rpy; auto: search palm yaw and height (docs/hand.md)"},
    {.name = "palm_xyz",
     .type = ParamType::kVector,
     .default_yaml = "[]",
     .unit = "m",
     .doc = "position of the palm frame H in the object frame O (palm_pose: fixed)"},
    {.name = "palm_rpy",
     .type = ParamType::kVector,
     .default_yaml = "[0, 0, 0]",
     .unit = "rad",
     .doc = "roll, pitch, yaw of H in O (fixed axes x, y, z): R_OH = Rz(yaw) Ry(pitch) Rx(roll)"},
    {.name = "search_yaw_step",
     .type = ParamType::kDouble,
     .default_yaml = "0.0872664626",
     .unit = "rad",
     .min = 1e-3,
     .max = 6.2832,
     .doc = "palm_pose auto: yaw grid step over [-pi, pi)"},
    {.name = "search_height",
     .type = ParamType::kVector,
     .default_yaml = "[0.05, 0.25]",
     .unit = "m",
     .doc = "palm_pose auto: [lowest, highest] palm origin above z = 0 of O"},
    {.name = "search_height_step",
     .type = ParamType::kDouble,
     .default_yaml = "0.0025",
     .unit = "m",
     .min = 1e-4,
     .max = 1.0,
     .doc = "palm_pose auto: height grid step"},
    {.name = "search_directions",
     .type = ParamType::kInt,
     .default_yaml = "48",
     .min = 1,
     .max = 10000,
     .doc = "palm_pose auto, spatial: approach directions (Fibonacci points on the sphere)"},
    {.name = "search_rolls",
     .type = ParamType::kInt,
     .default_yaml = "12",
     .min = 1,
     .max = 3600,
     .doc = "palm_pose auto, spatial: palm roll steps about the approach over [0, 2 pi)"},
    {.name = "search_standoff",
     .type = ParamType::kVector,
     .default_yaml = "[0.0, 0.15]",
     .unit = "m",
     .doc = "palm_pose auto, spatial: [least, most] palm origin to the targets' centroid along "
            "the approach"},
    {.name = "search_standoff_step",
     .type = ParamType::kDouble,
     .default_yaml = "0.01",
     .unit = "m",
     .min = 1e-4,
     .max = 1.0,
     .doc = "palm_pose auto, spatial: stand-off step of the coarse pass"},
    {.name = "search_refinements",
     .type = ParamType::kInt,
     .default_yaml = "2",
     .min = 0,
     .max = 10,
     .doc = "palm_pose auto, spatial: fine passes around the best pose, each halving the steps"},
    {.name = "search_joint_margin",
     .type = ParamType::kDouble,
     .default_yaml = "0.02",
     .unit = "rad",
     .min = 0.0,
     .max = 1.0,
     .doc = "palm_pose auto, spatial: least distance of every joint to its limits"},
    {.name = "search_time_limit",
     .type = ParamType::kDouble,
     .default_yaml = "10",
     .unit = "s",
     .min = 0.0,
     .max = 1e6,
     .doc = "palm_pose auto, spatial: budget of all palm searches of one plan; the best so far "
            "when it ends"},
    {.name = "clearance",
     .type = ParamType::kDouble,
     .default_yaml = "0.0005",
     .unit = "m",
     .min = 0.0,
     .max = 0.1,
     .doc = "smallest gap between the object and any link but the fingertips"},
    {.name = "support_plane",
     .type = ParamType::kBool,
     .default_yaml = "true",
     .doc = "the object stands on a table at z = 0 of O: no link may go below it"},
};

Eigen::Vector3d three(const Params& params, const char* key, const Config& config,
                      const YAML::Node& node) {
  const std::vector<double>& v = params.get_vector(key);
  if (v.size() != 3) config.fail(node[key], std::string("hand.") + key, "needs 3 numbers");
  return {v[0], v[1], v[2]};
}

template <class Interface>
std::shared_ptr<Interface> make_stage(const Config& config, const PluginLoader& loader,
                                      const StageSpec& spec, const YAML::Node& node,
                                      std::vector<StageInfo>& stages,
                                      const std::map<std::string, double>& host_values = {}) {
  const std::string path = std::string("stages.") + spec.name;
  if (!node.IsMap()) config.fail(node, path, "expected {plugin: NAME, with: {...}}");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    // The contacts stage also takes `rank:` (contact_ranking.hpp).
    const bool rank = key == "rank" && std::string(spec.name) == "contacts";
    if (key != "plugin" && key != "with" && !rank) {
      config.fail(it->first, path + "." + key,
                  "unknown key" + did_you_mean(key, {"plugin", "with"}) + "; known: plugin, with" +
                      (std::string(spec.name) == "contacts" ? ", rank" : ""));
    }
  }
  const YAML::Node plugin_node = node["plugin"];
  if (!plugin_node.IsDefined() || !plugin_node.IsScalar()) {
    config.fail(node, path + ".plugin",
                "missing: the name of a " + std::string(spec.interface_name) + " plugin");
  }
  const std::string name = plugin_node.Scalar();
  const std::string at = config.where(plugin_node, path + ".plugin") + ": " + path + ".plugin: ";
  ClassInfo info;
  try {
    info = loader.load_class(name);
  } catch (const PluginError& e) {
    throw PluginError(e.kind(), at + e.what());
  }
  if (info.interface_name != spec.interface_name) {
    std::vector<std::string> fitting;
    for (const ClassListing& c : loader.list()) {
      if (c.info.interface_name == spec.interface_name) fitting.push_back(c.info.name);
    }
    std::string options;
    for (const auto& f : fitting) options += (options.empty() ? "" : ", ") + f;
    throw PluginError(PluginError::Kind::kInterfaceMismatch,
                      at + "'" + name + "' is a " + info.interface_name + ", but stage '" +
                          spec.name + "' needs a " + spec.interface_name +
                          (options.empty() ? "" : " (available: " + options + ")"));
  }
  const YAML::Node with = node["with"];
  StageInfo stage{spec.name, name, loader.find(name).library_path,
                  bind_params(info.params, with, config, path + ".with"), info.outputs};
  // Values only the host knows (the hand's span for the surface selector): set where the plugin
  // declares the parameter and it is left at its "from the host" value, -1.
  for (const auto& [key, value] : host_values) {
    const auto it = stage.params.values().find(key);
    if (it == stage.params.values().end()) continue;
    if (const double* v = std::get_if<double>(&it->second); v && *v < 0.0) {
      stage.params.set(key, value);
    }
  }
  std::shared_ptr<Interface> instance;
  try {
    instance = loader.create<Interface>(name, stage.params);
  } catch (const ParamError& e) {
    const std::string key_path = path + ".with." + e.key();
    const YAML::Node value = with.IsMap() ? with[e.key()] : YAML::Node();
    config.fail(value.IsDefined() ? value : node, key_path, e.what());
  } catch (const PluginError& e) {
    throw PluginError(e.kind(), at + e.what());
  }
  stages.push_back(std::move(stage));
  return instance;
}

// The object's surface for collision checks: its mesh, or the prism's.
geometry::TriangleMesh object_surface(const GraspProblem& problem) {
  geometry::TriangleMesh mesh;
  if (!problem.mesh.triangles.empty()) {
    mesh.vertices_m = problem.mesh.vertices_O_m;
    mesh.triangles = problem.mesh.triangles;
    return mesh;
  }
  return geometry::prism_mesh(problem.prism.polygon_O_m, problem.prism.height_m);
}

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& out, std::string stage)
      : out_(out), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageClock() {
    out_.push_back(
        {stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()});
  }

 private:
  std::vector<StageTiming>& out_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

// One entry per stage: a stage run again (the next candidate) adds its time to the first entry.
void merge_timings(std::vector<StageTiming>& timing) {
  std::vector<StageTiming> merged;
  for (const StageTiming& t : timing) {
    auto it = std::find_if(merged.begin(), merged.end(),
                           [&](const StageTiming& m) { return m.stage == t.stage; });
    if (it == merged.end()) {
      merged.push_back(t);
    } else {
      it->seconds += t.seconds;
    }
  }
  timing = std::move(merged);
}

// The ranking stages of a selector (contact_ranking.hpp), built like any stage; `fixed` takes its
// contacts verbatim and ranks nothing, so it gets them only when `rank:` is written.
std::shared_ptr<const RankingStages> make_ranking(const Config& config, const PluginLoader& loader,
                                                  const YAML::Node& contacts,
                                                  std::vector<StageInfo>& stages,
                                                  GraspModel model) {
  const YAML::Node rank = contacts["rank"];
  if (contacts["plugin"].Scalar() == "fixed" && !rank.IsDefined()) return nullptr;
  const RankingSpec spec = ranking_spec(config, rank, model);
  auto ranking = std::make_shared<RankingStages>();
  constexpr StageSpec kForces{"contacts.rank.forces", ForceDistributor::kInterfaceName, true};
  constexpr StageSpec kIndex{"contacts.rank.index", IndexEvaluator::kInterfaceName, true};
  ranking->forces = make_stage<ForceDistributor>(config, loader, kForces, spec.forces, stages);
  ranking->forces_stage = stages.back();
  ranking->index = make_stage<IndexEvaluator>(config, loader, kIndex, spec.index, stages);
  ranking->index_stage = stages.back();
  ranking->scalar = spec.scalar;
  // Without an explicit order, the direction the index declares for the scalar, when it is the
  // declared primary (a smaller-is-better primary then ranks least first without `order: min`).
  const OutputInfo* primary = primary_output(ranking->index_stage.outputs);
  ranking->minimize = spec.minimize.value_or(primary && primary->name == spec.scalar &&
                                             primary->better == Better::kSmaller);
  return ranking;
}

// The IK stage's result against the plan's fingertip targets seen from its palm pose; on a
// violation the plan fails (IK status failed, the reason naming the plugin) and it is returned.
std::string check_ik_stage_result(const StageInfo& ik_stage, PlanResult& result) {
  IkRequest request;
  request.hand = result.hand;
  const Eigen::Isometry3d X_HO = result.X_OH.inverse();
  for (const Eigen::Vector3d& p_OF : result.fingertip_targets_O)
    request.p_HF_targets.push_back(X_HO * p_OF);
  const std::string bad = check_ik_result(request, *result.ik, stage_reach_tolerance(ik_stage));
  if (bad.empty()) return bad;
  result.ik->status = StageStatus::kFailed;
  result.ik->reason = result.reason = plugin_violation(ik_stage, bad);
  return result.reason;
}

}  // namespace

std::vector<Eigen::Vector3d> fingertip_targets(const FingertipModel& tip,
                                               const ContactSet& contacts,
                                               const std::vector<double>& normal_n,
                                               std::vector<double>* deformation_m) {
  std::vector<Eigen::Vector3d> targets;
  if (deformation_m) deformation_m->clear();
  for (std::size_t i = 0; i < contacts.contacts.size() && i < normal_n.size(); ++i) {
    const double dr = std::sqrt(std::max(0.0, normal_n[i]) / tip.stiffness_n_per_m2);
    const Contact& c = contacts.contacts[i];
    targets.push_back(c.p_OC - (tip.radius_m - dr) * c.n_hat_O);
    if (deformation_m) deformation_m->push_back(dr);
  }
  return targets;
}

const std::vector<std::string>& Pipeline::stage_names() {
  static const std::vector<std::string> names = {"contacts", "forces", "index", "ik", "actuator"};
  return names;
}

LoaderOptions loader_options(const Config& config) {
  LoaderOptions options;
  options.config_paths = plugin_paths_from_config(config);
  return options;
}

Pipeline::Pipeline(const Config& config, const PluginLoader& loader)
    : problem_(problem_from_config(config)) {
  const YAML::Node stages = config.root()["stages"];
  if (!stages.IsDefined() || stages.IsNull()) {
    config.fail(stages, "stages", "missing: the pipeline needs at least contacts: and forces:");
  }
  if (!stages.IsMap()) config.fail(stages, "stages", "expected a mapping of stage: {plugin, with}");
  for (auto it = stages.begin(); it != stages.end(); ++it) {
    const std::string key = it->first.Scalar();
    const auto& names = stage_names();
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      config.fail(it->first, "stages." + key,
                  "unknown stage" + did_you_mean(key, names) +
                      "; known: contacts, forces, index, ik, actuator");
    }
  }
  // The hand is loaded before the stages: the contacts stage may take its span (below).
  const YAML::Node hand = config.root()["hand"];
  const bool has_hand = hand.IsDefined() && !hand.IsNull();
  std::optional<Params> hand_params;
  std::optional<kinematics::HandLoadResult> loaded;
  std::map<std::string, double> hand_values;
  if (has_hand) {
    hand_params = bind_params(param_infos(kHandKeys), hand, config, "hand");
    hand_file_ = config.resolve_path(hand_params->get_string("model"));
    try {
      loaded = kinematics::load_hand(hand_file_);
    } catch (const kinematics::HandLoadError& e) {
      config.fail(hand["model"], "hand.model", e.what());
    }
    // Reach spheres with the palm search's default slack, at least the IK stage's
    // reach_tolerance when it is given (the span test must not drop what IK would accept).
    double slack = PalmSearchOptions{}.reach_slack_m;
    // yaml-cpp: a missing key is an invalid node that only IsDefined() may be asked about.
    const YAML::Node ik = stages["ik"];
    if (ik.IsDefined() && ik.IsMap() && ik["with"].IsDefined() && ik["with"].IsMap()) {
      const YAML::Node t = ik["with"][kinematics::kReachToleranceParam.name];
      if (t.IsDefined() && t.IsScalar()) {
        try {
          slack = std::max(slack, t.as<double>());
        } catch (const YAML::Exception&) {  // the IK stage's own binding reports it
        }
      }
    }
    const HandSpan span = hand_span_bounds(loaded->hand, slack);
    hand_values = {{"hand_span", span.span_m}, {"hand_reach", span.reach_m}};
  }
  for (const StageSpec& spec : kStages) {
    const YAML::Node node = stages[spec.name];
    if (!node.IsDefined() || node.IsNull()) {
      if (spec.required) {
        config.fail(stages, std::string("stages.") + spec.name,
                    std::string("missing required stage (a ") + spec.interface_name + " plugin)");
      }
      continue;
    }
    const std::string name = spec.name;
    if (name == "contacts") {
      contacts_ = make_stage<ContactSelector>(config, loader, spec, node, stages_, hand_values);
      ranking_ = make_ranking(config, loader, node, stages_, problem_.model);
    }
    if (name == "forces")
      forces_ = make_stage<ForceDistributor>(config, loader, spec, node, stages_);
    if (name == "index") index_ = make_stage<IndexEvaluator>(config, loader, spec, node, stages_);
    if (name == "ik") ik_ = make_stage<IkSolver>(config, loader, spec, node, stages_);
    if (name == "actuator") actuator_ = make_stage<Actuator>(config, loader, spec, node, stages_);
  }
  if (ik_ && !has_hand) {
    config.fail(stages["ik"], "stages.ik", "needs a hand: add hand: {model: ..., palm_xyz: ...}");
  }
  if (has_hand) {
    const Params& params = *hand_params;
    hand_ = std::make_shared<const HandModel>(loaded->hand);
    palm_auto_ = params.get_string("palm_pose") == "auto";
    if (palm_auto_) {
      if (!ik_) config.fail(hand["palm_pose"], "hand.palm_pose", "auto needs an ik stage");
      if (hand["palm_xyz"].IsDefined() && !hand["palm_xyz"].IsNull()) {
        config.fail(hand["palm_xyz"], "hand.palm_xyz",
                    "is searched with palm_pose: auto; remove it");
      }
      const std::vector<double>& h = params.get_vector("search_height");
      if (h.size() != 2 || !(h[0] < h[1])) {
        config.fail(hand["search_height"], "hand.search_height",
                    "needs [lowest, highest], lowest < highest");
      }
      palm_search_.yaw_step_rad = params.get_double("search_yaw_step");
      palm_search_.height_min_m = h[0];
      palm_search_.height_max_m = h[1];
      palm_search_.height_step_m = params.get_double("search_height_step");
      const std::vector<double>& s = params.get_vector("search_standoff");
      if (s.size() != 2 || !(s[0] <= s[1])) {
        config.fail(hand["search_standoff"], "hand.search_standoff",
                    "needs [least, most], least <= most");
      }
      spatial_palm_.directions = static_cast<int>(params.get_int("search_directions"));
      spatial_palm_.rolls = static_cast<int>(params.get_int("search_rolls"));
      spatial_palm_.standoff_min_m = s[0];
      spatial_palm_.standoff_max_m = s[1];
      spatial_palm_.standoff_step_m = params.get_double("search_standoff_step");
      spatial_palm_.refinements = static_cast<int>(params.get_int("search_refinements"));
      spatial_palm_.joint_margin_min_rad = params.get_double("search_joint_margin");
      palm_time_limit_s_ = params.get_double("search_time_limit");
      // The final search checks every pose that passes IK and the margin, best margin first
      // (on the box the 700 best collide); the selector's checks are capped (below).
      spatial_palm_.max_collision_checks = std::numeric_limits<std::size_t>::max();
      // The search's reach prefilter must not skip a pose the IK stage accepts: its slack is at
      // least the IK stage's reach_tolerance (kinematics::kReachToleranceParam).
      for (const StageInfo& s : stages_) {
        const auto tolerance = s.params.values().find(kinematics::kReachToleranceParam.name);
        if (s.stage != "ik" || tolerance == s.params.values().end()) continue;
        if (const double* t = std::get_if<double>(&tolerance->second)) {
          palm_search_.reach_slack_m = std::max(palm_search_.reach_slack_m, *t);
          spatial_palm_.reach_slack_m = palm_search_.reach_slack_m;
        }
      }
    } else {
      if (!hand["palm_xyz"].IsDefined() || hand["palm_xyz"].IsNull()) {
        config.fail(hand, "hand.palm_xyz", "missing: the palm position (or palm_pose: auto)");
      }
      const Eigen::Vector3d xyz = three(params, "palm_xyz", config, hand);
      const Eigen::Vector3d rpy = three(params, "palm_rpy", config, hand);
      palm_rpy_ = rpy;
      X_OH_ = Eigen::Translation3d(xyz) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
    }
    HandCollisionOptions collision;
    collision.clearance_m = params.get_double("clearance");
    collision.support_plane = params.get_bool("support_plane");
    collision_ =
        std::make_shared<const HandCollisionChecker>(*loaded, object_surface(problem_), collision);
  }
}

PlanResult Pipeline::plan() const {
  PlanResult result;
  result.problem = problem_;
  result.stages = stages_;
  auto stage = [&](const char* name) -> const StageInfo& {
    return *std::find_if(stages_.begin(), stages_.end(),
                         [&](const StageInfo& s) { return s.stage == name; });
  };
  const bool spatial_palm = palm_auto_ && ik_ && problem_.model == GraspModel::kSpatial;
  const auto palm_budget =
      spatial_palm ? std::make_shared<PalmSearchBudget>(palm_time_limit_s_) : nullptr;
  {
    StageClock clock(result.timing, "contacts");
    std::shared_ptr<ReachabilityStages> reach;
    if (hand_) {
      reach = std::make_shared<ReachabilityStages>();
      reach->hand = hand_;
      reach->ik = ik_;
      if (ik_) reach->ik_stage = stage("ik");
      reach->X_OH = palm_auto_ ? palm_down_pose({0, 0, 0.15}, 0.0) : X_OH_;
      reach->collision = collision_;
      reach->palm_auto = palm_auto_;
      // Per candidate: 15 deg x 1 cm (12 x 21 poses), a sixth of the final search's grid cost.
      reach->palm_search = palm_search_;
      reach->palm_search.yaw_step_rad = std::max(palm_search_.yaw_step_rad, 0.2617993877991494);
      reach->palm_search.height_step_m = std::max(palm_search_.height_step_m, 0.01);
      reach->spatial_palm = spatial_palm_;
      reach->spatial_palm.stop_at_first = true;  // is the tuple reachable; the pose comes later
      reach->spatial_palm.max_collision_checks = 8;
      reach->spatial_palm.outward_min_cos = kSelectorOutwardMinCos;
      reach->spatial_palm.standoff_step_m =
          std::max(spatial_palm_.standoff_step_m, kSelectorStandoffStepM);
      reach->budget = palm_budget;
    }
    const SelectionContext context = make_selection_context(problem_, ranking_, reach);
    result.selection =
        guarded(stage("contacts"), [&] { return contacts_->select(problem_, context); });
  }
  if (result.selection.status != StageStatus::kOk || result.selection.candidates.empty()) {
    result.reason = "contacts: " + (result.selection.reason.empty() ? std::string("no candidates")
                                                                    : result.selection.reason);
    return result;
  }
  result.contacts = result.selection.candidates.front();
  // Each stage's result is checked against its contract before anything uses it
  // (result_checks.hpp): a violation fails the plan, naming the plugin.
  const std::size_t hand_fingers = hand_ ? hand_->fingers.size() : 0;
  if (const std::string bad = check_contact_selection(problem_, result.selection, hand_fingers);
      !bad.empty()) {
    result.selection.status = StageStatus::kFailed;
    result.selection.reason = result.reason = plugin_violation(stage("contacts"), bad);
    return result;
  }
  // With the spatial palm search, a candidate the selector found reachable (with the ranking
  // distributor's forces) can still fail the final search with the plan's forces (other fingertip
  // depths, so other link positions); the next candidate is then tried, in the selector's order.
  std::string first_failure;
  for (std::size_t cand = 0;; ++cand) {
    if (cand > 0) {
      result.contacts = result.selection.candidates[cand];
      result.palm_search.reset();
    }
    {
      StageClock clock(result.timing, "forces");
      result.forces =
          guarded(stage("forces"), [&] { return forces_->distribute(problem_, result.contacts); });
    }
    if (result.forces.status != StageStatus::kOk) {
      result.reason = "forces: " + result.forces.reason;
      return result;
    }
    if (const std::string bad = check_force_plan(problem_, result.contacts, result.forces);
        !bad.empty()) {
      result.forces.status = StageStatus::kFailed;
      result.forces.reason = result.reason = plugin_violation(stage("forces"), bad);
      return result;
    }
    {
      StageClock clock(result.timing, "targets");
      result.fingertip_targets_O = fingertip_targets(problem_.fingertip, result.contacts,
                                                     result.forces.normal_n, &result.deformation_m);
    }
    if (!spatial_palm) break;
    // Before the index: the search may put the contacts in finger order.
    bool placed = false;
    {
      StageClock clock(result.timing, "ik");
      const SpatialPalmStages palm{hand_,           ik_.get(),        stage("ik"),  forces_.get(),
                                   stage("forces"), collision_.get(), spatial_palm_};
      // The final search has a budget of its own, so a long selection leaves it time.
      PalmSearchBudget final_budget(palm_time_limit_s_);
      placed = place_spatial_palm(problem_, palm, &final_budget, result);
    }
    if (placed) {
      if (cand > 0) {
        std::string& why = result.palm_search->reason;
        why += fmt::format("{}candidate {} of {} (the better ones failed the final search: {})",
                           why.empty() ? "" : "; ", cand + 1, result.selection.candidates.size(),
                           first_failure);
      }
      break;
    }
    if (cand == 0) first_failure = result.reason;
    if (cand + 1 >= result.selection.candidates.size()) {
      if (cand > 0) {
        result.reason = fmt::format("{} (and the {} further candidates)", first_failure, cand);
      }
      merge_timings(result.timing);
      return result;
    }
  }
  merge_timings(result.timing);
  if (index_) {
    StageClock clock(result.timing, "index");
    result.index = guarded(
        stage("index"), [&] { return index_->evaluate(problem_, result.contacts, result.forces); });
  }
  if (result.index && result.index->status == StageStatus::kOk) {
    if (const std::string bad =
            check_index_report(result.contacts, *result.index, stage("index").outputs);
        !bad.empty()) {
      result.index->status = StageStatus::kFailed;
      result.index->reason = result.reason = plugin_violation(stage("index"), bad);
      return result;
    }
  }
  if (hand_) {
    result.hand_name = hand_->name;
    result.hand = hand_;
    result.hand_file = hand_file_;
    if (!spatial_palm) {
      result.X_OH = X_OH_;
      result.palm_rpy = palm_rpy_;
    }
    for (const FingerModel& f : hand_->fingers) result.joints_per_finger.push_back(f.joints.size());
  }
  if (spatial_palm) {
    // placed above
  } else if (ik_ && palm_auto_) {
    StageClock clock(result.timing, "ik");
    result.palm_search = guarded(stage("ik"), [&] {
      return search_palm_pose(hand_, *ik_, *collision_, result.fingertip_targets_O,
                              result.deformation_m, palm_search_);
    });
    if (!result.palm_search->found) {
      result.reason = "palm: " + result.palm_search->reason;
      return result;
    }
    result.X_OH = result.palm_search->X_OH;
    result.palm_rpy = result.palm_search->rpy;
    result.ik = result.palm_search->ik;
    result.collision = result.palm_search->collision;
    if (!check_ik_stage_result(stage("ik"), result).empty()) return result;
  } else if (ik_) {
    {
      StageClock clock(result.timing, "ik");
      IkRequest request;
      request.hand = hand_;
      const Eigen::Isometry3d X_HO = X_OH_.inverse();
      for (const Eigen::Vector3d& p_OF : result.fingertip_targets_O)
        request.p_HF_targets.push_back(X_HO * p_OF);
      result.ik = guarded(stage("ik"), [&] { return ik_->solve(request); });
    }
    if (result.ik->status != StageStatus::kOk) {
      result.reason = "ik: " + result.ik->reason;
      return result;
    }
    if (!check_ik_stage_result(stage("ik"), result).empty()) return result;
    StageClock clock(result.timing, "collision");
    result.collision = collision_->check(X_OH_, result.ik->q_rad, result.deformation_m);
    if (!result.collision->collision_free) {
      result.reason = "collision: " + result.collision->reason;
      return result;
    }
  }
  if (result.ik) {
    for (std::size_t f = 0; f < hand_->fingers.size(); ++f) {
      const FingerModel& finger = hand_->fingers[f];
      const kinematics::FingerPose pose = kinematics::forward_kinematics(
          finger, std::span<const double>(result.ik->q_rad)
                      .subspan(kinematics::joint_offset(*hand_, f), finger.joints.size()));
      std::vector<Eigen::Vector3d> points;
      for (const Eigen::Isometry3d& X_HJ : pose.X_HJ)
        points.push_back(result.X_OH * X_HJ.translation());
      points.push_back(result.X_OH * pose.p_HF);
      result.finger_points_O.push_back(std::move(points));
    }
  }
  result.feasible = true;
  return result;
}

}  // namespace graspkit
