#include "plan_scene.hpp"

#include <algorithm>
#include <cmath>

#include "graspkit/kinematics/forward.hpp"
#include "hand_geometry.hpp"
#include "json_access.hpp"
#include "plan_panel.hpp"
#include "rounding.hpp"
#include "view_error.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

// A number array (any depth) rounded; anything else as null.
json rounded_array(const json& v) {
  if (v.is_number()) return rounded_json(v.get<double>());
  if (!v.is_array()) return nullptr;
  json out = json::array();
  for (const json& x : v) out.push_back(rounded_array(x));
  return out;
}

double norm3(const json& v) {
  if (!v.is_array() || v.size() != 3) return 0.0;
  double s = 0.0;
  for (const json& x : v) s += x.is_number() ? x.get<double>() * x.get<double>() : 0.0;
  return std::sqrt(s);
}

json object_json(const PlanSources& s, double& size_m) {
  const json* problem = child(s.plan, "problem");
  const json* object = problem ? child(*problem, "object") : nullptr;
  json out = {{"mass", object && child(*object, "mass") ? *child(*object, "mass") : json()}};
  double extent = 0.0;
  if (!s.mesh.vertices_O_m.empty()) {
    json vertices = json::array(), triangles = json::array();
    Eigen::Vector3d lo = s.mesh.vertices_O_m.front(), hi = lo;
    for (const Eigen::Vector3d& v : s.mesh.vertices_O_m) {
      for (int k = 0; k < 3; ++k) vertices.push_back(rounded(v(k)));
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (const auto& t : s.mesh.triangles) {
      for (int k : t) triangles.push_back(k);
    }
    out["mesh"] = {{"vertices", vertices}, {"triangles", triangles}};
    extent = (hi - lo).norm();
  }
  // The planar cross-section: the prism itself, or the mesh's slice the planner used.
  const json* polygon = object ? child(*object, "polygon") : nullptr;
  if (polygon && polygon->is_array() && !polygon->empty()) {
    out["polygon"] = rounded_array(*polygon);
    out["height"] = rounded_array(child(*object, "height") ? *child(*object, "height") : json(0.0));
    for (const json& p : *polygon) {
      for (const json& q : *polygon) {
        if (p.size() == 2 && q.size() == 2 && p[0].is_number() && q[0].is_number()) {
          extent = std::max(extent, std::hypot(p[0].get<double>() - q[0].get<double>(),
                                               p[1].get<double>() - q[1].get<double>()));
        }
      }
    }
  }
  size_m = extent > 0.0 ? extent : 0.05;
  return out;
}

json contacts_json(const json& plan, double& max_force_n) {
  const json* contacts = child(plan, "contacts");
  const json* points = contacts ? child(*contacts, "points") : nullptr;
  const json* normals = contacts ? child(*contacts, "normals") : nullptr;
  const json* labels = contacts ? child(*contacts, "labels") : nullptr;
  const json* forces = child(plan, "forces");
  const json* vectors = forces ? child(*forces, "vectors") : nullptr;
  const json* normal = forces ? child(*forces, "normal") : nullptr;
  const json* tangential = forces ? child(*forces, "tangential") : nullptr;
  const json* torsion = forces ? child(*forces, "torsion") : nullptr;
  const json* frames = forces ? child(*forces, "tangent_frames") : nullptr;
  const json* index = child(plan, "index");
  const json* phi = index ? child(*index, "phi") : nullptr;
  json out = json::array();
  max_force_n = 0.0;
  for (std::size_t i = 0; points && i < points->size(); ++i) {
    json c = {{"finger", i + 1},
              {"p", rounded_array((*points)[i])},
              {"n", rounded_array(at(normals, i))},
              {"f", rounded_array(at(vectors, i))},
              {"fn", rounded_array(at(normal, i))},
              {"ft", rounded_array(at(tangential, i))},
              {"dr", rounded_array(at(child(plan, "deformation"), i))},
              {"target", rounded_array(at(child(plan, "fingertip_targets"), i))},
              {"phi", rounded_array(at(phi, i))},
              {"label", at(labels, i).is_string() ? at(labels, i) : json("")}};
    if (torsion) c["torsion"] = rounded_array(at(torsion, i));
    if (frames) c["tangents"] = rounded_array(at(frames, i));
    max_force_n = std::max(max_force_n, norm3(at(vectors, i)));
    out.push_back(c);
  }
  return out;
}

json hand_json(const PlanSources& s) {
  const std::optional<Eigen::Isometry3d> X_OH = palm_pose_O(s.plan);
  const std::vector<double> q = joint_targets(s.plan);
  if (s.hand && X_OH && q.size() == kinematics::joint_count(s.hand->hand)) {
    json hand = hand_shapes_json(*s.hand);
    json frames = json::array();
    for (const Eigen::Isometry3d& X : hand_frames_O(*s.hand, *X_OH, q)) {
      frames.push_back(frame_json(X));
    }
    hand["frames"] = frames;
    hand["name"] = s.hand->hand.name;
    return hand;
  }
  // No hand model: the plan's own chains (joint origins, fingertip centre) as lines.
  if (const json* chains = child(s.plan, "finger_points")) {
    const json* problem = child(s.plan, "problem");
    const json* tip = problem ? child(*problem, "fingertip") : nullptr;
    return {{"chains", rounded_array(*chains)},
            {"tip_radius",
             rounded_array(tip && child(*tip, "radius") ? *child(*tip, "radius") : json(0.012))}};
  }
  return nullptr;
}

}  // namespace

std::optional<Eigen::Isometry3d> palm_pose_O(const json& plan) {
  const json* palm = child(plan, "palm_pose");
  if (!palm || !child(*palm, "R_OH") || !child(*palm, "xyz")) return std::nullopt;
  const json& R = *child(*palm, "R_OH");
  const json& p = *child(*palm, "xyz");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  try {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) X.linear()(r, c) = R.at(r).at(c).get<double>();
      X.translation()(r) = p.at(r).get<double>();
    }
  } catch (const json::exception&) {
    throw ViewInputError("palm_pose: expected R_OH as 3 rows of 3 numbers and xyz as 3 numbers");
  }
  return X;
}

std::vector<double> joint_targets(const json& plan) {
  std::vector<double> q;
  const json* joints = child(plan, "joint_targets");
  if (!joints || !joints->is_array()) return q;
  for (const json& finger : *joints) {
    if (!finger.is_array()) return {};
    for (const json& v : finger) {
      if (!v.is_number()) return {};
      q.push_back(v.get<double>());
    }
  }
  return q;
}

double force_scale_m_per_n(double max_force_n, double object_size_m) {
  if (!(max_force_n > 0.0)) return 0.01;
  const double limit = 0.8 * object_size_m / max_force_n;
  // 1e-12: a limit that is a power of ten up to rounding counts as that power.
  const double decade = std::pow(10.0, std::floor(std::log10(limit) + 1e-12));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= limit * (1 + 1e-12)) return rounded(m * decade);
  }
  return rounded(decade);
}

json plan_scene(const PlanSources& s) {
  if (!s.plan.is_object() || !child(s.plan, "feasible") || !child(s.plan, "problem")) {
    throw ViewInputError("not a graspkit plan: no \"feasible\" or \"problem\" key");
  }
  const json& problem = *child(s.plan, "problem");
  const json* grasp = child(problem, "grasp");
  const json* tip = child(problem, "fingertip");
  double size_m = 0.05, max_force_n = 0.0;
  json scene;
  scene["feasible"] = child(s.plan, "feasible")->is_boolean() && s.plan["feasible"].get<bool>();
  scene["object"] = object_json(s, size_m);
  scene["contacts"] = contacts_json(s.plan, max_force_n);
  const json* model = grasp ? child(*grasp, "model") : nullptr;
  scene["model"] = model && model->is_string() ? *model : json("planar");
  scene["friction"] =
      rounded_array(grasp && child(*grasp, "friction") ? *child(*grasp, "friction") : json(0.5));
  scene["fingertip_radius"] =
      rounded_array(tip && child(*tip, "radius") ? *child(*tip, "radius") : json(0.012));
  scene["force_scale_m_per_n"] = force_scale_m_per_n(max_force_n, size_m);
  scene["size_m"] = rounded(size_m);
  scene["hand"] = hand_json(s);
  scene["panel"] = plan_panel(s.plan);
  if (!s.epsilon.empty()) {
    json rows = json::array();
    for (const auto& [name, value] : s.epsilon) rows.push_back({name, panel_number(value, 5)});
    // After the plan and its own index: the numbers a grasp is judged by come together.
    const std::size_t at = std::min<std::size_t>(2, scene["panel"].size());
    scene["panel"].insert(
        scene["panel"].begin() + static_cast<std::ptrdiff_t>(at),
        json{{"title", "L1 epsilon (ferrari_canny, its defaults)"}, {"rows", rows}});
  }
  scene["notes"] = s.notes;
  return scene;
}

}  // namespace graspkit::view
