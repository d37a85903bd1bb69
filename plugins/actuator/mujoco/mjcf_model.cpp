#include "mjcf_model.hpp"

#include <fmt/format.h>

namespace graspkit::mujoco_sim {
namespace {

// Enough digits that the text reads back as the same double.
std::string num(double v) { return fmt::format("{:.17g}", v); }
std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("{} {} {}", num(v.x()), num(v.y()), num(v.z()));
}
// MuJoCo's quaternion order is w x y z.
std::string pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return fmt::format(R"(pos="{}" quat="{} {} {} {}")", vec(X.translation()), num(q.w()), num(q.x()),
                     num(q.y()), num(q.z()));
}

// The hand's bodies carry no load of their own: a small inertia keeps the compiler content.
constexpr const char* kLinkInertial =
    R"(<inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>)";
// Joint-space inertia of the kinematic hand (kg m^2 for hinges, kg for the lift): ~1e6 times the
// object's effective inertia at a fingertip, so the hand does not yield within a step.
constexpr double kHandArmature = 1e4;

std::string object_mesh(const simulation::ObjectModel& object) {
  std::string vertices, faces;
  if (!object.mesh.triangles.empty()) {
    for (const Eigen::Vector3d& v : object.mesh.vertices_O_m) vertices += vec(v) + "  ";
    for (const auto& t : object.mesh.triangles)
      faces += fmt::format("{} {} {}  ", t[0], t[1], t[2]);
    return fmt::format(R"(<mesh name="object" vertex="{}" face="{}"/>)", vertices, faces);
  }
  // A convex prism: its two polygons; MuJoCo takes the convex hull as the mesh.
  for (double z : {0.0, object.prism.height_m}) {
    for (const Eigen::Vector2d& p : object.prism.polygon_O_m) {
      vertices += vec(Eigen::Vector3d(p.x(), p.y(), z)) + "  ";
    }
  }
  return fmt::format(R"(<mesh name="object" vertex="{}"/>)", vertices);
}

std::string finger_bodies(const FingerModel& f, std::size_t finger, double radius_m,
                          std::size_t& joint) {
  std::string open, close;
  for (std::size_t j = 0; j < f.joints.size(); ++j, ++joint) {
    const JointModel& jm = f.joints[j];
    open += fmt::format(
        R"(<body name="f{}_{}" {}>{}<joint name="{}" type="hinge" pos="0 0 0" axis="{}" limited="true" range="{} {}" armature="{}" damping="0"/>)",
        finger, j, pose(jm.X_PJ), kLinkInertial, hinge_name(joint), vec(jm.axis_J),
        num(jm.lower_rad), num(jm.upper_rad), num(kHandArmature));
    open += '\n';
    close += "</body>";
  }
  open += fmt::format(R"(<geom name="{}" type="sphere" size="{}" pos="{}"/>)", tip_name(finger),
                      num(radius_m), vec(f.p_LF));
  return open + close + "\n";
}

}  // namespace

std::string tip_name(std::size_t finger) { return fmt::format("tip{}", finger); }
std::string hinge_name(std::size_t joint) { return fmt::format("q{}", joint); }

std::string grasp_mjcf(const HandModel& hand, const Eigen::Isometry3d& X_WH,
                       const simulation::SimInputs& in, const SolverOptions& solver) {
  const simulation::WorldParams& w = in.world;
  const simulation::MassProperties& m = in.object.mass;
  const double mu = w.contact.friction;
  std::string xml = fmt::format(
      R"(<mujoco model="graspkit">
<compiler angle="radian" inertiafromgeom="false"/>
<option timestep="{}" gravity="{}" cone="elliptic" impratio="{}" noslip_iterations="{}" integrator="Euler"/>
<size njmax="400" nconmax="100"/>
<default><geom contype="0" conaffinity="0"/></default>
<asset>{}</asset>
<worldbody>
)",
      num(solver.timestep_s), vec(w.gravity_W), num(solver.impratio), solver.noslip_iterations,
      object_mesh(in.object));
  if (w.support.enabled) {
    xml += fmt::format(R"(<geom name="support" type="plane" size="0 0 1" pos="0 0 {}"/>)",
                       num(w.support.height_m));
    xml += '\n';
  }
  xml += fmt::format(
      R"(<body name="lift">{}<joint name="{}" type="slide" axis="0 0 1" armature="{}"/>
<body name="palm" {}>{}
)",
      kLinkInertial, kLiftJoint, num(kHandArmature), pose(X_WH), kLinkInertial);
  std::size_t joint = 0;
  for (std::size_t i = 0; i < hand.fingers.size(); ++i)
    xml += finger_bodies(hand.fingers[i], i, w.contact.radius_m, joint);
  const Eigen::Matrix3d& I = m.I_Bcm_O;
  xml += fmt::format(
      R"(</body></body>
<body name="{}" {}><freejoint name="object"/>
<inertial pos="{}" mass="{}" fullinertia="{} {} {} {} {} {}"/>
<geom name="{}" type="mesh" mesh="object"/></body>
</worldbody>
<contact>
)",
      kObjectBody, pose(in.X_WO), vec(m.p_OBcm), num(m.mass_kg), num(I(0, 0)), num(I(1, 1)),
      num(I(2, 2)), num(I(0, 1)), num(I(0, 2)), num(I(1, 2)), kObjectGeom);
  // Friction: tangential mu (twice, the elliptic cone's two axes); torsional and rolling off.
  const std::string friction = fmt::format("{0} {0} 0 0 0", num(mu));
  for (std::size_t i = 0; i < hand.fingers.size(); ++i) {
    xml += fmt::format(
        R"(<pair name="{0}" geom1="{0}" geom2="{1}" condim="3" friction="{2}" solref="-1 -1"/>)",
        tip_name(i), kObjectGeom, friction);
    xml += '\n';
  }
  if (w.support.enabled) {
    xml += fmt::format(R"(<pair name="{}" geom1="support" geom2="{}" condim="3" friction="{}"/>)",
                       kSupportPair, kObjectGeom,
                       fmt::format("{0} {0} 0 0 0", num(w.support.friction)));
    xml += '\n';
  }
  xml += "</contact>\n</mujoco>\n";
  return xml;
}

}  // namespace graspkit::mujoco_sim
