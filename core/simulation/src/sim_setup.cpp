#include "graspkit/simulation/sim_setup.hpp"

#include <algorithm>
#include <cstdio>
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

// The contact normal n_hat_i (fingertip -> into the object) of finger i: the plan's, else the
// surface's at the target.
Eigen::Vector3d inward_normal(const ActuatorSetup& setup, std::size_t i, const SurfaceContact& g) {
  if (i < setup.contacts.contacts.size()) {
    const Eigen::Vector3d& n = setup.contacts.contacts[i].n_hat_O;
    if (n.norm() > 0.5) return n.normalized();
  }
  return -g.n_out_O;
}

SurfaceContact surface_at(const ObjectModel& object, const Eigen::Vector3d& p_O, double radius_m) {
  return object.mesh_tree ? sphere_mesh(*object.mesh_tree, p_O, radius_m)
                          : sphere_prism(object.prism, p_O, radius_m);
}

// Below this a pre-grasp is not "clear of the object" in any useful sense: a stand-off this small
// is within the servos' position error (0.325 deg a count at ~0.1 m: 0.6 mm).
constexpr double kMinStandoff_m = 1e-3;
// The closing path's postures are at most this far apart along any fingertip's straight line: a
// chord of a joint-space segment bows off the line by ~step^2 / (8 L) (0.16 um at 0.25 mm and a
// 50 mm link), far below the stick spring's take-up of a planned tangential force (~10 um).
constexpr double kClosingStep_m = 2.5e-4;

}  // namespace

std::optional<std::vector<double>> pregrasp_posture(const ActuatorSetup& setup,
                                                    const ObjectModel& object, double standoff_m,
                                                    std::string* why) {
  auto fail = [&](std::string reason) -> std::optional<std::vector<double>> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  if (!setup.hand) return fail("no hand");
  const HandModel& hand = *setup.hand;
  const double radius = setup.problem.fingertip.radius_m;
  const std::size_t fingers = hand.fingers.size();
  std::vector<double> q = setup.q_target_rad;
  if (q.size() != kinematics::joint_count(hand)) return fail("no joint target per joint");
  // The targets' depths and normals, where the simulation will see them (the fingertip centres
  // at the joint targets, against the simulated surface).
  std::vector<Eigen::Vector3d> tip_O(fingers), n_hat(fingers);
  std::vector<double> depth(fingers);
  double depth_max = 0.0;
  for (std::size_t i = 0; i < fingers; ++i) {
    const FingerModel& f = hand.fingers[i];
    const std::size_t k = kinematics::joint_offset(hand, i);
    tip_O[i] = setup.X_OH * kinematics::fingertip_position(
                                f, std::span<const double>(q.data() + k, f.joints.size()));
    const SurfaceContact g = surface_at(object, tip_O[i], radius);
    depth[i] = std::max(0.0, g.depth_m);
    n_hat[i] = inward_normal(setup, i, g);
    depth_max = std::max(depth_max, depth[i]);
  }
  if (!(depth_max > 0)) return fail("no fingertip presses into the object at its target");
  const Eigen::Isometry3d X_HO = setup.X_OH.inverse();
  char buf[160];
  for (std::size_t i = 0; i < fingers; ++i) {
    const FingerModel& f = hand.fingers[i];
    const std::size_t k = kinematics::joint_offset(hand, i);
    const double gap = standoff_m * depth[i] / depth_max;
    const Eigen::Vector3d centre_O = tip_O[i] - (depth[i] + gap) * n_hat[i];
    const std::span<double> qf(q.data() + k, f.joints.size());
    const double residual = kinematics::descend_within_limits(f, X_HO * centre_O, qf);
    if (residual > 1e-6) {
      std::snprintf(buf, sizeof buf,
                    "finger %zu cannot reach its pre-grasp within its joint limits (%.3g mm short)",
                    i + 1, residual * 1e3);
      return fail(buf);
    }
    // Clear of the whole object, not only along the normal (a concave scan may come closer).
    const double clearance = -surface_at(object, centre_O, radius).depth_m;
    if (!(clearance > 0.0)) {
      std::snprintf(buf, sizeof buf, "finger %zu's pre-grasp touches the object (%.3g mm deep)",
                    i + 1, -clearance * 1e3);
      return fail(buf);
    }
  }
  return q;
}

std::optional<JointPath> closing_path(const ActuatorSetup& setup,
                                      const std::vector<double>& q_start, double max_step_m,
                                      std::string* why) {
  const std::vector<double>& q_goal = setup.q_target_rad;
  if (!setup.hand || q_start.size() != q_goal.size() ||
      q_goal.size() != kinematics::joint_count(*setup.hand)) {
    if (why) *why = "no hand, or no start and target per joint";
    return std::nullopt;
  }
  const HandModel& hand = *setup.hand;
  const std::size_t fingers = hand.fingers.size();
  std::vector<Eigen::Vector3d> from(fingers), to(fingers);
  double longest = 0.0;
  for (std::size_t i = 0; i < fingers; ++i) {
    const FingerModel& f = hand.fingers[i];
    const std::size_t k = kinematics::joint_offset(hand, i), n = f.joints.size();
    from[i] = kinematics::fingertip_position(f, std::span<const double>(q_start.data() + k, n));
    to[i] = kinematics::fingertip_position(f, std::span<const double>(q_goal.data() + k, n));
    longest = std::max(longest, (to[i] - from[i]).norm());
  }
  const auto segments =
      static_cast<std::size_t>(std::clamp(std::ceil(longest / max_step_m), 1.0, 1000.0));
  JointPath path{q_start};
  std::vector<double> q = q_start;
  for (std::size_t m = 1; m < segments; ++m) {
    const double s = static_cast<double>(m) / static_cast<double>(segments);
    for (std::size_t i = 0; i < fingers; ++i) {
      const FingerModel& f = hand.fingers[i];
      const std::size_t k = kinematics::joint_offset(hand, i);
      const std::span<double> qf(q.data() + k, f.joints.size());
      if (kinematics::descend_within_limits(f, from[i] + s * (to[i] - from[i]), qf) > 1e-6) {
        if (why) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "finger %zu leaves its joint limits on the straight path",
                        i + 1);
          *why = buf;
        }
        return std::nullopt;
      }
    }
    path.push_back(q);
  }
  path.push_back(q_goal);
  return path;
}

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
  // Torsional friction where the plan counted on it (a soft-finger spatial plan); planar and
  // point-contact problems keep the point contact unchanged.
  world.contact.torsion = o.torsional_friction && setup.problem.model == GraspModel::kSpatial &&
                          setup.problem.torsion == TorsionModel::kSoft;
  // The table under the object where it stands: a mesh's lowest vertex (z = 0 of O for a base at
  // the plan's support plane; the YCB scans dip 0.5 to 3.2 mm below it, their base's noise), so
  // the object starts resting on it rather than sunk into it.
  world.support.height_m = object.mesh.triangles.empty() ? 0.0 : lowest_vertex_z(object.mesh);
  std::vector<double>& q0 = in.q0_rad;
  q0 = setup.q_target_rad;
  if (o.approach) {
    const bool pregrasp = o.approach_posture == ApproachPosture::kPregrasp ||
                          (o.approach_posture == ApproachPosture::kAuto &&
                           setup.problem.model == GraspModel::kSpatial);
    std::optional<std::vector<double>> pre;
    char buf[96];
    if (pregrasp) {
      // The configured stand-off, else halved down to kMinStandoff_m, else open: a start the
      // hand cannot take is no start, and a smaller gap still closes the fingers together.
      std::string why;
      for (double d = o.approach_standoff_m; !pre && d >= kMinStandoff_m; d /= 2) {
        std::string why_d;
        pre = pregrasp_posture(setup, object, d, &why_d);
        if (why.empty()) why = why_d;
        if (pre) {
          std::snprintf(buf, sizeof buf, "pre-grasp, stand-off %.3g mm", d * 1e3);
          in.approach_note = buf;
          if (d != o.approach_standoff_m) {
            std::snprintf(buf, sizeof buf, " (at %.3g mm: ", o.approach_standoff_m * 1e3);
            in.approach_note += buf + why + ")";
          }
        }
      }
      if (!pre) in.approach_note = "open (no pre-grasp: " + why + ")";
    }
    if (pre) {
      // Straight along the normals, not the joints' straight interpolation, whose curved tip
      // paths drag the fingertips sideways while they squeeze (the stick springs then end at the
      // friction limit, with no margin left for the lift).
      std::string why;
      std::optional<JointPath> path = closing_path(setup, *pre, kClosingStep_m, &why);
      if (path) {
        in.world.servo.approach_path = std::make_shared<const JointPath>(std::move(*path));
      } else {
        in.approach_note += "; joints interpolated straight (" + why + ")";
      }
      q0 = std::move(*pre);
    } else {
      q0 = approach_posture(setup, object, o.approach_open_rad);
      if (!pregrasp) {
        std::snprintf(buf, sizeof buf, "open by %.3g rad", o.approach_open_rad);
        in.approach_note = buf;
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
                         o.scenario, std::move(in.approach_note));
}

}  // namespace graspkit::simulation
