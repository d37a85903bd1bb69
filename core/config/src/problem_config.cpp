#include "graspkit/config/problem_config.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <spdlog/spdlog.h>

#include "graspkit/util/did_you_mean.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"
#include "graspkit/simulation/mass_properties.hpp"
#include "polygon_winding.hpp"

namespace graspkit {
namespace {

// Defaults are the paper's (Sec. 6), so a config only states what differs from it.
constexpr ParamDecl kFingertipKeys[] = {
    {.name = "radius",
     .type = ParamType::kDouble,
     .default_yaml = "0.012",
     .unit = "m",
     .min = 1e-4,
     .max = 1.0,
     .doc = "radius r of the hemispherical soft fingertip"},
    {.name = "stiffness",
     .type = ParamType::kDouble,
     .default_yaml = "4.2e5",
     .unit = "N/m^2",
     .min = 1e-9,
     .doc = "k_e of the lumped contact model f_n = k_e dr^2 (Eq. 1)"},
};

constexpr ParamDecl kGraspKeys[] = {
    {.name = "friction",
     .type = ParamType::kDouble,
     .default_yaml = "0.5",
     .min = 0.0,
     .max = 10.0,
     .doc = "static friction coefficient mu_0 at the fingertips"},
    {.name = "f_max",
     .type = ParamType::kDouble,
     .default_yaml = "5.0",
     .unit = "N",
     .min = 1e-9,
     .doc = "largest normal force of one fingertip (servo torque limit)"},
    {.name = "phi",
     .type = ParamType::kDouble,
     .default_yaml = "0.25",
     .unit = "rad",
     .min = 1e-6,
     .max = std::numbers::pi / 2,
     .doc = "object rotation error range [-phi, phi] the index integrates over (Eq. 11)"},
    {.name = "contact_height",
     .type = ParamType::kDouble,
     .default_yaml = "0.0",
     .unit = "m",
     .doc = "z of every contact above the object's base, for planar methods"},
    {.name = "model",
     .type = ParamType::kString,
     .default_yaml = "planar",
     .choices = "planar|spatial",
     .doc = "planar: the paper's cross-section problem; spatial: contacts in 3-D, soft-finger "
            "contacts, gravity (docs/spatial.md)"},
};

// Keys of grasp: that only a spatial problem reads (model: spatial). Bound separately so that a
// planar config that sets one is told it has no effect there.
constexpr ParamDecl kSpatialGraspKeys[] = {
    {.name = "gravity",
     .type = ParamType::kVector,
     .default_yaml = "[0, 0, -9.81]",
     .unit = "m/s^2",
     .doc = "acceleration of gravity in the object frame; [0, 0, 0] plans internal forces only"},
    {.name = "torsion",
     .type = ParamType::kString,
     .default_yaml = "soft",
     .choices = "none|soft",
     .doc = "none: point contacts with friction; soft: each fingertip also resists a moment "
            "about its normal, limited by its pressed disc"},
};

// grasp.rotation_axes is a list of axis names (x, y, z) or 3-vectors, so it is read by hand.
constexpr const char* kRotationAxesKey = "rotation_axes";

constexpr ParamDecl kObjectKeys[] = {
    {.name = "mass",
     .type = ParamType::kDouble,
     .default_yaml = "0.0",
     .unit = "kg",
     .min = 0.0,
     .doc = "object mass"},
};

constexpr ParamDecl kPrismKeys[] = {
    {.name = "height",
     .type = ParamType::kDouble,
     .default_yaml = nullptr,
     .unit = "m",
     .min = 1e-6,
     .doc = "prism height along +z from its base at z = 0"},
    {.name = "polygon",
     .type = ParamType::kMatrix,
     .default_yaml = nullptr,
     .unit = "m",
     .doc = "counter-clockwise convex cross-section vertices [[x, y], ...] in the object frame"},
};

constexpr ParamDecl kMeshKeys[] = {
    {.name = "file",
     .type = ParamType::kString,
     .default_yaml = nullptr,
     .doc = "mesh file (STL, OBJ, PLY, ... anything assimp reads), relative to the config"},
    {.name = "scale",
     .type = ParamType::kDouble,
     .default_yaml = "1.0",
     .min = 1e-9,
     .doc = "factor from the file's units to metres"},
    {.name = "xyz",
     .type = ParamType::kVector,
     .default_yaml = "[0, 0, 0]",
     .unit = "m",
     .doc = "position of the mesh frame in the object frame (after scaling)"},
    {.name = "rpy",
     .type = ParamType::kVector,
     .default_yaml = "[0, 0, 0]",
     .unit = "rad",
     .doc = "roll, pitch, yaw of the mesh frame in the object frame (fixed axes x, y, z)"},
    {.name = "outline_tolerance",
     .type = ParamType::kDouble,
     .default_yaml = "0.0005",
     .unit = "m",
     .min = 0.0,
     .max = 0.01,
     .doc = "the slice's convex outline drops vertices closer than this to it"},
};

// The mesh whole, for spatial problems: closed (a solid has an inside), not sliced.
void read_spatial_mesh(const Config& config, const YAML::Node& file_node,
                       const geometry::TriangleMesh& mesh, const geometry::MeshReport& report,
                       GraspProblem& problem) {
  if (!report.watertight) {
    config.fail(file_node, "object.mesh.file",
                fmt::format("a spatial problem needs a closed mesh (a solid with an inside); this "
                            "one has {} boundary edges",
                            report.boundary_edges));
  }
  problem.mesh.vertices_O_m = mesh.vertices_m;
  problem.mesh.triangles = mesh.triangles;
  // Planar helpers (collision checks of the prism, plots) still read the outline: the slice at
  // the centre height is the most representative one.
  const double z = 0.5 * (report.bbox_min_m.z() + report.bbox_max_m.z());
  problem.prism.polygon_O_m = geometry::planar_outline(geometry::slice_mesh(mesh, z), 0.0005);
  problem.prism.height_m = report.bbox_max_m.z();
}

const std::vector<std::string> kTopLevelKeys = {"plugin_paths", "fingertip", "grasp",    "object",
                                                "hand",         "stages",    "execution"};

YAML::Node section(const YAML::Node& parent, const char* key) {
  return parent.IsMap() ? parent[key] : YAML::Node();
}

Eigen::Vector3d vector3(const Params& params, const char* key, const Config& config,
                        const YAML::Node& node, const std::string& path) {
  const std::vector<double>& v = params.get_vector(key);
  if (v.size() != 3) config.fail(node[key], path + "." + key, "needs 3 numbers");
  return {v[0], v[1], v[2]};
}

// A mesh object: loaded, checked, and sliced at the contact height into the convex polygon the
// planar planners use.
void read_mesh(const Config& config, const YAML::Node& mesh_node, GraspProblem& problem) {
  const std::string path = "object.mesh";
  const Params mesh = bind_params(param_infos(kMeshKeys), mesh_node, config, path);
  const std::filesystem::path file = config.resolve_path(mesh.get_string("file"));
  const Eigen::Vector3d xyz = vector3(mesh, "xyz", config, mesh_node, path);
  const Eigen::Vector3d rpy = vector3(mesh, "rpy", config, mesh_node, path);
  Eigen::Isometry3d X_OM = Eigen::Isometry3d::Identity();
  X_OM.translate(xyz);
  X_OM.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  const geometry::MeshLoadResult loaded = geometry::load_mesh(file, mesh.get_double("scale"), X_OM);
  if (!loaded.ok) config.fail(mesh_node["file"], path + ".file", loaded.message);
  const geometry::MeshReport report = geometry::check_mesh(loaded.mesh);
  if (problem.model == GraspModel::kSpatial) {
    return read_spatial_mesh(config, mesh_node["file"], loaded.mesh, report, problem);
  }
  if (!report.watertight) {
    spdlog::warn("{}: {} is not closed ({} boundary edges): contacts may fall on holes",
                 config.where(mesh_node["file"], path + ".file"), file.string(),
                 report.boundary_edges);
  }
  const double z = problem.contact_height_m;
  const geometry::SliceResult slice = geometry::slice_mesh(loaded.mesh, z);
  std::vector<Eigen::Vector2d> outline =
      geometry::planar_outline(slice, mesh.get_double("outline_tolerance"));
  if (outline.size() < 3) {
    config.fail(mesh_node["file"], path + ".file",
                fmt::format("the slice at grasp.contact_height = {} m is empty; the mesh spans z "
                            "in [{:.4g}, {:.4g}] m in the object frame (move it with xyz, or "
                            "change the contact height)",
                            z, report.bbox_min_m.z(), report.bbox_max_m.z()));
  }
  problem.prism.polygon_O_m = std::move(outline);
  problem.prism.height_m = report.bbox_max_m.z();
  problem.mesh.vertices_O_m = loaded.mesh.vertices_m;
  problem.mesh.triangles = loaded.mesh.triangles;
}

void read_shape(const Config& config, const YAML::Node& node, GraspProblem& problem) {
  const std::vector<std::string> object_keys = {"mass", "prism", "mesh"};
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      // object: holds its mass and exactly one shape.
      const std::string key = it->first.Scalar();
      if (std::find(object_keys.begin(), object_keys.end(), key) == object_keys.end()) {
        config.fail(it->first, "object." + key,
                    "unknown key" + did_you_mean(key, object_keys) + "; known: mass, prism, mesh");
      }
    }
  }
  const YAML::Node mesh_node = section(node, "mesh");
  const YAML::Node prism_node = section(node, "prism");
  const bool has_mesh = mesh_node.IsDefined() && !mesh_node.IsNull();
  const bool has_prism = prism_node.IsDefined() && !prism_node.IsNull();
  if (has_mesh && has_prism) {
    config.fail(mesh_node, "object.mesh", "give either object.prism or object.mesh, not both");
  }
  if (has_mesh) return read_mesh(config, mesh_node, problem);
  if (!has_prism) {
    if (node.IsMap() && node["mass"].IsDefined()) {
      config.fail(node["mass"], "object.mass",
                  "an object with a mass needs a shape: add object.prism or object.mesh");
    }
    return;
  }
  const Params prism = bind_params(param_infos(kPrismKeys), prism_node, config, "object.prism");
  problem.prism.height_m = prism.get_double("height");
  const YAML::Node polygon_node = prism_node["polygon"];
  const ParamMatrix& rows = prism.get_matrix("polygon");
  if (rows.size() < 3)
    config.fail(polygon_node, "object.prism.polygon", "needs at least 3 vertices");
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
  // Every turn is to the left; a convex polygon still turns around only once.
  if (const double turns = polygon_winding_turns(poly); turns > 1.5) {
    config.fail(polygon_node, "object.prism.polygon",
                fmt::format("the polygon crosses itself: its outline winds around {:.0f} times "
                            "(a star, or the vertices listed more than once); list each vertex of "
                            "the convex cross-section once",
                            turns));
  }
}

std::vector<Eigen::Vector3d> rotation_axes(const Config& config, const YAML::Node& node) {
  const std::string path = std::string("grasp.") + kRotationAxesKey;
  if (!node.IsSequence() || node.size() == 0) {
    config.fail(node, path, "expected a non-empty list of axes: names (x, y, z) or [x, y, z]");
  }
  std::vector<Eigen::Vector3d> axes;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    const std::string at = path + "[" + std::to_string(k) + "]";
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (item.IsScalar() && (item.Scalar() == "x" || item.Scalar() == "y" || item.Scalar() == "z")) {
      a(item.Scalar()[0] - 'x') = 1.0;
    } else if (item.IsSequence() && item.size() == 3) {
      for (int j = 0; j < 3; ++j) {
        try {
          a(j) = item[j].as<double>();
        } catch (const YAML::Exception&) {
          config.fail(item[j], at, "an axis is x, y, z or [x, y, z] (3 numbers)");
        }
      }
      if (!a.allFinite() || a.norm() < 1e-9) config.fail(item, at, "needs a finite, non-zero axis");
      a.normalize();
    } else {
      config.fail(item, at, "an axis is x, y, z or [x, y, z] (3 numbers)");
    }
    axes.push_back(a);
  }
  return axes;
}

bool is_spatial_grasp_key(const std::string& key) {
  return key == kRotationAxesKey ||
         std::any_of(std::begin(kSpatialGraspKeys), std::end(kSpatialGraspKeys),
                     [&](const ParamDecl& d) { return key == d.name; });
}

// model: spatial reads gravity, torsion and rotation_axes; a planar config that sets one is
// told so instead of having it ignored.
void read_spatial_grasp(const Config& config, const YAML::Node& grasp, GraspProblem& problem) {
  YAML::Node spatial_keys(YAML::NodeType::Map);
  // A missing section is an invalid node here (const lookup): IsMap() would throw on it.
  const bool present = grasp.IsDefined() && grasp.IsMap();
  if (present) {
    for (auto it = grasp.begin(); it != grasp.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (!is_spatial_grasp_key(key)) continue;
      if (problem.model != GraspModel::kSpatial) {
        config.fail(it->first, "grasp." + key,
                    "applies to grasp.model: spatial only (planar methods plan in the "
                    "cross-section, without gravity)");
      }
      if (key != kRotationAxesKey) spatial_keys[key] = it->second;
    }
  }
  if (problem.model != GraspModel::kSpatial) return;
  const Params params = bind_params(param_infos(kSpatialGraspKeys), spatial_keys, config, "grasp");
  problem.gravity_O_m_s2 = vector3(params, "gravity", config, grasp, "grasp");
  problem.torsion =
      params.get_string("torsion") == "soft" ? TorsionModel::kSoft : TorsionModel::kNone;
  if (present && grasp[kRotationAxesKey].IsDefined()) {
    problem.rotation_axes_O = rotation_axes(config, grasp[kRotationAxesKey]);
  }
}

YAML::Node without_spatial_keys(const YAML::Node& grasp) {
  if (!grasp.IsDefined() || !grasp.IsMap()) return grasp;
  YAML::Node planar(YAML::NodeType::Map);
  for (auto it = grasp.begin(); it != grasp.end(); ++it) {
    if (!is_spatial_grasp_key(it->first.Scalar())) planar[it->first] = it->second;
  }
  return planar;
}

// Centre of mass and inertia of the uniform solid (spatial problems): gravity acts at the centre
// of mass. Without a mass the centre is still the solid's centroid.
void fill_mass_properties(const Config& config, const YAML::Node& object, GraspProblem& problem) {
  const double mass = problem.object_mass_kg > 0.0 ? problem.object_mass_kg : 1.0;
  simulation::MassProperties props;
  try {
    props = problem.mesh.triangles.empty() ? simulation::prism_mass_properties(problem.prism, mass)
                                           : simulation::mesh_mass_properties(problem.mesh, mass);
  } catch (const std::invalid_argument& e) {
    config.fail(object, "object", std::string("a spatial problem needs a solid: ") + e.what());
  }
  problem.p_OBcm_m = props.p_OBcm;
  problem.I_Bcm_O_kg_m2 = problem.object_mass_kg > 0.0 ? props.I_Bcm_O : Eigen::Matrix3d::Zero();
}

}  // namespace

GraspProblem problem_from_config(const Config& config) {
  const YAML::Node& root = config.root();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end()) {
      config.fail(it->first, key,
                  "unknown section" + did_you_mean(key, kTopLevelKeys) +
                      "; known: plugin_paths, fingertip, grasp, object, hand, stages, execution");
    }
  }
  GraspProblem problem;
  const Params tip =
      bind_params(param_infos(kFingertipKeys), root["fingertip"], config, "fingertip");
  problem.fingertip.radius_m = tip.get_double("radius");
  problem.fingertip.stiffness_n_per_m2 = tip.get_double("stiffness");
  const Params grasp =
      bind_params(param_infos(kGraspKeys), without_spatial_keys(root["grasp"]), config, "grasp");
  problem.model =
      grasp.get_string("model") == "spatial" ? GraspModel::kSpatial : GraspModel::kPlanar;
  read_spatial_grasp(config, root["grasp"], problem);
  problem.friction = grasp.get_double("friction");
  problem.f_max_n = grasp.get_double("f_max");
  problem.phi_rad = grasp.get_double("phi");
  problem.contact_height_m = grasp.get_double("contact_height");

  const YAML::Node object = root["object"];
  YAML::Node object_scalars(YAML::NodeType::Map);
  if (object.IsDefined() && !object.IsNull()) {
    if (!object.IsMap()) config.fail(object, "object", "expected a mapping (mass:, prism:)");
    if (object["mass"].IsDefined()) object_scalars["mass"] = object["mass"];
    read_shape(config, object, problem);
  }
  const Params object_params =
      bind_params(param_infos(kObjectKeys), object_scalars, config, "object");
  problem.object_mass_kg = object_params.get_double("mass");
  if (problem.model == GraspModel::kSpatial) {
    if (problem.prism.polygon_O_m.empty() && problem.mesh.triangles.empty()) {
      config.fail(object, "object", "a spatial problem needs a solid: object.prism or object.mesh");
    }
    fill_mass_properties(config, object, problem);
  }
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
