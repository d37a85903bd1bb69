#pragma once
// One plan's scene, in the object frame O (m, N): the object (prism or mesh) on its support
// plane z = 0, the contacts with their normals, planned force vectors, friction sectors
// (planar) or cones (problem.grasp.model "spatial"), torsion and deformation dr_i, the hand at
// its joint targets, and the side panel (plan_panel.hpp). The page draws it; nothing here is
// computed again by the page except the glyphs.
#include <Eigen/Geometry>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/types.hpp"

namespace graspkit::view {

// What a plan's scene is drawn from: the plan document (`graspkit plan --json`, or the plan
// part of a run JSON) and, when they could be loaded, the hand (for the links' shapes) and the
// object's mesh (empty: draw the prism from problem.object). Without a hand the fingers are
// drawn as the plan's finger_points chains. `notes` say what could not be drawn and why.
struct PlanSources {
  nlohmann::json plan;
  std::optional<kinematics::HandLoadResult> hand;
  MeshShape mesh;
  std::map<std::string, double> epsilon;  // ferrari_canny's scalars (plan_epsilon.hpp), if any
  std::vector<std::string> notes;
};

// Throws ViewInputError when `plan` is not a plan document.
[[nodiscard]] nlohmann::json plan_scene(const PlanSources& sources);

// X_OH from the document's palm_pose (R_OH rows, xyz); nullopt when it has none.
[[nodiscard]] std::optional<Eigen::Isometry3d> palm_pose_O(const nlohmann::json& plan);

// Every joint target in the model's order (joint_targets flattened); empty when it has none.
[[nodiscard]] std::vector<double> joint_targets(const nlohmann::json& plan);

// Metres of arrow per newton: the largest of {1, 2, 5} x 10^k that draws the largest force at
// most 0.8 x `object_size_m` long (0.01 m/N when there is no force).
[[nodiscard]] double force_scale_m_per_n(double max_force_n, double object_size_m);

}  // namespace graspkit::view
