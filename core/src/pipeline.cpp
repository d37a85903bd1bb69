#include "graspkit/core/pipeline.hpp"

#include <chrono>
#include <cmath>

#include "graspkit/core/did_you_mean.hpp"
#include "graspkit/core/param_binding.hpp"
#include "graspkit/core/plugin_error.hpp"
#include "graspkit/core/problem_config.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit {
namespace {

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
    {.name = "model", .type = ParamType::kString, .default_yaml = nullptr,
     .doc = "hand YAML (names the URDF, the finger chains, fingertips, servos), relative to the "
            "config"},
    {.name = "palm_xyz", .type = ParamType::kVector, .default_yaml = nullptr, .unit = "m",
     .doc = "position of the palm frame H in the object frame O"},
    {.name = "palm_rpy", .type = ParamType::kVector, .default_yaml = "[0, 0, 0]", .unit = "rad",
     .doc = "roll, pitch, yaw of H in O (fixed axes x, y, z): R_OH = Rz(yaw) Ry(pitch) Rx(roll)"},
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
                                      std::vector<StageInfo>& stages) {
  const std::string path = std::string("stages.") + spec.name;
  if (!node.IsMap()) config.fail(node, path, "expected {plugin: NAME, with: {...}}");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key != "plugin" && key != "with") {
      config.fail(it->first, path + "." + key,
                  "unknown key" + did_you_mean(key, {"plugin", "with"}) + "; known: plugin, with");
    }
  }
  const YAML::Node plugin_node = node["plugin"];
  if (!plugin_node.IsDefined() || !plugin_node.IsScalar()) {
    config.fail(node, path + ".plugin", "missing: the name of a " +
                                            std::string(spec.interface_name) + " plugin");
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
                  bind_params(info.params, with, config, path + ".with")};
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

// Every call into a plugin is guarded: an exception becomes an error naming the plugin.
template <class F>
auto guarded(const StageInfo& stage, F&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    throw PluginError(PluginError::Kind::kPluginThrew, "plugin '" + stage.plugin + "' (stage " +
                                                           stage.stage + ") threw: " + e.what());
  } catch (...) {
    throw PluginError(PluginError::Kind::kPluginThrew,
                      "plugin '" + stage.plugin + "' (stage " + stage.stage +
                          ") threw a non-standard exception");
  }
}

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& out, std::string stage)
      : out_(out), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageClock() {
    out_.push_back({stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
                                .count()});
  }

 private:
  std::vector<StageTiming>& out_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::vector<Eigen::Vector3d> fingertip_targets(const FingertipModel& tip, const ContactSet& contacts,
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
    if (name == "contacts") contacts_ = make_stage<ContactSelector>(config, loader, spec, node, stages_);
    if (name == "forces") forces_ = make_stage<ForceDistributor>(config, loader, spec, node, stages_);
    if (name == "index") index_ = make_stage<IndexEvaluator>(config, loader, spec, node, stages_);
    if (name == "ik") ik_ = make_stage<IkSolver>(config, loader, spec, node, stages_);
    if (name == "actuator") actuator_ = make_stage<Actuator>(config, loader, spec, node, stages_);
  }
  const YAML::Node hand = config.root()["hand"];
  const bool has_hand = hand.IsDefined() && !hand.IsNull();
  if (ik_ && !has_hand) {
    config.fail(stages["ik"], "stages.ik", "needs a hand: add hand: {model: ..., palm_xyz: ...}");
  }
  if (has_hand) {
    const Params params = bind_params(param_infos(kHandKeys), hand, config, "hand");
    hand_file_ = config.resolve_path(params.get_string("model"));
    try {
      hand_ = std::make_shared<const HandModel>(kinematics::load_hand(hand_file_).hand);
    } catch (const kinematics::HandLoadError& e) {
      config.fail(hand["model"], "hand.model", e.what());
    }
    const Eigen::Vector3d xyz = three(params, "palm_xyz", config, hand);
    const Eigen::Vector3d rpy = three(params, "palm_rpy", config, hand);
    palm_rpy_ = rpy;
    X_OH_ = Eigen::Translation3d(xyz) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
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
  {
    StageClock clock(result.timing, "contacts");
    result.selection = guarded(stage("contacts"), [&] { return contacts_->select(problem_); });
  }
  if (result.selection.status != StageStatus::kOk || result.selection.candidates.empty()) {
    result.reason = "contacts: " + (result.selection.reason.empty() ? std::string("no candidates")
                                                                     : result.selection.reason);
    return result;
  }
  result.contacts = result.selection.candidates.front();
  {
    StageClock clock(result.timing, "forces");
    result.forces = guarded(stage("forces"), [&] { return forces_->distribute(problem_, result.contacts); });
  }
  if (result.forces.status != StageStatus::kOk) {
    result.reason = "forces: " + result.forces.reason;
    return result;
  }
  {
    StageClock clock(result.timing, "targets");
    result.fingertip_targets_O = fingertip_targets(problem_.fingertip, result.contacts,
                                                   result.forces.normal_n, &result.deformation_m);
  }
  if (index_) {
    StageClock clock(result.timing, "index");
    result.index = guarded(stage("index"),
                           [&] { return index_->evaluate(problem_, result.contacts, result.forces); });
  }
  if (hand_) {
    result.hand_name = hand_->name;
    result.hand = hand_;
    result.hand_file = hand_file_;
    result.X_OH = X_OH_;
    result.palm_rpy = palm_rpy_;
    for (const FingerModel& f : hand_->fingers) result.joints_per_finger.push_back(f.joints.size());
  }
  if (ik_) {
    StageClock clock(result.timing, "ik");
    IkRequest request;
    request.hand = hand_;
    const Eigen::Isometry3d X_HO = X_OH_.inverse();
    for (const Eigen::Vector3d& p_OF : result.fingertip_targets_O) request.p_HF_targets.push_back(X_HO * p_OF);
    result.ik = guarded(stage("ik"), [&] { return ik_->solve(request); });
    if (result.ik->status != StageStatus::kOk) {
      result.reason = "ik: " + result.ik->reason;
      return result;
    }
  }
  result.feasible = true;
  return result;
}

}  // namespace graspkit
