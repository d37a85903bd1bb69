#include "graspkit/pipeline/plan_report.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "graspkit/core/version.hpp"

namespace graspkit {
namespace {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// The index stage's declared outputs (empty without an index or a declaration).
const std::vector<OutputInfo>& index_outputs(const PlanResult& r) {
  static const std::vector<OutputInfo> kNone;
  for (const StageInfo& s : r.stages) {
    if (s.stage == "index") return s.outputs;
  }
  return kNone;
}

json param_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return json(v); }, value);
}

// The selector's ranked candidates, scores and drop counts.
json selection_json(const ContactSelection& s) {
  json candidates = json::array();
  for (const ContactSet& set : s.candidates) {
    json points = json::array(), normals = json::array();
    for (const Contact& c : set.contacts) {
      points.push_back(vec3(c.p_OC));
      normals.push_back(vec3(c.n_hat_O));
    }
    candidates.push_back({{"score", set.score},
                          {"scores", set.scores},
                          {"points", points},
                          {"normals", normals},
                          {"labels", set.labels}});
  }
  return {{"status", to_string(s.status)}, {"reason", s.reason},       {"considered", s.considered},
          {"score_name", s.score_name},    {"candidates", candidates}, {"dropped", s.dropped}};
}

std::string selection_table(const ContactSelection& s) {
  // A single candidate with nothing considered is a `fixed` selection: nothing to rank.
  if (s.considered == 0 && s.dropped.empty() && s.candidates.size() <= 1) return "";
  std::string out = fmt::format("\nselection    {} candidates kept of {} considered",
                                s.candidates.size(), s.considered);
  if (!s.score_name.empty()) out += fmt::format("; score = {}", s.score_name);
  out += "\n";
  for (std::size_t k = 0; k < s.candidates.size(); ++k) {
    const ContactSet& set = s.candidates[k];
    out += fmt::format("  {:>3}  {:<12.6g}", k + 1, set.score);
    for (std::size_t f = 0; f < set.contacts.size(); ++f) {
      const Eigen::Vector3d& p = set.contacts[f].p_OC;
      out += fmt::format(" f{} ({:.1f}, {:.1f})", f + 1, p.x() * 1e3, p.y() * 1e3);
    }
    out += "\n";
  }
  if (!s.candidates.empty() && !s.candidates.front().labels.empty()) {
    out += "  best:";
    for (std::size_t f = 0; f < s.candidates.front().labels.size(); ++f) {
      out += fmt::format(" f{} {};", f + 1, s.candidates.front().labels[f]);
    }
    out += "\n";
  }
  if (!s.dropped.empty()) {
    out += "dropped     ";
    for (const auto& [reason, count] : s.dropped) out += fmt::format(" {} x {};", count, reason);
    out += "\n";
  }
  return out;
}

}  // namespace

std::string plan_json(const PlanResult& r, const std::string& config_name) {
  json doc;
  doc["graspkit_version"] = kVersion;
  doc["config"] = config_name;
  doc["feasible"] = r.feasible;
  doc["reason"] = r.reason;
  doc["method_used"] = r.forces.method_used;
  json points = json::array(), normals = json::array();
  for (const Contact& c : r.contacts.contacts) {
    points.push_back(vec3(c.p_OC));
    normals.push_back(vec3(c.n_hat_O));
  }
  doc["contacts"] = {{"points", points},
                     {"normals", normals},
                     {"score", r.contacts.score},
                     {"scores", r.contacts.scores},
                     {"labels", r.contacts.labels}};
  doc["selection"] = selection_json(r.selection);
  json vectors = json::array();
  for (const auto& f : r.forces.force_O_n) vectors.push_back(vec3(f));
  doc["forces"] = {{"status", to_string(r.forces.status)},
                   {"reason", r.forces.reason},
                   {"normal", r.forces.normal_n},
                   {"tangential", r.forces.tangential_n},
                   {"vectors", vectors},
                   {"solver_status", r.forces.solver_status},
                   {"iterations", r.forces.iterations},
                   {"diagnostics", r.forces.diagnostics}};
  if (r.problem.model == GraspModel::kSpatial) {
    // Spatial: the tangential force in the contact's frame (t1_hat, t2_hat) and the torsion.
    json tangential = json::array(), frames = json::array();
    for (const Eigen::Vector2d& t : r.forces.tangential_2d_n) tangential.push_back({t.x(), t.y()});
    for (const auto& f : r.forces.tangent_frame_O) frames.push_back({vec3(f[0]), vec3(f[1])});
    doc["forces"]["tangential"] = tangential;
    doc["forces"]["tangent_frames"] = frames;
    doc["forces"]["torsion"] = r.forces.torsion_nm;
  }
  doc["deformation"] = r.deformation_m;
  json targets = json::array();
  for (const auto& t : r.fingertip_targets_O) targets.push_back(vec3(t));
  doc["fingertip_targets"] = targets;
  if (r.index) {
    json index = {{"status", to_string(r.index->status)},
                  {"reason", r.index->reason},
                  {"primary", r.index->primary}};
    for (const auto& [name, value] : r.index->scalars) index[name] = value;
    for (const auto& [name, values] : r.index->per_contact) index[name] = values;
    // Added with IndexEvaluator 1.2 (declared outputs): the unit of every scalar and
    // per-contact value above ("?" when the plugin declares none), and the primary's direction.
    const std::vector<OutputInfo>& declared = index_outputs(r);
    json units = json::object();
    for (const auto& [name, value] : r.index->scalars)
      units[name] = output_unit(declared, name, OutputKind::kScalar);
    for (const auto& [name, values] : r.index->per_contact)
      units[name] = output_unit(declared, name, OutputKind::kPerContact);
    index["units"] = units;
    const OutputInfo* primary = primary_output(declared);
    index["primary_better"] = primary ? json(to_string(primary->better)) : json(nullptr);
    json curves = json::object();
    // Flat, as plotting scripts want it: {theta_rad: [...], dr_m: [[finger 1], ...]}.
    for (const Curve& c : r.index->curves) {
      curves[c.x_name] = c.x;
      curves[c.name] = c.y;
    }
    index["curves"] = curves;
    doc["index"] = index;
  } else {
    doc["index"] = nullptr;
  }
  if (r.ik) {
    // Joint targets grouped per finger, in the hand model's joint order (rad).
    json joints = json::array();
    std::size_t k = 0;
    for (std::size_t count : r.joints_per_finger) {
      json finger = json::array();
      for (std::size_t j = 0; j < count && k < r.ik->q_rad.size(); ++j)
        finger.push_back(r.ik->q_rad[k++]);
      joints.push_back(finger);
    }
    doc["joint_targets"] = joints;
    doc["reachable"] = r.ik->reachable;
    json chains = json::array();
    for (const auto& points : r.finger_points_O) {
      json chain = json::array();
      for (const Eigen::Vector3d& p : points) chain.push_back(vec3(p));
      chains.push_back(chain);
    }
    doc["finger_points"] = chains;
    doc["ik"] = {{"status", to_string(r.ik->status)},
                 {"reason", r.ik->reason},
                 {"residual_m", r.ik->residual_m}};
  } else {
    doc["joint_targets"] = nullptr;
  }
  if (!r.hand_name.empty()) {
    json rotation = json::array();
    for (int i = 0; i < 3; ++i) rotation.push_back(vec3(r.X_OH.rotation().row(i).transpose()));
    doc["palm_pose"] = {{"hand", r.hand_name},
                        {"xyz", vec3(r.X_OH.translation())},
                        {"rpy", vec3(r.palm_rpy)},
                        {"R_OH", rotation}};
    doc["palm_pose"]["source"] = r.palm_search ? "auto" : "fixed";
  }
  if (r.palm_search) {
    const PalmSearchResult& p = *r.palm_search;
    doc["palm_search"] = {{"found", p.found},
                          {"reason", p.reason},
                          {"joint_margin_rad", p.found ? json(p.joint_margin_rad) : json(nullptr)},
                          {"poses", p.poses},
                          {"reachable_poses", p.reachable_poses},
                          {"collision_checked", p.collision_checked}};
    if (p.spatial) {  // the spatial search (palm_spatial.hpp): what it searched, dropped, chose
      json& s = doc["palm_search"];
      s["method"] = "sphere";
      s["grid"] = {{"directions", p.directions},
                   {"rolls", p.rolls},
                   {"standoffs", p.standoffs},
                   {"finger_assignments", p.permutations}};
      s["refined_poses"] = p.refined_poses;
      s["dropped"] = {
          {"out_of_reach", p.out_of_reach},           {"ik_failed", p.ik_failed},
          {"joint_margin", p.joint_margin},           {"collision_object", p.collision_object},
          {"collision_support", p.collision_support}, {"not_chosen", p.not_chosen}};
      s["time_limited"] = p.time_limited;
      if (p.found) {
        s["finger_contact"] = p.finger_contact;
        s["approach"] = vec3(p.approach_O);
        s["roll_rad"] = p.roll_rad;
        s["standoff_m"] = p.standoff_m;
        s["clearances"] = {{"object_m", p.collision.min_object_clearance_m},
                           {"closest_link", p.collision.closest_link},
                           {"support_m", p.collision.min_table_clearance_m},
                           {"joint_margin_rad", p.joint_margin_rad}};
      }
    }
  }
  if (r.collision) {
    const HandCollisionReport& c = *r.collision;
    json shapes = json::array();
    for (const ShapeClearance& s : c.shapes) {
      shapes.push_back({{"link", s.link},
                        {"fingertip", s.fingertip},
                        {"object_m", s.object_m},
                        {"exact", s.exact},
                        {"table_m", s.table_m}});
    }
    doc["collision"] = {{"collision_free", c.collision_free},
                        {"reason", c.reason},
                        {"min_clearance_m", c.min_object_clearance_m},
                        {"closest_link", c.closest_link},
                        {"min_table_clearance_m", c.min_table_clearance_m},
                        {"shapes", shapes}};
  }
  json timing = json::object();
  for (const StageTiming& t : r.timing) timing[t.stage] = t.seconds;
  doc["timing_s"] = timing;
  json stages = json::object();
  for (const StageInfo& s : r.stages) {
    json params = json::object();
    for (const auto& [name, value] : s.params.values()) params[name] = param_json(value);
    stages[s.stage] = {{"plugin", s.plugin}, {"library", s.library.string()}, {"with", params}};
  }
  doc["stages"] = stages;
  const GraspProblem& p = r.problem;
  // The cross-section the planar planners used (the prism, or the mesh's slice), m.
  json polygon = json::array();
  for (const Eigen::Vector2d& v : p.prism.polygon_O_m) polygon.push_back({v.x(), v.y()});
  doc["problem"] = {
      {"fingertip",
       {{"radius", p.fingertip.radius_m}, {"stiffness", p.fingertip.stiffness_n_per_m2}}},
      {"grasp",
       {{"friction", p.friction},
        {"f_max", p.f_max_n},
        {"phi", p.phi_rad},
        {"contact_height", p.contact_height_m}}},
      {"object", {{"mass", p.object_mass_kg}, {"polygon", polygon}, {"height", p.prism.height_m}}}};
  if (p.model == GraspModel::kSpatial) {
    json axes = json::array();
    for (const Eigen::Vector3d& a : p.rotation_axes_O) axes.push_back(vec3(a));
    doc["problem"]["grasp"]["model"] = to_string(p.model);
    doc["problem"]["grasp"]["gravity"] = vec3(p.gravity_O_m_s2);
    doc["problem"]["grasp"]["torsion"] = to_string(p.torsion);
    doc["problem"]["grasp"]["rotation_axes"] = axes;
    doc["problem"]["object"]["center_of_mass"] = vec3(p.p_OBcm_m);
    doc["problem"]["object"]["shape"] = p.mesh.triangles.empty() ? "prism" : "mesh";
  }
  return doc.dump(2) + "\n";
}

namespace {

// The spatial palm search in the table: what was searched, dropped and chosen.
std::string spatial_palm_table(const PalmSearchResult& p) {
  std::string out = fmt::format(
      "\npalm search  {} poses ({} directions x {} rolls x {} stand-offs x {} finger "
      "assignments) + {} refined{}\n",
      p.poses, p.directions, p.rolls, p.standoffs, p.permutations, p.refined_poses,
      p.time_limited ? ", ended by the time limit" : "");
  out += fmt::format(
      "  dropped    out of reach {}, IK failed {}, joint margin {}, object collision {}, support "
      "collision {}, not chosen {}\n",
      p.out_of_reach, p.ik_failed, p.joint_margin, p.collision_object, p.collision_support,
      p.not_chosen);
  if (!p.found) return out;
  std::string fingers;
  for (std::size_t f = 0; f < p.finger_contact.size(); ++f)
    fingers +=
        fmt::format("{}finger {} -> contact {}", f ? ", " : "", f + 1, p.finger_contact[f] + 1);
  out += fmt::format(
      "  chosen     approach ({:.3f}, {:.3f}, {:.3f}), roll {:.3f} rad, stand-off {:.1f} mm; {}\n",
      p.approach_O.x(), p.approach_O.y(), p.approach_O.z(), p.roll_rad, p.standoff_m * 1e3,
      fingers);
  out += fmt::format(
      "  clearance  object {:.2f} mm ({}), support {:.2f} mm, joint margin {:.3f} rad\n",
      p.collision.min_object_clearance_m * 1e3, p.collision.closest_link,
      p.collision.min_table_clearance_m * 1e3, p.joint_margin_rad);
  return out;
}

}  // namespace

std::string plan_table(const PlanResult& r) {
  std::string out;
  out += fmt::format("feasible     {}\n", r.feasible ? "yes" : "no");
  if (!r.reason.empty()) out += fmt::format("reason       {}\n", r.reason);
  if (!r.forces.method_used.empty()) out += fmt::format("method       {}\n", r.forces.method_used);
  if (r.feasible && !r.forces.reason.empty())
    out += fmt::format("note         {}\n", r.forces.reason);
  if (r.feasible) {
    out += fmt::format("\n{:>6} {:>27} {:>9} {:>9} {:>8} {:>27}\n", "finger", "contact p [mm]",
                       "n [N]", "t [N]", "dr [mm]", "fingertip target [mm]");
    for (std::size_t i = 0; i < r.contacts.contacts.size(); ++i) {
      const auto& p = r.contacts.contacts[i].p_OC;
      const auto& t = r.fingertip_targets_O[i];
      out += fmt::format(
          "{:>6} {:>27} {:>9.4f} {:>9.4f} {:>8.4f} {:>27}\n", i + 1,
          fmt::format("({:.3f}, {:.3f}, {:.3f})", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3),
          r.forces.normal_n[i], r.forces.tangential_n[i], r.deformation_m[i] * 1e3,
          fmt::format("({:.3f}, {:.3f}, {:.3f})", t.x() * 1e3, t.y() * 1e3, t.z() * 1e3));
    }
    if (r.ik) {
      out += "\njoint targets [rad]";
      std::size_t k = 0;
      for (std::size_t f = 0; f < r.joints_per_finger.size(); ++f) {
        out += fmt::format("\n  finger {} {}", f + 1,
                           f < r.ik->reachable.size() && r.ik->reachable[f] ? "" : "(unreachable)");
        for (std::size_t j = 0; j < r.joints_per_finger[f] && k < r.ik->q_rad.size(); ++j) {
          out += fmt::format(" {:8.4f}", r.ik->q_rad[k++]);
        }
      }
      out += "\n";
    }
    if (r.index) {
      // Each value with the unit its plugin declares ("?": it declares none).
      const std::vector<OutputInfo>& declared = index_outputs(r);
      out += "\nindex";
      for (const auto& [name, value] : r.index->scalars) {
        out += fmt::format("  {} = {:.6g} [{}]", name, value,
                           output_unit(declared, name, OutputKind::kScalar));
      }
      out += "\n";
      for (const auto& [name, values] : r.index->per_contact) {
        out += fmt::format(
            "  {:<10}", name + " [" + output_unit(declared, name, OutputKind::kPerContact) + "]");
        for (double v : values) out += fmt::format(" {:.6g}", v);
        out += "\n";
      }
    }
  }
  if (r.palm_search && r.palm_search->spatial) out += spatial_palm_table(*r.palm_search);
  out += selection_table(r.selection);
  out += "\ntiming      ";
  for (const StageTiming& t : r.timing)
    out += fmt::format(" {} {:.1f} us", t.stage, t.seconds * 1e6);
  out += "\n";
  return out;
}

}  // namespace graspkit
