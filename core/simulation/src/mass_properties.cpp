#include "graspkit/simulation/mass_properties.hpp"

#include <stdexcept>

namespace graspkit::simulation {

MassProperties prism_mass_properties(const PrismShape& prism, double mass_kg) {
  const auto& v = prism.polygon_O_m;
  if (v.size() < 3) throw std::invalid_argument("prism: the polygon needs at least 3 vertices");
  if (!(prism.height_m > 0.0)) throw std::invalid_argument("prism: the height must be positive");
  if (!(mass_kg > 0.0)) throw std::invalid_argument("object mass must be positive");
  // Polygon area moments (Green's theorem over the edges), about the origin of O.
  double area = 0, cx = 0, cy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % v.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area += cross / 2;
    cx += (a.x() + b.x()) * cross / 6;
    cy += (a.y() + b.y()) * cross / 6;
    syy += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * cross / 12;  // int x^2 dA
    sxx += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * cross / 12;  // int y^2 dA
    sxy += (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y()) * cross / 24;
  }
  if (!(area > 0.0))
    throw std::invalid_argument("prism: the polygon has no (counter-clockwise) area");
  cx /= area;
  cy /= area;
  // Parallel-axis shift to the centroid.
  sxx -= area * cy * cy;
  syy -= area * cx * cx;
  sxy -= area * cx * cy;
  const double h = prism.height_m;
  const double per_area = mass_kg / area;  // mass per unit cross-section area
  MassProperties out;
  out.mass_kg = mass_kg;
  out.p_OBcm = {cx, cy, h / 2};
  const double zz = mass_kg * h * h / 12;
  out.I_Bcm_O << per_area * sxx + zz, -per_area * sxy, 0,  //
      -per_area * sxy, per_area * syy + zz, 0,             //
      0, 0, per_area * (sxx + syy);
  return out;
}

MassProperties mesh_mass_properties(const MeshShape& mesh, double mass_kg) {
  if (!(mass_kg > 0.0)) throw std::invalid_argument("object mass must be positive");
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // int x x^T dV about the origin
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_O_m.at(t[0]);
    const Eigen::Vector3d& b = mesh.vertices_O_m.at(t[1]);
    const Eigen::Vector3d& c = mesh.vertices_O_m.at(t[2]);
    const double det = a.dot(b.cross(c));  // 6 x the signed volume of (0, a, b, c)
    volume += det / 6;
    first += det / 24 * (a + b + c);
    const Eigen::Vector3d s = a + b + c;
    // The unit tetrahedron's covariance is (I + 1 1^T) / 120, mapped by [a b c].
    second +=
        det / 120 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0.0)) {
    throw std::invalid_argument(
        "mesh: the enclosed volume is not positive (open or inward-facing mesh)");
  }
  const double density = mass_kg / volume;
  const Eigen::Vector3d com = first / volume;
  const Eigen::Matrix3d C = density * (second - volume * com * com.transpose());
  MassProperties out;
  out.mass_kg = mass_kg;
  out.p_OBcm = com;
  out.I_Bcm_O = C.trace() * Eigen::Matrix3d::Identity() - C;
  return out;
}

}  // namespace graspkit::simulation
