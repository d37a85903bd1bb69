// IndexEvaluator `ferrari_canny`: the L1 epsilon quality of Ferrari and Canny. Planar problems:
// the wrench space (f_x, f_y, tau / rho) (mechanics/epsilon_quality.hpp); spatial problems: the
// 6-D wrench space (f, tau / rho) with soft-finger torsion wrenches when grasp.torsion is soft
// (mechanics/epsilon_spatial.hpp). docs/indices.md. It depends on the contacts and, for the
// torsion lever only, on the planned normal forces.
#include <algorithm>
#include <cmath>
#include <string>

#include "graspkit/mechanics/epsilon_quality.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/force_closure.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

constexpr int kPlanarDefaultEdges = 2;
constexpr int kSpatialDefaultEdges = 8;

class FerrariCanny final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "cone_edges",
       .type = ParamType::kInt,
       .default_yaml = "0",
       .min = 0,
       .max = 32,
       .doc = "force directions per friction cone. Planar: evenly spaced in angle over the cone "
              "(2: its two edges; more approach the arc), >= 2; spatial: evenly spaced around "
              "the cone's axis, >= 3; 0: 2 planar, 8 spatial"},
      {.name = "torque_scale",
       .type = ParamType::kDouble,
       .default_yaml = "0",
       .unit = "m",
       .min = 0.0,
       .max = 100.0,
       .doc = "rho of tau / rho; 0: the largest distance from O_obj to the object (planar: to a "
              "cross-section vertex, or to a contact when there is no cross-section; spatial: "
              "to the surface, i.e. to a mesh or prism vertex)"},
      {.name = "force_normalization",
       .type = ParamType::kString,
       .default_yaml = "unit_force",
       .choices = "unit_force|unit_normal",
       .doc = "unit_force: each cone edge a unit force (Ferrari-Canny's |f_i| <= 1); "
              "unit_normal: edges with a unit normal component, n_hat + mu t_hat (GraspIt!, "
              "Dex-Net)"},
  };
  // epsilon is a radius in the wrench space (f, tau / rho) of contact forces of unit size
  // (unit_force) or of unit normal component (unit_normal): a wrench per newton, so
  // dimensionless.
  static constexpr OutputDecl kOutputs[] = {
      {.name = "epsilon_l1",
       .unit = "1",
       .doc = "L1 epsilon: radius of the largest origin-centred ball in the hull of the unit "
              "contact wrenches (f, tau / rho), per N of contact force",
       .primary = true,
       .better = Better::kLarger},
      {.name = "torque_scale_m", .unit = "m", .doc = "rho of tau / rho"},
      {.name = "hull_facets", .unit = "1", .doc = "facets of the wrench hull"},
      {.name = "cone_edges", .unit = "1", .doc = "force directions per friction cone"},
      {.name = "wrenches", .unit = "1", .doc = "contact wrenches in the hull (spatial)"},
      {.name = "force_closure", .unit = "1", .doc = "1 if the contacts are in force closure"},
      {.name = "torsion", .unit = "1", .doc = "1 with soft-finger torsion wrenches (spatial)"},
      {.name = "torsion_lever_from_plan",
       .unit = "1",
       .doc = "1 if the torsion levers come from the planned forces, 0 from f_max"},
      {.name = "torsion_lever_m",
       .kind = OutputKind::kPerContact,
       .unit = "m",
       .doc = "soft-finger torsion lever per contact"},
  };

  explicit FerrariCanny(const Params& params)
      : edges_(static_cast<int>(params.get_int("cone_edges"))),
        rho_(params.get_double("torque_scale")),
        unit_normal_(params.get_string("force_normalization") == "unit_normal") {
    if (edges_ == 1) throw ParamError("cone_edges", "must be 0 (default) or >= 2");
  }

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan& forces) override {
    return problem.model == GraspModel::kSpatial ? evaluate_spatial(problem, contacts, forces)
                                                 : evaluate_planar(problem, contacts);
  }

 private:
  IndexReport evaluate_planar(const GraspProblem& problem, const ContactSet& contacts) const {
    IndexReport report;
    report.primary = "epsilon_l1";
    const int edges = edges_ == 0 ? kPlanarDefaultEdges : edges_;
    std::vector<Eigen::Vector2d> p, n;
    for (std::size_t i = 0; i < contacts.contacts.size(); ++i) {
      const Contact& c = contacts.contacts[i];
      // Planar method: a normal out of the cross-section plane would be silently flattened.
      if (std::abs(c.n_hat_O.z()) > 1e-9 * c.n_hat_O.norm() || !(c.n_hat_O.norm() > 0.0)) {
        report.status = StageStatus::kInfeasible;
        report.reason = "ferrari_canny is planar: contact " + std::to_string(i + 1) +
                        " has a normal out of the x-y plane or of zero length";
        return report;
      }
      p.emplace_back(c.p_OC.x(), c.p_OC.y());
      n.emplace_back(Eigen::Vector2d(c.n_hat_O.x(), c.n_hat_O.y()).normalized());
    }
    double rho = rho_;
    if (rho == 0.0) {
      for (const auto& v : problem.prism.polygon_O_m) rho = std::max(rho, v.norm());
      if (problem.prism.polygon_O_m.empty()) {
        for (const auto& q : p) rho = std::max(rho, q.norm());
      }
      if (!(rho > 0.0)) rho = 1.0;
    }
    mechanics::EpsilonParams params;
    params.friction_coefficient = problem.friction;
    params.cone_edges = edges;
    params.torque_scale_m = rho;
    params.unit_normal = unit_normal_;
    const mechanics::EpsilonResult r = mechanics::epsilon_l1(p, n, params);
    if (!r.ok) {
      report.status = StageStatus::kFailed;
      report.reason = "ferrari_canny: " + r.reason;
      return report;
    }
    report.scalars["epsilon_l1"] = r.epsilon;
    report.scalars["torque_scale_m"] = rho;
    report.scalars["hull_facets"] = r.facets;
    report.scalars["cone_edges"] = edges;
    report.scalars["force_closure"] = mechanics::force_closure(p, n, problem.friction) ? 1.0 : 0.0;
    return report;
  }

  // The largest distance from O_obj to the object's surface: the farthest point of a polytope
  // (a prism, each triangle of a mesh) from a point is one of its vertices.
  static double surface_radius(const GraspProblem& problem) {
    double rho = 0.0;
    for (const auto& v : problem.mesh.vertices_O_m) rho = std::max(rho, v.norm());
    if (problem.mesh.vertices_O_m.empty()) {
      for (const auto& v : problem.prism.polygon_O_m) {
        rho =
            std::max({rho, v.norm(), Eigen::Vector3d(v.x(), v.y(), problem.prism.height_m).norm()});
      }
    }
    return rho;
  }

  IndexReport evaluate_spatial(const GraspProblem& problem, const ContactSet& contacts,
                               const ForcePlan& forces) const {
    IndexReport report;
    report.primary = "epsilon_l1";
    const int edges = edges_ == 0 ? kSpatialDefaultEdges : edges_;
    if (edges < 3) {
      report.status = StageStatus::kInfeasible;
      report.reason = "ferrari_canny on a spatial problem needs cone_edges >= 3 (or 0: 8)";
      return report;
    }
    const std::size_t k = contacts.contacts.size();
    std::vector<Eigen::Vector3d> p, n;
    for (const Contact& c : contacts.contacts) {
      p.push_back(c.p_OC);
      n.push_back(c.n_hat_O);
    }
    double rho = rho_;
    if (rho == 0.0) {
      rho = surface_radius(problem);
      for (const auto& q : p) rho = std::max(rho, q.norm());
      if (!(rho > 0.0)) rho = 1.0;
    }
    // Soft torsion: the lever at the depth the planned normal force presses the fingertip
    // (dr_i = sqrt(n_i / k_e)); without a usable plan, at f_max (the largest lever the problem
    // allows), so that the index ranks contacts before forces exist.
    std::vector<double> levers;
    bool from_plan = false;
    if (problem.torsion == TorsionModel::kSoft) {
      from_plan = forces.status == StageStatus::kOk && forces.normal_n.size() == k &&
                  std::all_of(forces.normal_n.begin(), forces.normal_n.end(),
                              [](double f) { return std::isfinite(f) && f >= 0.0; });
      const double k_e = problem.fingertip.stiffness_n_per_m2;
      for (std::size_t i = 0; i < k; ++i) {
        const double f = from_plan ? forces.normal_n[i] : problem.f_max_n;
        levers.push_back(
            mechanics::torsion_lever_m(problem.fingertip.radius_m, std::sqrt(f / k_e)));
      }
    }
    mechanics::SpatialEpsilonParams params;
    params.friction_coefficient = problem.friction;
    params.cone_edges = edges;
    params.torque_scale_m = rho;
    params.normalization = unit_normal_ ? mechanics::ForceNormalization::kUnitNormal
                                        : mechanics::ForceNormalization::kUnitForce;
    const mechanics::SpatialEpsilonResult r = mechanics::epsilon_l1_spatial(p, n, levers, params);
    if (!r.ok) {
      report.status = StageStatus::kFailed;
      report.reason = "ferrari_canny: " + r.reason;
      return report;
    }
    report.scalars["epsilon_l1"] = r.epsilon;
    report.scalars["torque_scale_m"] = rho;
    report.scalars["hull_facets"] = r.facets;
    report.scalars["cone_edges"] = edges;
    report.scalars["wrenches"] = r.wrenches;
    report.scalars["force_closure"] = r.epsilon > 0.0 ? 1.0 : 0.0;
    report.scalars["torsion"] = levers.empty() ? 0.0 : 1.0;
    if (!levers.empty()) {
      report.scalars["torsion_lever_from_plan"] = from_plan ? 1.0 : 0.0;
      report.per_contact["torsion_lever_m"] = levers;
    }
    return report;
  }

  int edges_;
  double rho_;
  bool unit_normal_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::FerrariCanny, graspkit::IndexEvaluator, "ferrari_canny",
    "L1 epsilon quality (Ferrari-Canny): largest origin-centred ball in the hull of the contact "
    "wrenches ((f_x, f_y, tau / rho) planar; (f, tau / rho) in 6-D for spatial problems, with "
    "soft-finger torsion)"))
