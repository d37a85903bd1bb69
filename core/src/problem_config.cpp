#include "graspkit/core/problem_config.hpp"

#include <cmath>
#include <numbers>

#include "graspkit/core/did_you_mean.hpp"
#include "graspkit/core/param_binding.hpp"

namespace graspkit {
namespace {

// Defaults are the paper's (Sec. 6), so a config only states what differs from it.
constexpr ParamDecl kFingertipKeys[] = {
    {.name = "radius", .type = ParamType::kDouble, .default_yaml = "0.012", .unit = "m",
     .min = 1e-4, .max = 1.0, .doc = "radius r of the hemispherical soft fingertip"},
    {.name = "stiffness", .type = ParamType::kDouble, .default_yaml = "4.2e5", .unit = "N/m^2",
     .min = 1e-9, .doc = "k_e of the lumped contact model f_n = k_e dr^2 (Eq. 1)"},
};

constexpr ParamDecl kGraspKeys[] = {
    {.name = "friction", .type = ParamType::kDouble, .default_yaml = "0.5", .min = 0.0,
     .max = 10.0, .doc = "static friction coefficient mu_0 at the fingertips"},
    {.name = "f_max", .type = ParamType::kDouble, .default_yaml = "5.0", .unit = "N",
     .min = 1e-9, .doc = "largest normal force of one fingertip (servo torque limit)"},
    {.name = "phi", .type = ParamType::kDouble, .default_yaml = "0.25", .unit = "rad",
     .min = 1e-6, .max = std::numbers::pi / 2,
     .doc = "object rotation error range [-phi, phi] the index integrates over (Eq. 11)"},
    {.name = "contact_height", .type = ParamType::kDouble, .default_yaml = "0.0", .unit = "m",
     .doc = "z of every contact above the object's base, for planar methods"},
};

constexpr ParamDecl kObjectKeys[] = {
    {.name = "mass", .type = ParamType::kDouble, .default_yaml = "0.0", .unit = "kg", .min = 0.0,
     .doc = "object mass"},
};

constexpr ParamDecl kPrismKeys[] = {
    {.name = "height", .type = ParamType::kDouble, .default_yaml = nullptr, .unit = "m",
     .min = 1e-6, .doc = "prism height along +z from its base at z = 0"},
    {.name = "polygon", .type = ParamType::kMatrix, .default_yaml = nullptr, .unit = "m",
     .doc = "counter-clockwise convex cross-section vertices [[x, y], ...] in the object frame"},
};

const std::vector<std::string> kTopLevelKeys = {"plugin_paths", "fingertip", "grasp", "object",
                                                "stages"};

YAML::Node section(const YAML::Node& parent, const char* key) {
  return parent.IsMap() ? parent[key] : YAML::Node();
}

void read_prism(const Config& config, const YAML::Node& node, GraspProblem& problem) {
  const YAML::Node prism_node = section(node, "prism");
  if (!prism_node.IsDefined() || prism_node.IsNull()) return;
  std::vector<std::string> prism_children = {"prism"};
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      // object: may only hold mass and one shape.
      const std::string key = it->first.Scalar();
      if (key != "mass" && key != "prism") {
        config.fail(it->first, "object." + key,
                    "unknown key" + did_you_mean(key, {"mass", "prism"}) + "; known: mass, prism");
      }
    }
  }
  const Params prism = bind_params(param_infos(kPrismKeys), prism_node, config, "object.prism");
  problem.prism.height_m = prism.get_double("height");
  const YAML::Node polygon_node = prism_node["polygon"];
  const ParamMatrix& rows = prism.get_matrix("polygon");
  if (rows.size() < 3) config.fail(polygon_node, "object.prism.polygon", "needs at least 3 vertices");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != 2) {
      config.fail(polygon_node[i], "object.prism.polygon[" + std::to_string(i) + "]",
                  "a vertex is [x, y] (2 numbers), got " + std::to_string(rows[i].size()));
    }
    problem.prism.polygon_O_m.emplace_back(rows[i][0], rows[i][1]);
  }
  const auto& poly = problem.prism.polygon_O_m;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d b = poly[(i + 2) % poly.size()] - poly[(i + 1) % poly.size()];
    const double turn = a.x() * b.y() - a.y() * b.x();
    // Scale-aware: the turn is |a||b| sin(angle); below 1e-9 |a||b| the vertex is straight.
    if (turn <= 1e-9 * a.norm() * b.norm()) {
      config.fail(polygon_node[(i + 1) % poly.size()],
                  "object.prism.polygon[" + std::to_string((i + 1) % poly.size()) + "]",
                  "the polygon must be convex and counter-clockwise; it turns clockwise or "
                  "goes straight at this vertex");
    }
  }
}

}  // namespace

GraspProblem problem_from_config(const Config& config) {
  const YAML::Node& root = config.root();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end()) {
      config.fail(it->first, key,
                  "unknown section" + did_you_mean(key, kTopLevelKeys) +
                      "; known: plugin_paths, fingertip, grasp, object, stages");
    }
  }
  GraspProblem problem;
  const Params tip = bind_params(param_infos(kFingertipKeys), root["fingertip"], config, "fingertip");
  problem.fingertip.radius_m = tip.get_double("radius");
  problem.fingertip.stiffness_n_per_m2 = tip.get_double("stiffness");
  const Params grasp = bind_params(param_infos(kGraspKeys), root["grasp"], config, "grasp");
  problem.friction = grasp.get_double("friction");
  problem.f_max_n = grasp.get_double("f_max");
  problem.phi_rad = grasp.get_double("phi");
  problem.contact_height_m = grasp.get_double("contact_height");

  const YAML::Node object = root["object"];
  YAML::Node object_scalars(YAML::NodeType::Map);
  if (object.IsDefined() && !object.IsNull()) {
    if (!object.IsMap()) config.fail(object, "object", "expected a mapping (mass:, prism:)");
    if (object["mass"].IsDefined()) object_scalars["mass"] = object["mass"];
    read_prism(config, object, problem);
    if (!object["prism"].IsDefined()) {
      for (auto it = object.begin(); it != object.end(); ++it) {
        if (it->first.Scalar() != "mass") {
          config.fail(it->first, "object." + it->first.Scalar(),
                      "unknown key" + did_you_mean(it->first.Scalar(), {"mass", "prism"}) +
                          "; known: mass, prism");
        }
      }
    }
  }
  const Params object_params = bind_params(param_infos(kObjectKeys), object_scalars, config, "object");
  problem.object_mass_kg = object_params.get_double("mass");
  return problem;
}

std::vector<std::filesystem::path> plugin_paths_from_config(const Config& config) {
  std::vector<std::filesystem::path> paths;
  const YAML::Node node = config.root()["plugin_paths"];
  if (!node.IsDefined() || node.IsNull()) return paths;
  if (!node.IsSequence()) config.fail(node, "plugin_paths", "expected a list of folders");
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar()) {
      config.fail(node[i], "plugin_paths[" + std::to_string(i) + "]", "expected a folder path");
    }
    paths.push_back(config.resolve_path(node[i].Scalar()));
  }
  return paths;
}

}  // namespace graspkit
