#include "graspkit/simulation/sim_setup.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>

#include "graspkit/kinematics/forward.hpp"

namespace graspkit::simulation {
namespace {

// Signed distance from a fingertip centre (in O) to the object's surface (< 0 inside).
double sim_setup_clearance(const ObjectModel& object, const Eigen::Vector3d& p_O) {
  const SurfaceContact g = object.mesh_tree ? sphere_mesh(*object.mesh_tree, p_O, 0.0)
                                            : sphere_prism(object.prism, p_O, 0.0);
  return -g.depth_m;
}

// Each finger opened from its target: every joint but the first turned by `open` within its
// limits, in the sense that leaves the fingertip centre farther from the object. For palm-down
// planar grasps that is the flexion joints' negative sense (the fingers straighten); a spatial
// grasp from the side or below may need the other one, which the fixed sense would drive into
// the object instead (58 N on the rounded box's first contact).
std::vector<double> approach_posture(const ActuatorSetup& setup, const ObjectModel& object,
                                     double open) {
  std::vector<double> q = setup.q_target_rad;
  std::size_t k = 0;
  for (const FingerModel& f : setup.hand->fingers) {
    const std::size_t n = f.joints.size();
    if (k + n > q.size()) break;
    double best = -std::numeric_limits<double>::infinity();
    std::vector<double> chosen(q.begin() + static_cast<std::ptrdiff_t>(k),
                               q.begin() + static_cast<std::ptrdiff_t>(k + n));
    for (const double sense : {-1.0, 1.0}) {
      std::vector<double> qf(q.begin() + static_cast<std::ptrdiff_t>(k),
                             q.begin() + static_cast<std::ptrdiff_t>(k + n));
      for (std::size_t j = 1; j < n; ++j) {
        qf[j] = std::clamp(qf[j] + sense * open, f.joints[j].lower_rad, f.joints[j].upper_rad);
      }
      const double d = sim_setup_clearance(
          object, setup.X_OH * kinematics::fingertip_position(f, std::span<const double>(qf)));
      if (d > best) {  // a tie keeps the negative sense
        best = d;
        chosen = qf;
      }
    }
    std::copy(chosen.begin(), chosen.end(), q.begin() + static_cast<std::ptrdiff_t>(k));
    k += n;
  }
  return q;
}

}  // namespace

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
  if (!object.mesh.triangles.empty())
    object.mesh_tree = std::make_shared<const MeshNearest>(object.mesh);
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
  if (o.approach) q0 = approach_posture(setup, object, o.approach_open_rad);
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
