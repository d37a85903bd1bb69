// The L1 epsilon quality through cddlib's hull (V -> H). cddlib's headers are not
// self-contained: <cstdio> and setoper.h first, in that order (as in cone_cdd.cpp).
// clang-format off
#include <cstdio>
#include <cdd/setoper.h>
#include <cdd/cdd.h>
// clang-format on

#include <algorithm>
#include <cmath>
#include <limits>

#include "cdd_session.hpp"
#include "graspkit/mechanics/epsilon_quality.hpp"

namespace graspkit::mechanics {

EpsilonResult epsilon_l1(std::span<const Eigen::Vector2d> p_OC,
                         std::span<const Eigen::Vector2d> n_hat, const EpsilonParams& params) {
  EpsilonResult out;
  const int edges = params.cone_edges;
  const int m = static_cast<int>(p_OC.size()) * edges;
  if (p_OC.size() != n_hat.size() || p_OC.empty()) {
    out.reason = "needs one normal per contact point";
    return out;
  }
  if (edges < 2 || m > kMaxEpsilonWrenches) {
    out.reason = "cone_edges x contacts must be in [2 x contacts, " +
                 std::to_string(kMaxEpsilonWrenches) + "]";
    return out;
  }
  if (!(params.friction_coefficient >= 0.0) || !(params.torque_scale_m > 0.0)) {
    out.reason = "needs mu >= 0 and a positive torque scale";
    return out;
  }
  out.wrenches = m;
  const double half = std::atan(params.friction_coefficient);

  const CddSession cdd;
  // V-representation rows [1 | w]: points (not rays) of the hull.
  dd_MatrixPtr V = dd_CreateMatrix(static_cast<dd_rowrange>(m), 4);
  V->representation = dd_Generator;
  V->numbtype = dd_Real;
  int row = 0;
  for (std::size_t i = 0; i < p_OC.size(); ++i) {
    const Eigen::Vector2d n = n_hat[i].normalized();
    const Eigen::Vector2d t(-n.y(), n.x());
    for (int k = 0; k < edges; ++k) {
      const double a = -half + 2.0 * half * k / (edges - 1);
      const Eigen::Vector2d f = params.unit_normal
                                    ? Eigen::Vector2d(n + std::tan(a) * t)
                                    : Eigen::Vector2d(std::cos(a) * n + std::sin(a) * t);
      const double tau = p_OC[i].x() * f.y() - p_OC[i].y() * f.x();
      dd_set_d(V->matrix[row][0], 1.0);
      dd_set_d(V->matrix[row][1], f.x());
      dd_set_d(V->matrix[row][2], f.y());
      dd_set_d(V->matrix[row][3], tau / params.torque_scale_m);
      ++row;
    }
  }
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr P = dd_DDMatrix2Poly(V, &err);
  if (err != dd_NoError || P == nullptr) {
    if (P) dd_FreePolyhedra(P);
    dd_FreeMatrix(V);
    out.reason = "cddlib could not build the hull (error " + std::to_string(err) + ")";
    return out;
  }
  dd_MatrixPtr H = dd_CopyInequalities(P);
  // Rows [b | a] mean b + a.x >= 0; the origin's distance to the facet is b / |a|. An equality
  // row (linearity) means the hull is flat: no ball fits, epsilon 0.
  double eps = std::numeric_limits<double>::infinity();
  bool flat = false;
  for (dd_rowrange r = 0; r < H->rowsize; ++r) {
    const Eigen::Vector3d a(dd_get_d(H->matrix[r][1]), dd_get_d(H->matrix[r][2]),
                            dd_get_d(H->matrix[r][3]));
    const double an = a.norm();
    if (an < 1e-14) continue;  // 1 >= 0, cddlib's bounding row for some inputs
    if (set_member(r + 1, H->linset)) flat = true;
    eps = std::min(eps, dd_get_d(H->matrix[r][0]) / an);
    ++out.facets;
  }
  dd_FreeMatrix(H);
  dd_FreePolyhedra(P);
  dd_FreeMatrix(V);
  out.ok = true;
  out.epsilon = (flat || !std::isfinite(eps) || eps <= 0.0) ? 0.0 : eps;
  return out;
}

}  // namespace graspkit::mechanics
