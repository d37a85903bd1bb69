#pragma once
// The hand as the page draws it: a list of moving frames (frame 0 is the palm frame H, then one
// per joint, finger by finger, in the hand model's joint order) posed in the object frame O, and
// the collision shapes of the URDF and the fingertip spheres, each fixed in one of those frames.
// A plan poses the frames once (at the joint targets); a run poses them at every frame of the
// animation, and the shapes follow.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit::view {

// X_OF for every frame: [H, finger 1 joint 1, ..., finger N joint M]. q_rad holds every joint
// in the model's order (throws std::invalid_argument when its size does not match).
[[nodiscard]] std::vector<Eigen::Isometry3d> hand_frames_O(const kinematics::HandLoadResult& hand,
                                                           const Eigen::Isometry3d& X_OH,
                                                           std::span<const double> q_rad);

// One frame as 12 numbers, row-major [R | p] (3 x 4), rounded (rounding.hpp).
[[nodiscard]] nlohmann::json frame_json(const Eigen::Isometry3d& X);

// {"shapes": [{frame, link, kind: sphere|cylinder|box, ...}], "tips": [{frame, finger, c,
// radius}]}: geometry in each shape's own frame. The URDF's fingertip spheres are not repeated
// in "shapes": they are the "tips".
[[nodiscard]] nlohmann::json hand_shapes_json(const kinematics::HandLoadResult& hand);

}  // namespace graspkit::view
