#pragma once
// The L1 epsilon quality of Ferrari and Canny (1992) in the 6-D wrench space (f, tau / rho) of a
// spatial grasp (docs/indices.md): the radius of the largest ball centred at the origin inside
// the convex hull of the contacts' wrenches; 0 when the origin is not strictly inside (no force
// closure), including every wrench set that spans less than 6 dimensions.
//
// Contact i (point p_i, unit normal n_hat_i into the object, tangent frame of
// spatial_contacts.hpp) contributes `cone_edges` edges of its friction cone at angles
// 2 pi k / edges around n_hat_i:
//   unit_normal: f = n_hat + mu (cos a t1_hat + sin a t2_hat)   (GraspIt!, Dex-Net: unit normal
//                component, edges on the cone's rim);
//   unit_force:  the same divided by sqrt(1 + mu^2)            (|f| = 1, Ferrari-Canny's
//                |f_i| <= 1; the planar index's convention).
// Each force gives the wrench (f, (p_i x f) / rho). With a soft fingertip (torsion lever e_i > 0,
// the limit surface ||(t1, t2, m / e)|| <= mu n of spatial_contacts.hpp) contact i also gives the
// two pure-torsion points of that cone, t = 0 and m = +-mu e_i n: (n_hat, (p_i x n_hat +- mu e_i
// n_hat) / rho), scaled by 1 / sqrt(1 + mu^2) for unit_force. The hull of edges and torsion points
// is an inner polytope of the elliptic cone, as the edges are of the circular one.
// Two methods, the same number (to ~1e-12): the expanding polytope (default; only the facets
// nearer than epsilon, src/epsilon_expanding.hpp) and qhull's full hull (reentrant libqhull_r,
// no premerge first, qhull's default merging when that meets a precision error; ~10x slower). The
// expanding method falls back to qhull when it meets a numerical degeneracy.
#include <Eigen/Core>
#include <span>
#include <string>

namespace graspkit::mechanics {

enum class ForceNormalization { kUnitForce, kUnitNormal };
enum class EpsilonMethod { kExpandingPolytope, kFullHull };

struct SpatialEpsilonParams {
  double friction_coefficient = 0.5;
  int cone_edges = 8;         // per contact, >= 3
  double torque_scale_m = 0;  // rho, > 0
  ForceNormalization normalization = ForceNormalization::kUnitForce;
  EpsilonMethod method = EpsilonMethod::kExpandingPolytope;
};

struct SpatialEpsilonResult {
  bool ok = false;  // false: bad input or qhull failed (reason says which)
  std::string reason;
  double epsilon = 0.0;  // N (of unit total force), 0 without force closure
  int facets = 0;  // facets built: the hull's (qhull) or the inner polytopes' (expanding); 0 when
                   // the wrenches span less than 6 dimensions
  int wrenches = 0;
  EpsilonMethod method_used = EpsilonMethod::kExpandingPolytope;
};

inline constexpr int kMaxSpatialEpsilonWrenches = 512;

// torsion_lever_m: empty (point contacts with friction) or one lever e_i >= 0 per contact (m).
[[nodiscard]] SpatialEpsilonResult epsilon_l1_spatial(std::span<const Eigen::Vector3d> p_OC,
                                                      std::span<const Eigen::Vector3d> n_hat,
                                                      std::span<const double> torsion_lever_m,
                                                      const SpatialEpsilonParams& params);

// The wrench points above, one column each (6 x wrenches), for tests and the reference.
[[nodiscard]] Eigen::Matrix<double, 6, Eigen::Dynamic> spatial_epsilon_wrenches(
    std::span<const Eigen::Vector3d> p_OC, std::span<const Eigen::Vector3d> n_hat,
    std::span<const double> torsion_lever_m, const SpatialEpsilonParams& params);

}  // namespace graspkit::mechanics
