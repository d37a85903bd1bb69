#include "graspkit/simulation/sim_setup.hpp"

#include <algorithm>
#include <stdexcept>

namespace graspkit::simulation {

SimInputs sim_inputs(const ActuatorSetup& setup, const SimOptions& o, const char* who) {
  if (!setup.hand) throw std::invalid_argument(std::string(who) + ": the setup has no hand");
  SimInputs in;
  ObjectModel& object = in.object;
  object.prism = setup.problem.prism;
  object.mesh = setup.problem.mesh;
  const double mass = o.object_mass_kg > 0 ? o.object_mass_kg : setup.problem.object_mass_kg;
  if (!(mass > 0)) {
    throw std::invalid_argument(
        std::string(who) +
        ": the object has no mass: set object.mass or stages.actuator.with.object_mass");
  }
  object.mass = object.mesh.triangles.empty() ? prism_mass_properties(object.prism, mass)
                                              : mesh_mass_properties(object.mesh, mass);
  WorldParams& world = in.world;
  world = o.world;
  world.contact.radius_m = setup.problem.fingertip.radius_m;
  world.contact.k_e = setup.problem.fingertip.stiffness_n_per_m2;
  world.contact.friction = o.friction >= 0 ? o.friction : setup.problem.friction;
  world.support.friction = world.contact.friction;
  // The table under the object where it stands: a mesh's lowest vertex (z = 0 of O for a base at
  // the plan's support plane; the YCB scans dip 0.5 to 3.2 mm below it, their base's noise), so
  // the object starts resting on it rather than sunk into it.
  world.support.height_m = object.mesh.triangles.empty() ? 0.0 : lowest_vertex_z(object.mesh);
  std::vector<double>& q0 = in.q0_rad;
  q0 = setup.q_target_rad;
  if (o.approach) {
    std::size_t k = 0;
    for (const FingerModel& f : setup.hand->fingers) {
      for (std::size_t j = 0; j < f.joints.size(); ++j, ++k) {
        if (j > 0 && k < q0.size())
          q0[k] = std::max(f.joints[j].lower_rad, q0[k] - o.approach_open_rad);
      }
    }
  }
  const Eigen::Vector3d& r = o.initial_rpy_rad;
  in.X_WO = Eigen::Translation3d(o.initial_offset_m) *
            Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX());
  return in;
}

GraspSimulation make_grasp_simulation(const ActuatorSetup& setup, const SimOptions& o) {
  SimInputs in = sim_inputs(setup, o, "sim");
  return GraspSimulation(GraspWorld(setup.hand, std::move(in.object), in.world, setup.X_OH,
                                    std::move(in.q0_rad), in.X_WO),
                         o.scenario);
}

}  // namespace graspkit::simulation
