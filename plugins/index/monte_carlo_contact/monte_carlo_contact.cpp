// IndexEvaluator `monte_carlo_contact`: the fraction of sampled object pose errors under which
// every fingertip, held at its Eq. 9 target, still touches the object, by exact geometry. Planar
// problems: the prism's cross-section, planar errors (mechanics/pose_error_contact.hpp), a check
// of the paper's Eq. 10 bound; spatial problems: the closed solid (prism or mesh), 6-D errors
// (geometry/spatial_pose_error.hpp). docs/indices.md.
#include <cmath>
#include <memory>
#include <string>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/spatial_pose_error.hpp"
#include "graspkit/mechanics/fingertip_targets.hpp"
#include "graspkit/mechanics/pose_error_contact.hpp"
#include "graspkit/planning/planar.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class MonteCarloContact final : public IndexEvaluator {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "samples",
       .type = ParamType::kInt,
       .default_yaml = "20000",
       .min = 1,
       .max = 1000000000,
       .doc = "pose errors sampled"},
      {.name = "max_translation",
       .type = ParamType::kDouble,
       .default_yaml = "0.002",
       .unit = "m",
       .min = 0.0,
       .max = 1.0,
       .doc = "radius of the disc (planar) or ball (spatial) the translation error is drawn from"},
      {.name = "phi",
       .type = ParamType::kDouble,
       .default_yaml = "-1",
       .unit = "rad",
       .min = -1.0,
       .max = 3.14159,
       .doc = "rotation errors in [-phi, phi] (planar) or rotation vectors in the ball |w| <= phi "
              "(spatial: a random axis, angle up to phi); negative: grasp.phi"},
      {.name = "distribution",
       .type = ParamType::kString,
       .default_yaml = "uniform",
       .choices = "uniform|gaussian",
       .doc = "uniform in the disc and the interval (spatial: the two balls), or Gaussian (sigma = "
              "sigma_fraction x the bound, per coordinate) truncated to them"},
      {.name = "sigma_fraction",
       .type = ParamType::kDouble,
       .default_yaml = "0.5",
       .min = 1e-3,
       .max = 10.0,
       .doc = "Gaussian sigma as a fraction of max_translation and of phi"},
      {.name = "seed",
       .type = ParamType::kInt,
       .default_yaml = "1",
       .min = 0,
       .doc = "seed of the sample sequence (same samples for the same seed everywhere)"},
  };
  static constexpr OutputDecl kOutputs[] = {
      {.name = "kept_fraction",
       .unit = "1",
       .doc = "fraction of sampled pose errors under which every fingertip keeps contact",
       .primary = true,
       .better = Better::kLarger},
      {.name = "kept_stderr", .unit = "1", .doc = "standard error of kept_fraction"},
      {.name = "samples", .unit = "1", .doc = "pose errors sampled"},
      {.name = "phi_rad", .unit = "rad", .doc = "rotation error bound used"},
      {.name = "surface_triangles", .unit = "1", .doc = "triangles of the solid (spatial)"},
      {.name = "kept_fraction_finger",
       .kind = OutputKind::kPerContact,
       .unit = "1",
       .doc = "fraction of samples under which finger i keeps contact"},
  };

  explicit MonteCarloContact(const Params& params) : phi_(params.get_double("phi")) {
    mc_.samples = static_cast<std::uint64_t>(params.get_int("samples"));
    mc_.max_translation_m = params.get_double("max_translation");
    mc_.distribution = params.get_string("distribution") == "gaussian"
                           ? mechanics::PoseDistribution::kGaussian
                           : mechanics::PoseDistribution::kUniform;
    mc_.sigma_fraction = params.get_double("sigma_fraction");
    mc_.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  }

  IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                       const ForcePlan& forces) override {
    if (problem.model == GraspModel::kSpatial) return evaluate_spatial(problem, contacts, forces);
    IndexReport report;
    report.primary = "kept_fraction";
    const mechanics::PlanarizeResult planar = planar_contacts(contacts);
    if (!planar.ok) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs a planar 3-finger problem: " + planar.reason;
      return report;
    }
    if (forces.normal_n.size() != mechanics::kContactCount) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs one normal force per contact";
      return report;
    }
    if (problem.prism.polygon_O_m.size() < 3) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs the object's cross-section";
      return report;
    }
    std::array<double, mechanics::kContactCount> n{};
    for (int i = 0; i < mechanics::kContactCount; ++i) n[i] = forces.normal_n[i];
    const mechanics::FingertipTargets targets = mechanics::fingertip_targets(
        planar.contacts, n, problem.fingertip.radius_m, problem.fingertip.stiffness_n_per_m2);
    if (!targets.ok) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact: " + targets.reason;
      return report;
    }
    mechanics::MonteCarloParams mc = mc_;
    mc.phi_rad = phi_ < 0.0 ? problem.phi_rad : phi_;
    const mechanics::ConvexOutline outline(problem.prism.polygon_O_m);
    const mechanics::MonteCarloResult r =
        mechanics::monte_carlo_contact(outline, targets.p_OR, problem.fingertip.radius_m, mc);
    report.scalars["kept_fraction"] = r.fraction();
    report.scalars["kept_stderr"] = r.standard_error();
    report.scalars["samples"] = static_cast<double>(r.samples);
    report.scalars["phi_rad"] = mc.phi_rad;
    std::vector<double> per_finger;
    for (auto k : r.kept_finger) {
      per_finger.push_back(static_cast<double>(k) / static_cast<double>(r.samples));
    }
    report.per_contact["kept_fraction_finger"] = per_finger;
    return report;
  }

 private:
  IndexReport evaluate_spatial(const GraspProblem& problem, const ContactSet& contacts,
                               const ForcePlan& forces) {
    IndexReport report;
    report.primary = "kept_fraction";
    const std::size_t k = contacts.contacts.size();
    if (k == 0 || k > 32 || forces.normal_n.size() != k) {
      report.status = StageStatus::kInfeasible;
      report.reason = "monte_carlo_contact needs 1 to 32 contacts and one normal force per contact";
      return report;
    }
    const SphereReachCache::Entry* solid = cache_.get(problem);
    if (solid == nullptr) {
      report.status = StageStatus::kInfeasible;
      report.reason =
          "monte_carlo_contact needs the object's solid (object.prism with a height, or a closed "
          "object.mesh)";
      return report;
    }
    // Eq. 9 in 3-D: the fingertip centre p_ri = p_i - (r - dr_i) n_hat_i, dr_i = sqrt(n_i / k_e).
    const double r = problem.fingertip.radius_m, k_e = problem.fingertip.stiffness_n_per_m2;
    std::vector<Eigen::Vector3d> p_OR;
    for (std::size_t i = 0; i < k; ++i) {
      const double f = forces.normal_n[i];
      const Eigen::Vector3d n = contacts.contacts[i].n_hat_O;
      if (!std::isfinite(f) || f < 0.0 || !(n.norm() > 0.0)) {
        report.status = StageStatus::kInfeasible;
        report.reason = "monte_carlo_contact: contact " + std::to_string(i + 1) +
                        " needs a finite normal force >= 0 and a non-zero normal";
        return report;
      }
      p_OR.push_back(contacts.contacts[i].p_OC - (r - std::sqrt(f / k_e)) * n.normalized());
    }
    geometry::SpatialMonteCarloParams mc;
    mc.samples = mc_.samples;
    mc.max_translation_m = mc_.max_translation_m;
    mc.phi_rad = phi_ < 0.0 ? problem.phi_rad : phi_;
    mc.distribution = mc_.distribution == mechanics::PoseDistribution::kGaussian
                          ? geometry::SpatialPoseDistribution::kGaussian
                          : geometry::SpatialPoseDistribution::kUniform;
    mc.sigma_fraction = mc_.sigma_fraction;
    mc.seed = mc_.seed;
    const geometry::SpatialMonteCarloResult res =
        geometry::spatial_monte_carlo_contact(solid->reach, p_OR, r, mc);
    report.scalars["kept_fraction"] = res.fraction();
    report.scalars["kept_stderr"] = res.standard_error();
    report.scalars["samples"] = static_cast<double>(res.samples);
    report.scalars["phi_rad"] = mc.phi_rad;
    report.scalars["surface_triangles"] = static_cast<double>(solid->reach.triangle_count());
    std::vector<double> per_finger;
    for (auto kept : res.kept_finger) {
      per_finger.push_back(static_cast<double>(kept) / static_cast<double>(res.samples));
    }
    report.per_contact["kept_fraction_finger"] = per_finger;
    return report;
  }

  // The solid's hierarchy is built once per object (a few ms for a 16k-triangle scan) and reused
  // while the problem's object stays the same (a selector evaluates many contact sets).
  class SphereReachCache {
   public:
    struct Entry {
      MeshShape mesh;
      PrismShape prism;
      geometry::SphereReach reach;
    };
    const Entry* get(const GraspProblem& problem) {
      if (entry_ && same_object(*entry_, problem)) return entry_.get();
      entry_.reset();
      geometry::TriangleMesh surface;
      if (!problem.mesh.triangles.empty()) {
        surface.vertices_m = problem.mesh.vertices_O_m;
        surface.triangles = problem.mesh.triangles;
        surface = geometry::clean_mesh(surface);  // drops zero-volume fins of welded scans
      } else {
        surface = geometry::prism_mesh(problem.prism.polygon_O_m, problem.prism.height_m);
      }
      auto entry = std::make_unique<Entry>(
          Entry{problem.mesh, problem.prism, geometry::SphereReach(surface)});
      if (entry->reach.empty()) return nullptr;
      entry_ = std::move(entry);
      return entry_.get();
    }

   private:
    static bool same_object(const Entry& e, const GraspProblem& p) {
      return e.mesh.vertices_O_m == p.mesh.vertices_O_m && e.mesh.triangles == p.mesh.triangles &&
             e.prism.polygon_O_m == p.prism.polygon_O_m && e.prism.height_m == p.prism.height_m;
    }
    std::unique_ptr<Entry> entry_;
  };

  mechanics::MonteCarloParams mc_;
  double phi_;
  SphereReachCache cache_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(
    graspkit::plugins::MonteCarloContact, graspkit::IndexEvaluator, "monte_carlo_contact",
    "Fraction of sampled object pose errors (planar, or 6-D on spatial problems) under which "
    "every fingertip keeps contact (exact geometry), with its standard error"))
