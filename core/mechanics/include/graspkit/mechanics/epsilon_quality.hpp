#pragma once
// The L1 epsilon quality of Ferrari and Canny (1992), planar: the radius of the largest ball
// centred at the origin of wrench space inside the convex hull of the contacts' wrenches.
//
// Wrench space (f_x, f_y, tau / rho), as in force_closure.hpp; tau = p x f about O_obj, so the
// value depends on where O_obj is and on rho (default: the largest distance from O_obj to a
// vertex of the cross-section, GraspIt!'s "max radius" convention; report it beside epsilon).
// L1: each contact's normal force is bounded by the sum over contacts, sum n_i <= 1, so the
// wrench set is conv( union of the contacts' unit force wrenches ). Each friction cone is
// linearized with `cone_edges` (>= 2) force directions of unit magnitude, evenly spaced in angle
// from atan(mu) left to atan(mu) right of n_hat: 2 edges give the chord n_hat +- mu t_hat scaled
// to unit length (GraspIt!/Dex-Net place edges with unit normal component; this uses unit
// magnitude, Ferrari and Canny's |f_i| <= 1, so more edges approach the exact arc). The hull's
// facets come from cddlib (double-description method); epsilon = min over facets of the
// origin's distance to the facet, 0 when the origin is not strictly inside (no force closure).
#include <Eigen/Core>
#include <span>
#include <string>

namespace graspkit::mechanics {

struct EpsilonParams {
  double friction_coefficient = 0.5;
  int cone_edges = 2;         // per contact, >= 2
  double torque_scale_m = 0;  // rho, > 0
  // false: unit-magnitude edges (above); true: unit normal component, each edge divided by the
  // cosine of its angle from n_hat (GraspIt!/Dex-Net's n_hat +- mu t_hat for 2 edges).
  bool unit_normal = false;
};

struct EpsilonResult {
  bool ok = false;  // false: bad input or cddlib failed (reason says which)
  std::string reason;
  double epsilon = 0.0;  // N (of unit total normal force), 0 without force closure
  int facets = 0;
  int wrenches = 0;
};

inline constexpr int kMaxEpsilonWrenches = 96;

[[nodiscard]] EpsilonResult epsilon_l1(std::span<const Eigen::Vector2d> p_OC,
                                       std::span<const Eigen::Vector2d> n_hat,
                                       const EpsilonParams& params);

}  // namespace graspkit::mechanics
