#pragma once
// Where a fingertip sphere (centre p_OS, radius r, in the object frame O) meets the object, and
// how deep. The contact point is the object's surface point nearest to the sphere centre: the
// centre of the flattened contact disc, r - dr from the sphere centre (paper Sec. 2), and the
// force acts there along the surface normal. The whole sphere counts, not only the hemisphere.
#include <Eigen/Core>

#include "graspkit/simulation/mesh_nearest.hpp"
#include "graspkit/types.hpp"

namespace graspkit::simulation {

struct SurfaceContact {
  bool touching = false;  // dr > 0
  double depth_m = 0.0;   // dr = r - signed distance from the centre to the surface
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();      // the contact point on the surface, in O
  Eigen::Vector3d n_out_O = Eigen::Vector3d::UnitX();  // unit outward surface normal at p_OC
};

// Exact for the convex polygon extruded from z = 0 to height_m. The prism is the product of the
// polygon and [0, h], so its nearest point is the pair of nearest points. A centre inside the
// prism (dr > r) takes the face it is nearest to, normal and depth from that face; on a tie the
// first face in order (polygon edges, then bottom, then top) wins.
[[nodiscard]] SurfaceContact sphere_prism(const PrismShape& prism, const Eigen::Vector3d& p_OS,
                                          double radius_m);

// A closed, outward-oriented triangle mesh: the exact nearest point over all triangles, inside or
// outside decided by the nearest triangle's face normal (reliable while the centre is nearer to a
// face interior than to a sharp edge, as for a pressed fingertip). This overload loops over every
// triangle (the reference); the simulation uses the MeshNearest one, which gives the same answer
// through the bounding-box hierarchy in O(log n) per query.
[[nodiscard]] SurfaceContact sphere_mesh(const MeshShape& mesh, const Eigen::Vector3d& p_OS,
                                         double radius_m);
// `hint`: as MeshNearest::nearest (the fingertip's last triangle; updated).
[[nodiscard]] SurfaceContact sphere_mesh(const MeshNearest& tree, const Eigen::Vector3d& p_OS,
                                         double radius_m, std::int32_t* hint = nullptr);

}  // namespace graspkit::simulation
