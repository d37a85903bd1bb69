// A ForceDistributor that presses every fingertip with the same normal force and no friction
// force. Only balanced when the normals sum to zero with zero moment (for instance two opposed
// fingers through the object's origin); it says so, as a result, when they do not.
//
// The mechanics come from graspkit's SDK (graspkit::mechanics): the spatial grasp map with
// gravity, the tangent frame convention, the equilibrium residual and the friction cone.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <graspkit/mechanics/spatial_contacts.hpp>
#include <graspkit/plugin.hpp>
#include <graspkit/sdk_version.hpp>

static_assert(GRASPKIT_SDK_VERSION_MAJOR == 1, "written against graspkit SDK 1.x");

namespace example {

namespace mech = graspkit::mechanics;

class UniformForces final : public graspkit::ForceDistributor {
 public:
  static constexpr graspkit::ParamDecl kParams[] = {
      {.name = "force",
       .type = graspkit::ParamType::kDouble,
       .default_yaml = "2.0",
       .unit = "N",
       .min = 0.0,
       .max = 100.0,
       .doc = "normal force of every fingertip"},
  };

  explicit UniformForces(const graspkit::Params& params) : force_(params.get_double("force")) {}

  graspkit::ForcePlan distribute(const graspkit::GraspProblem& problem,
                                 const graspkit::ContactSet& contacts) override {
    graspkit::ForcePlan plan;
    plan.method_used = "uniform";
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;
    for (const graspkit::Contact& c : contacts.contacts) {
      points.push_back(c.p_OC);
      normals.push_back(c.n_hat_O);
    }
    // Without torsion: this plugin applies no couple about the normals.
    const mech::SpatialGraspResult made = mech::make_spatial_grasp(
        points, normals, false, problem.object_mass_kg, problem.p_OBcm_m, problem.gravity_O_m_s2);
    if (!made.ok) {
      plan.status = graspkit::StageStatus::kInfeasible;
      plan.reason = "uniform_forces: " + made.reason;
      return plan;
    }
    const mech::SpatialGrasp& grasp = made.grasp;
    mech::SpatialForces x = mech::SpatialForces::Zero(grasp.var_count());
    for (int i = 0; i < grasp.contact_count; ++i) x(grasp.normal_var(i)) = force_;

    for (int i = 0; i < grasp.contact_count; ++i) {
      const mech::SpatialContact& c = grasp.contacts[static_cast<std::size_t>(i)];
      plan.normal_n.push_back(force_);
      plan.tangential_n.push_back(0.0);
      plan.force_O_n.push_back(mech::contact_force(grasp, x, i));
      plan.tangential_2d_n.push_back(Eigen::Vector2d::Zero());
      plan.tangent_frame_O.push_back({c.t1_hat, c.t2_hat});
      plan.torsion_nm.push_back(0.0);
    }
    const double residual = mech::spatial_equilibrium_residual(grasp, x);
    plan.diagnostics["equilibrium_residual_rel"] = residual;
    double worst_cone_n = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < grasp.contact_count; ++i) {
      worst_cone_n =
          std::max(worst_cone_n, mech::cone_violation_n(grasp, x, i, problem.friction,
                                                        problem.fingertip.stiffness_n_per_m2,
                                                        problem.fingertip.radius_m));
    }
    plan.diagnostics["cone_violation_n"] = worst_cone_n;
    if (force_ > problem.f_max_n) {
      plan.status = graspkit::StageStatus::kInfeasible;
      plan.reason = "force exceeds grasp.f_max";
    } else if (residual > 1e-9) {
      plan.status = graspkit::StageStatus::kInfeasible;
      char residual_text[32];
      std::snprintf(residual_text, sizeof residual_text, "%.2e", residual);
      plan.reason = std::string("equal normal forces do not balance on these contacts (residual ") +
                    residual_text + ")";
    }
    return plan;
  }

 private:
  double force_;
};

}  // namespace example

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(example::UniformForces, graspkit::ForceDistributor,
                                       "uniform_forces",
                                       "Same normal force on every fingertip (example plugin)"))
