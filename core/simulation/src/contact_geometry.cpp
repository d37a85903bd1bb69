#include "graspkit/simulation/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::simulation {
namespace {

SurfaceContact from_distance(double signed_distance, const Eigen::Vector3d& p_OC,
                             const Eigen::Vector3d& n_out, double r) {
  SurfaceContact c;
  c.depth_m = r - signed_distance;
  c.touching = c.depth_m > 0.0;
  c.p_OC = p_OC;
  c.n_out_O = n_out;
  return c;
}

}  // namespace

SurfaceContact sphere_prism(const PrismShape& prism, const Eigen::Vector3d& p_OS, double r) {
  // Closer than this to the surface counts as on it (1e-12 m: rounding of mm-scale coordinates).
  constexpr double kOnSurface_m = 1e-12;
  const auto& v = prism.polygon_O_m;
  const Eigen::Vector2d p2 = p_OS.head<2>();
  const double h = prism.height_m;
  bool inside2 = true;
  double best_out = std::numeric_limits<double>::infinity();  // squared distance outside
  Eigen::Vector2d q2 = p2;
  double depth2 = std::numeric_limits<double>::infinity();  // distance to the nearest edge inside
  Eigen::Vector2d n2_inside = Eigen::Vector2d::UnitX();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d a = v[i], e = v[(i + 1) % v.size()] - v[i];
    const Eigen::Vector2d n_out(e.y(), -e.x());  // outward for counter-clockwise
    const double len = e.norm();
    const double side = n_out.dot(p2 - a) / len;  // > 0 outside this edge's line
    if (side > 0) inside2 = false;
    if (-side < depth2) {
      depth2 = -side;
      n2_inside = n_out / len;
    }
    const double s = std::clamp(e.dot(p2 - a) / (len * len), 0.0, 1.0);
    const Eigen::Vector2d q = a + s * e;
    const double d2 = (p2 - q).squaredNorm();
    if (d2 < best_out) {
      best_out = d2;
      q2 = q;
    }
  }
  if (inside2) q2 = p2;
  const double qz = std::clamp(p_OS.z(), 0.0, h);
  const bool insidez = p_OS.z() > 0.0 && p_OS.z() < h;
  if (!(inside2 && insidez)) {
    const Eigen::Vector3d q(q2.x(), q2.y(), qz);
    const Eigen::Vector3d d = p_OS - q;
    const double dist = d.norm();
    if (dist > kOnSurface_m) return from_distance(dist, q, d / dist, r);
    // On the surface (a contact point given on a face, rounded to either side of it): d is
    // rounding noise, so the normal is the face's: the cap or the side the point is closest to.
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
      const Eigen::Vector2d n_out = Eigen::Vector2d(e.y(), -e.x()) / e.norm();
      const double off = std::abs(n_out.dot(p2 - v[i]));
      if (off < best) {
        best = off;
        n = Eigen::Vector3d(n_out.x(), n_out.y(), 0.0);
      }
    }
    if (std::abs(h - p_OS.z()) < best) {
      best = std::abs(h - p_OS.z());
      n = Eigen::Vector3d::UnitZ();
    }
    if (std::abs(p_OS.z()) < best) n = -Eigen::Vector3d::UnitZ();
    return from_distance(dist, q, n, r);
  }
  // Centre inside: the nearest face, its outward normal, a negative distance.
  double depth = depth2;
  Eigen::Vector3d n(n2_inside.x(), n2_inside.y(), 0);
  if (p_OS.z() < depth) {
    depth = p_OS.z();
    n = -Eigen::Vector3d::UnitZ();
  }
  if (h - p_OS.z() < depth) {
    depth = h - p_OS.z();
    n = Eigen::Vector3d::UnitZ();
  }
  return from_distance(-depth, p_OS + depth * n, n, r);
}

namespace {

// The contact from the surface point nearest the centre: inside or outside by that triangle's
// face normal.
SurfaceContact contact_from_nearest(const MeshNearestPoint& m, const Eigen::Vector3d& p_OS,
                                    double r) {
  if (m.triangle < 0 || !std::isfinite(m.squared_distance)) return {};
  const Eigen::Vector3d d = p_OS - m.point;
  const double dist = std::sqrt(m.squared_distance);
  const bool inside = d.dot(m.face_normal) < 0;
  const Eigen::Vector3d n =
      dist > 1e-15 ? Eigen::Vector3d((inside ? -d : d) / dist) : m.face_normal;
  return from_distance(inside ? -dist : dist, m.point, n, r);
}

}  // namespace

SurfaceContact sphere_mesh(const MeshShape& mesh, const Eigen::Vector3d& p_OS, double r) {
  return contact_from_nearest(mesh_nearest_brute_force(mesh, p_OS), p_OS, r);
}

SurfaceContact sphere_mesh(const MeshNearest& tree, const Eigen::Vector3d& p_OS, double r,
                           std::int32_t* hint) {
  return contact_from_nearest(tree.nearest(p_OS, hint), p_OS, r);
}

}  // namespace graspkit::simulation
