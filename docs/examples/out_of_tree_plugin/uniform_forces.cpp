// A ForceDistributor that presses every fingertip with the same normal force and no friction
// force. Only balanced when the normals sum to zero with zero moment (for instance two opposed
// fingers through the object's origin); it says so, as a result, when they do not.
#include <Eigen/Geometry>  // cross()
#include <cmath>

#include <graspkit/plugin.hpp>

namespace example {

class UniformForces final : public graspkit::ForceDistributor {
 public:
  static constexpr graspkit::ParamDecl kParams[] = {
      {.name = "force", .type = graspkit::ParamType::kDouble, .default_yaml = "2.0", .unit = "N",
       .min = 0.0, .max = 100.0, .doc = "normal force of every fingertip"},
  };

  explicit UniformForces(const graspkit::Params& params) : force_(params.get_double("force")) {}

  graspkit::ForcePlan distribute(const graspkit::GraspProblem& problem,
                                 const graspkit::ContactSet& contacts) override {
    graspkit::ForcePlan plan;
    plan.method_used = "uniform";
    Eigen::Vector3d net_force = Eigen::Vector3d::Zero();
    Eigen::Vector3d net_moment = Eigen::Vector3d::Zero();
    for (const graspkit::Contact& c : contacts.contacts) {
      const Eigen::Vector3d f = force_ * c.n_hat_O;
      plan.normal_n.push_back(force_);
      plan.tangential_n.push_back(0.0);
      plan.force_O_n.push_back(f);
      net_force += f;
      net_moment += c.p_OC.cross(f);
    }
    if (force_ > problem.f_max_n) {
      plan.status = graspkit::StageStatus::kInfeasible;
      plan.reason = "force exceeds grasp.f_max";
    } else if (net_force.norm() > 1e-9 * force_ || net_moment.norm() > 1e-9 * force_) {
      plan.status = graspkit::StageStatus::kInfeasible;
      plan.reason = "equal normal forces do not balance on these contacts";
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
