// The 6-D L1 epsilon through qhull's reentrant C library (qhull_r): one qhT per call, on the
// stack, so concurrent calls are safe.
#include "graspkit/mechanics/epsilon_spatial.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <vector>

#include "epsilon_expanding.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"

namespace graspkit::mechanics {
namespace {

struct HullOutcome {
  int exit_code = 0;
  std::string message;  // qhull's first error line
  double min_inside_distance = std::numeric_limits<double>::infinity();
  int facets = 0;
};

// qhull writes its errors to a FILE*: collect them in memory rather than on stderr.
HullOutcome run_qhull(std::vector<double>& points, int count, const char* options) {
  HullOutcome out;
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* err = open_memstream(&buffer, &size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  out.exit_code =
      qh_new_qhull(qh, 6, count, points.data(), False, const_cast<char*>(options), nullptr, err);
  if (out.exit_code == 0) {
    // Outward unit normals: normal . x + offset = 0 on the facet, so the origin's distance inside
    // is -offset (negative when the origin is outside that facet).
    facetT* facet;
    FORALLfacets {
      out.min_inside_distance = std::min(out.min_inside_distance, -facet->offset);
      ++out.facets;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (err) {
    std::fclose(err);
    if (buffer) {
      std::string text(buffer, size);
      const auto start = text.find("QH");
      text = text.substr(start == std::string::npos ? 0 : start);
      out.message = text.substr(0, text.find('\n'));
      std::free(buffer);
    }
  }
  return out;
}

bool spans_six_dimensions(const Eigen::Matrix<double, 6, 6>& gram) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(gram,
                                                                       Eigen::EigenvaluesOnly);
  const auto& values = eig.eigenvalues();  // ascending
  return values(5) > 0.0 && values(0) > 1e-12 * values(5);
}

// Gram matrix of the differences w_k - w_0: the affine span of the points.
Eigen::Matrix<double, 6, 6> centred_gram(const Eigen::Matrix<double, 6, Eigen::Dynamic>& W) {
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  for (Eigen::Index k = 1; k < W.cols(); ++k) {
    const Eigen::Matrix<double, 6, 1> d = W.col(k) - W.col(0);
    gram.noalias() += d * d.transpose();
  }
  return gram;
}

}  // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> spatial_epsilon_wrenches(
    std::span<const Eigen::Vector3d> p_OC, std::span<const Eigen::Vector3d> n_hat,
    std::span<const double> torsion_lever_m, const SpatialEpsilonParams& params) {
  const double mu = params.friction_coefficient;
  const double scale =
      params.normalization == ForceNormalization::kUnitForce ? 1.0 / std::sqrt(1.0 + mu * mu) : 1.0;
  const double rho = params.torque_scale_m;
  std::vector<Wrench> columns;
  for (std::size_t i = 0; i < p_OC.size(); ++i) {
    const Eigen::Vector3d& p = p_OC[i];
    const Eigen::Vector3d n = n_hat[i].normalized();
    const TangentFrame frame = tangent_frame(n);
    for (int k = 0; k < params.cone_edges; ++k) {
      const double a = 2.0 * std::numbers::pi * k / params.cone_edges;
      const Eigen::Vector3d f =
          scale * (n + mu * (std::cos(a) * frame.t1_hat + std::sin(a) * frame.t2_hat));
      Wrench w;
      w << f, p.cross(f) / rho;
      columns.push_back(w);
    }
    const double e = torsion_lever_m.empty() ? 0.0 : torsion_lever_m[i];
    if (e > 0.0 && mu > 0.0) {
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d f = scale * n;
        Wrench w;
        w << f, (p.cross(f) + sign * scale * mu * e * n) / rho;
        columns.push_back(w);
      }
    }
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> W(6, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) W.col(static_cast<Eigen::Index>(c)) = columns[c];
  return W;
}

SpatialEpsilonResult epsilon_l1_spatial(std::span<const Eigen::Vector3d> p_OC,
                                        std::span<const Eigen::Vector3d> n_hat,
                                        std::span<const double> torsion_lever_m,
                                        const SpatialEpsilonParams& params) {
  SpatialEpsilonResult out;
  if (p_OC.size() != n_hat.size() || p_OC.empty() ||
      (!torsion_lever_m.empty() && torsion_lever_m.size() != p_OC.size())) {
    out.reason = "needs one normal (and, with torsion, one lever) per contact point";
    return out;
  }
  const std::size_t per_contact = static_cast<std::size_t>(params.cone_edges) + 2;
  if (params.cone_edges < 3 ||
      per_contact * p_OC.size() > static_cast<std::size_t>(kMaxSpatialEpsilonWrenches)) {
    out.reason = "cone_edges must be >= 3 and (cone_edges + 2) x contacts <= " +
                 std::to_string(kMaxSpatialEpsilonWrenches);
    return out;
  }
  if (!(params.friction_coefficient >= 0.0) || !(params.torque_scale_m > 0.0) ||
      !std::isfinite(params.torque_scale_m)) {
    out.reason = "needs mu >= 0 and a positive, finite torque scale";
    return out;
  }
  for (std::size_t i = 0; i < p_OC.size(); ++i) {
    const double lever = torsion_lever_m.empty() ? 0.0 : torsion_lever_m[i];
    if (!p_OC[i].allFinite() || !n_hat[i].allFinite() || !(n_hat[i].norm() > 0.0) ||
        !(lever >= 0.0) || !std::isfinite(lever)) {
      out.reason = "contact " + std::to_string(i + 1) +
                   ": needs a finite point, a non-zero normal and a finite lever >= 0";
      return out;
    }
  }
  const Eigen::Matrix<double, 6, Eigen::Dynamic> W =
      spatial_epsilon_wrenches(p_OC, n_hat, torsion_lever_m, params);
  out.wrenches = static_cast<int>(W.cols());
  out.ok = true;
  out.method_used = params.method;
  // An origin strictly inside needs the wrenches to span R^6 linearly and affinely (not all on
  // one hyperplane, which would miss the origin); otherwise the hull is flat (qhull would stop
  // at a flat initial simplex) and no ball fits: epsilon 0, no facets. Ranks from the 6 x 6
  // Gram matrices' eigenvalues: below 1e-12 of the largest (singular values below 1e-6 of the
  // largest; wrench entries are O(1)) counts as flat, far above the Gram's rounding (~1e-16).
  if (!spans_six_dimensions(W * W.transpose()) || !spans_six_dimensions(centred_gram(W))) {
    return out;
  }
  if (params.method == EpsilonMethod::kExpandingPolytope) {
    const detail::ExpandingResult expanded = detail::epsilon_by_expansion(W);
    if (expanded.ok) {
      out.epsilon = expanded.epsilon;
      out.facets = expanded.facets_created + 64;  // and the seed's
      return out;
    }
  }
  out.method_used = EpsilonMethod::kFullHull;
  std::vector<double> points(W.data(), W.data() + W.size());  // column-major: point after point
  // No premerge first: several times faster; qhull's default merging when that meets a
  // precision problem (wrench sets are degenerate by construction: each contact's edges lie on a
  // 2-D affine plane).
  HullOutcome hull = run_qhull(points, out.wrenches, "qhull Q0");
  if (hull.exit_code != 0) hull = run_qhull(points, out.wrenches, "qhull");
  if (hull.exit_code != 0) {
    out.ok = false;
    out.reason = "qhull could not build the hull: " + hull.message;
    return out;
  }
  out.facets = hull.facets;
  // At or below kZeroBelow, as the expanding method reports it: no force closure (that matters).
  const double eps = hull.min_inside_distance;
  out.epsilon = (std::isfinite(eps) && eps > detail::kZeroBelow) ? eps : 0.0;
  return out;
}

}  // namespace graspkit::mechanics
