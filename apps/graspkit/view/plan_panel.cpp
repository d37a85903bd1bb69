#include "plan_panel.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "json_access.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

// The string at `j`, or "" when it is absent or not a string.
std::string string_at(const json* j) { return j && j->is_string() ? j->get<std::string>() : ""; }

std::string text(const json* j) {
  if (!j) return "-";
  if (j->is_string()) return j->get<std::string>();
  if (j->is_boolean()) return j->get<bool>() ? "yes" : "no";
  if (j->is_number()) return panel_number(*j);
  return j->dump();
}

// Millimetres from metres, as "(x, y, z)".
std::string mm(const json& v) {
  if (!v.is_array()) return "-";
  std::string out = "(";
  for (std::size_t k = 0; k < v.size(); ++k) {
    out += (k ? ", " : "") +
           (v[k].is_number() ? fmt::format("{:.2f}", v[k].get<double>() * 1e3) : std::string("-"));
  }
  return out + ")";
}

std::string list(const json& v, int digits = 4) {
  if (!v.is_array()) return text(&v);
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + panel_number(v[k], digits);
  return out;
}

json plan_section(const json& plan) {
  json rows = json::array();
  rows.push_back({"feasible", text(child(plan, "feasible"))});
  if (const std::string r = string_at(child(plan, "reason")); !r.empty())
    rows.push_back({"reason", r});
  if (const json* m = child(plan, "method_used")) rows.push_back({"method", text(m)});
  if (const json* forces = child(plan, "forces")) {
    if (const std::string note = string_at(child(*forces, "reason")); !note.empty())
      rows.push_back({"force note", note});
  }
  if (const json* stages = child(plan, "stages")) {
    for (const auto& [stage, info] : stages->items()) {
      if (const json* plugin = child(info, "plugin")) rows.push_back({stage, text(plugin)});
    }
  }
  if (const json* c = child(plan, "config")) rows.push_back({"config", text(c)});
  return {{"title", "Plan"}, {"rows", rows}};
}

json index_section(const json& plan) {
  json rows = json::array();
  const json* index = child(plan, "index");
  // index.units (IndexEvaluator 1.2): each value's declared unit, "?" when undeclared; plans
  // written before it have none, and then no unit is shown rather than a guessed one.
  const json* units = index ? child(*index, "units") : nullptr;
  const auto unit_of = [&](const std::string& key) -> std::string {
    const json* u = units ? child(*units, key.c_str()) : nullptr;
    return u && u->is_string() ? u->get<std::string>() : "";
  };
  const auto label = [](const std::string& key) {
    return key == "psi" ? std::string("Psi") : key == "phi" ? std::string("Phi_i") : key;
  };
  std::string title = "Index";
  if (index) {
    const json* p = child(*index, "primary");
    if (p) {
      rows.push_back({"primary", text(p)});
      const std::string unit = p->is_string() ? unit_of(p->get<std::string>()) : "";
      if (!unit.empty()) title += " (" + label(p->get<std::string>()) + " in " + unit + ")";
    }
    for (const auto& [key, value] : index->items()) {
      if (key == "curves" || key == "primary" || key == "reason" || key == "status" ||
          key == "units" || key == "primary_better")
        continue;
      const std::string unit = unit_of(key);
      const std::string name = label(key) + (unit.empty() ? "" : " [" + unit + "]");
      rows.push_back({name, value.is_array() ? list(value, 5) : panel_number(value, 5)});
    }
    if (const json* s = child(*index, "status"); s && text(s) != "ok")
      rows.push_back({"status", text(s) + ": " + text(child(*index, "reason"))});
  }
  if (const json* contacts = child(plan, "contacts")) {
    if (const json* scores = child(*contacts, "scores")) {
      for (const auto& [key, value] : scores->items())
        rows.push_back({"contact score " + key, panel_number(value, 5)});
    }
  }
  if (rows.empty()) return nullptr;
  return {{"title", title}, {"rows", rows}};
}

json contacts_section(const json& plan) {
  const json* contacts = child(plan, "contacts");
  const json* points = contacts ? child(*contacts, "points") : nullptr;
  if (!points || points->empty()) return nullptr;
  const json* forces = child(plan, "forces");
  const json* normal = forces ? child(*forces, "normal") : nullptr;
  const json* tangential = forces ? child(*forces, "tangential") : nullptr;
  const json* torsion = forces ? child(*forces, "torsion") : nullptr;
  const json* deformation = child(plan, "deformation");
  const json* labels = child(*contacts, "labels");
  json header = {"finger", "p [mm]", "f_n [N]", "f_t [N]", "dr [mm]", "label"};
  if (torsion) header.insert(header.begin() + 4, "tau [N m]");
  json table = json::array();
  for (std::size_t i = 0; i < points->size(); ++i) {
    const json dr = at(deformation, i);
    json row = {std::to_string(i + 1),
                mm((*points)[i]),
                panel_number(at(normal, i)),
                list(at(tangential, i)),
                dr.is_number() ? fmt::format("{:.3f}", dr.get<double>() * 1e3) : "-",
                at(labels, i).is_string() ? at(labels, i).get<std::string>() : ""};
    if (torsion) row.insert(row.begin() + 4, panel_number(at(torsion, i)));
    table.push_back(row);
  }
  return {{"title", "Contacts and forces"}, {"header", header}, {"table", table}};
}

json joints_section(const json& plan) {
  const json* joints = child(plan, "joint_targets");
  if (!joints) return nullptr;
  const json* reachable = child(plan, "reachable");
  const json* ik = child(plan, "ik");
  const json* residual = ik ? child(*ik, "residual_m") : nullptr;
  json rows = json::array();
  for (std::size_t f = 0; f < joints->size(); ++f) {
    std::string value = list((*joints)[f]);
    if (at(reachable, f).is_boolean() && !at(reachable, f).get<bool>()) value += " (unreachable)";
    if (at(residual, f).is_number())
      value += fmt::format("; residual {} m", panel_number(at(residual, f), 2));
    rows.push_back({fmt::format("finger {} [rad]", f + 1), value});
  }
  if (ik && text(child(*ik, "status")) != "ok")
    rows.push_back({"ik", text(child(*ik, "status")) + ": " + text(child(*ik, "reason"))});
  return {{"title", "Joint targets"}, {"rows", rows}};
}

json palm_section(const json& plan) {
  const json* palm = child(plan, "palm_pose");
  if (!palm) return nullptr;
  json rows = json::array();
  rows.push_back({"hand", text(child(*palm, "hand"))});
  rows.push_back({"xyz [mm]", mm(child(*palm, "xyz") ? *child(*palm, "xyz") : json())});
  rows.push_back({"rpy [rad]", child(*palm, "rpy") ? list(*child(*palm, "rpy")) : "-"});
  rows.push_back({"source", text(child(*palm, "source"))});
  if (const json* search = child(plan, "palm_search")) {
    rows.push_back(
        {"search", fmt::format("found {}; {} poses, {} reachable, {} collision-checked",
                               text(child(*search, "found")), text(child(*search, "poses")),
                               text(child(*search, "reachable_poses")),
                               text(child(*search, "collision_checked")))});
    if (const json* m = child(*search, "joint_margin_rad"))
      rows.push_back({"joint margin [rad]", text(m)});
    if (const std::string r = string_at(child(*search, "reason")); !r.empty())
      rows.push_back({"search reason", r});
  }
  return {{"title", "Palm"}, {"rows", rows}};
}

json collision_section(const json& plan) {
  const json* c = child(plan, "collision");
  if (!c) return nullptr;
  auto in_mm = [](const json* m) {
    return m && m->is_number() ? fmt::format("{:.2f} mm", m->get<double>() * 1e3)
                               : std::string("-");
  };
  json rows = json::array();
  rows.push_back({"collision free", text(child(*c, "collision_free"))});
  if (const std::string r = string_at(child(*c, "reason")); !r.empty())
    rows.push_back({"reason", r});
  rows.push_back({"min clearance", in_mm(child(*c, "min_clearance_m")) + " (" +
                                       text(child(*c, "closest_link")) + ")"});
  rows.push_back({"min table clearance", in_mm(child(*c, "min_table_clearance_m"))});
  if (const json* shapes = child(*c, "shapes")) {
    for (const json& s : *shapes) {
      const bool exact = !child(s, "exact") || *child(s, "exact") != false;
      rows.push_back({text(child(s, "link")), in_mm(child(s, "object_m")) +
                                                  (exact ? "" : " (lower bound)") + ", table " +
                                                  in_mm(child(s, "table_m"))});
    }
  }
  return {{"title", "Collision clearances (object, table)"}, {"rows", rows}};
}

json selection_section(const json& plan) {
  const json* s = child(plan, "selection");
  const json* considered = s ? child(*s, "considered") : nullptr;
  if (!considered || !considered->is_number() || considered->get<double>() == 0) return nullptr;
  json rows = json::array();
  const json* candidates = child(*s, "candidates");
  rows.push_back({"kept", fmt::format("{} of {} considered", candidates ? candidates->size() : 0,
                                      text(child(*s, "considered")))});
  if (const json* name = child(*s, "score_name")) rows.push_back({"score", text(name)});
  if (const json* dropped = child(*s, "dropped")) {
    for (const auto& [reason, count] : dropped->items())
      rows.push_back({"dropped: " + reason, text(&count)});
  }
  return {{"title", "Contact selection"}, {"rows", rows}};
}

json timing_section(const json& plan) {
  const json* t = child(plan, "timing_s");
  if (!t || t->empty()) return nullptr;
  json rows = json::array();
  for (const auto& [stage, s] : t->items())
    rows.push_back({stage, s.is_number() ? fmt::format("{:.3f} ms", s.get<double>() * 1e3) : "-"});
  return {{"title", "Time per stage"}, {"rows", rows}};
}

}  // namespace

std::string panel_number(const json& value, int digits) {
  if (!value.is_number()) return value.is_string() ? value.get<std::string>() : "-";
  const double v = value.get<double>();
  if (!std::isfinite(v)) return "-";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  return fmt::format("{:.{}g}", v, digits);
}

json plan_panel(const json& plan) {
  json sections = json::array();
  for (json s : {plan_section(plan), index_section(plan), contacts_section(plan),
                 joints_section(plan), palm_section(plan), collision_section(plan),
                 selection_section(plan), timing_section(plan)}) {
    if (!s.is_null()) sections.push_back(std::move(s));
  }
  return sections;
}

}  // namespace graspkit::view
