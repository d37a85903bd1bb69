// cddlib cross-check of extreme_rays_exact; cddlib calls hold a CddSession (cdd_session.hpp).
// cddlib's headers are not self-contained: <cstdio> (FILE) and setoper.h must come first, in this
// order, so they are kept apart from the sorted include blocks.
// clang-format off
#include <cstdio>
#include <cdd/setoper.h>
#include <cdd/cdd.h>
// clang-format on

#include <cmath>

#include "cdd_session.hpp"
#include "graspkit/mechanics/cone.hpp"

namespace graspkit::mechanics {

ConeGenerators extreme_rays_cdd(std::span<const Eigen::Vector3d> rows) {
  ConeGenerators g;
  if (rows.size() > static_cast<std::size_t>(kMaxConeRows)) return g;
  for (const auto& h : rows) {
    if (!h.allFinite()) return g;
  }
  if (rows.empty()) {
    g.shape = ConeShape::kContainsLine;
    g.line_count = 3;
    g.lines = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    return g;
  }

  const CddSession cdd;

  // H-representation rows [b | -A] mean b - A x >= 0; for H x >= 0 that is [0 | h].
  dd_MatrixPtr H = dd_CreateMatrix(static_cast<dd_rowrange>(rows.size()), 4);
  H->representation = dd_Inequality;
  H->numbtype = dd_Real;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    dd_set_d(H->matrix[k][0], 0.0);
    for (int c = 0; c < 3; ++c) dd_set_d(H->matrix[k][c + 1], rows[k](c));
  }
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr P = dd_DDMatrix2Poly(H, &err);
  if (err != dd_NoError || P == nullptr) {
    if (P) dd_FreePolyhedra(P);
    dd_FreeMatrix(H);
    return g;
  }
  dd_MatrixPtr G = dd_CopyGenerators(P);

  // Lines first (Gram-Schmidt), so that rays can be projected onto their complement.
  bool ok = true;
  for (dd_rowrange r = 0; r < G->rowsize; ++r) {
    if (!set_member(r + 1, G->linset)) continue;
    Eigen::Vector3d v(dd_get_d(G->matrix[r][1]), dd_get_d(G->matrix[r][2]),
                      dd_get_d(G->matrix[r][3]));
    for (int l = 0; l < g.line_count; ++l) v -= v.dot(g.lines[l]) * g.lines[l];
    if (v.norm() > 1e-12 && g.line_count < 3) g.lines[g.line_count++] = v.normalized();
  }
  for (dd_rowrange r = 0; r < G->rowsize && ok; ++r) {
    if (set_member(r + 1, G->linset)) continue;
    if (dd_get_d(G->matrix[r][0]) != 0.0) continue;  // the apex (a vertex), not a ray
    Eigen::Vector3d v(dd_get_d(G->matrix[r][1]), dd_get_d(G->matrix[r][2]),
                      dd_get_d(G->matrix[r][3]));
    for (int l = 0; l < g.line_count; ++l) v -= v.dot(g.lines[l]) * g.lines[l];
    if (v.norm() <= 1e-12) continue;
    if (g.ray_count >= kMaxConeRays) {
      ok = false;
      break;
    }
    g.rays[g.ray_count++] = v.normalized();
  }
  dd_FreeMatrix(G);
  dd_FreePolyhedra(P);
  dd_FreeMatrix(H);
  if (!ok) return g;

  g.rank = 3 - g.line_count;
  g.shape = g.line_count > 0 ? ConeShape::kContainsLine
                             : (g.ray_count == 0 ? ConeShape::kZero : ConeShape::kPointed);
  return g;
}

}  // namespace graspkit::mechanics
