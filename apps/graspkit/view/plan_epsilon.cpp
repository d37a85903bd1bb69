#include "plan_epsilon.hpp"

#include <cmath>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/interfaces.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

Eigen::Vector3d vec3(const json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

}  // namespace

std::map<std::string, double> plan_epsilon(const GraspProblem& problem, const ContactSet& contacts,
                                           const ForcePlan& forces, const Config& config,
                                           std::string& note) {
  if (contacts.contacts.size() < 2 || forces.normal_n.size() != contacts.contacts.size()) {
    note = "epsilon: no planned contacts and forces";
    return {};
  }
  try {
    const PluginLoader loader(loader_options(config));
    const ClassInfo info = loader.load_class("ferrari_canny");
    const Params params = bind_params(info.params, YAML::Node(), config, "ferrari_canny");
    const IndexReport report =
        loader.create<IndexEvaluator>("ferrari_canny", params)->evaluate(problem, contacts, forces);
    if (report.status != StageStatus::kOk) {
      note = "epsilon (ferrari_canny): " + std::string(to_string(report.status)) + ": " +
             report.reason;
      return {};
    }
    return report.scalars;
  } catch (const std::exception& e) {
    note = std::string("epsilon (ferrari_canny) not evaluated: ") + e.what();
    return {};
  }
}

std::map<std::string, double> plan_epsilon(const json& plan, const Config& config,
                                           std::string& note) {
  const json problem_doc = plan.value("problem", json::object());
  if (problem_doc.value("grasp", json::object()).value("model", "planar") != "planar") {
    note = "epsilon: evaluated for planar plans only";
    return {};
  }
  try {
    const GraspProblem problem = problem_from_config(config);
    const json polygon = problem_doc.value("object", json::object()).value("polygon", json());
    bool same = polygon.is_array() && polygon.size() == problem.prism.polygon_O_m.size();
    for (std::size_t k = 0; same && k < polygon.size(); ++k) {
      same = std::abs(polygon[k].at(0).get<double>() - problem.prism.polygon_O_m[k].x()) < 1e-12 &&
             std::abs(polygon[k].at(1).get<double>() - problem.prism.polygon_O_m[k].y()) < 1e-12;
    }
    if (!same) {
      note = "epsilon: the config's object is not the plan's (planned with --set?): not evaluated";
      return {};
    }
    const json contacts_doc = plan.value("contacts", json::object());
    const json forces_doc = plan.value("forces", json::object());
    ContactSet contacts;
    const json points = contacts_doc.value("points", json::array());
    const json normals = contacts_doc.value("normals", json::array());
    for (std::size_t i = 0; i < points.size() && i < normals.size(); ++i) {
      contacts.contacts.push_back({vec3(points[i]), vec3(normals[i])});
    }
    ForcePlan forces;
    forces.normal_n = forces_doc.value("normal", std::vector<double>());
    forces.tangential_n = forces_doc.value("tangential", std::vector<double>());
    for (const json& v : forces_doc.value("vectors", json::array()))
      forces.force_O_n.push_back(vec3(v));
    return plan_epsilon(problem, contacts, forces, config, note);
  } catch (const std::exception& e) {
    note = std::string("epsilon not evaluated: ") + e.what();
    return {};
  }
}

}  // namespace graspkit::view
