// Sphere / capsule distance to a triangle mesh: FCL (BVHModel<OBBRSSd>) finds the nearest
// triangle, the nearest points on it and the inside/outside sign are computed here.
#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "edge_key.hpp"
#include "graspkit/geometry/collision.hpp"

namespace graspkit::geometry {
namespace {

using V3 = Eigen::Vector3d;

// Feature of a triangle (a, b, c) holding a nearest point.
enum Region : int { kFace = 0, kVertA, kVertB, kVertC, kEdgeAB, kEdgeBC, kEdgeCA };

struct TriPoint {
  V3 p;
  Region region;
};

// Ericson, Real-Time Collision Detection, 5.1.5, with the region it ends in.
TriPoint closest_on_triangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, kVertA};
  const V3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, kVertB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return {den > 0.0 ? V3(a + (d1 / den) * ab) : a, kEdgeAB};
  }
  const V3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, kVertC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return {den > 0.0 ? V3(a + (d2 / den) * ac) : a, kEdgeCA};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return {den > 0.0 ? V3(b + ((d4 - d3) / den) * (c - b)) : b, kEdgeBC};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return {a, kVertA};  // degenerate triangle: fall back to a vertex
  const double v = vb / sum, w = vc / sum;
  return {a + v * ab + w * ac, kFace};
}

// Closest points of segments p0p1 and q0q1 (Ericson 5.1.9): parameters s (on p) and t (on q).
void closest_segments(const V3& p0, const V3& p1, const V3& q0, const V3& q1, double& s,
                      double& t) {
  const V3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0.0 && e <= 0.0) {
    s = t = 0.0;
    return;
  }
  if (a <= 0.0) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), den = a * e - b * b;
  s = den > 0.0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

struct SegTriResult {
  V3 q;  // on the segment
  TriPoint p;
  double d;
};

SegTriResult closest_segment_triangle(const V3& s0, const V3& s1, const V3& a, const V3& b,
                                      const V3& c) {
  // Crossing: the segment meets the triangle's plane inside the triangle.
  const V3 n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0) {
    const double da = n.dot(s0 - a), db = n.dot(s1 - a);
    if ((da <= 0.0 && db >= 0.0) || (da >= 0.0 && db <= 0.0)) {
      if (da != db) {
        const V3 x = s0 + (da / (da - db)) * (s1 - s0);
        if (n.dot((b - a).cross(x - a)) >= 0.0 && n.dot((c - b).cross(x - b)) >= 0.0 &&
            n.dot((a - c).cross(x - c)) >= 0.0)
          return {x, closest_on_triangle(x, a, b, c), 0.0};
      }
    }
  }
  SegTriResult best{s0, closest_on_triangle(s0, a, b, c), 0.0};
  best.d = (best.p.p - s0).norm();
  auto consider = [&](const V3& q, const TriPoint& p) {
    const double d = (p.p - q).norm();
    if (d < best.d) best = {q, p, d};
  };
  consider(s1, closest_on_triangle(s1, a, b, c));
  const V3* verts[3] = {&a, &b, &c};
  const Region vreg[3] = {kVertA, kVertB, kVertC};
  const Region ereg[3] = {kEdgeAB, kEdgeBC, kEdgeCA};
  for (int k = 0; k < 3; ++k) {
    const V3& e0 = *verts[k];
    const V3& e1 = *verts[(k + 1) % 3];
    double s = 0.0, t = 0.0;
    closest_segments(s0, s1, e0, e1, s, t);
    const Region reg = t <= 0.0 ? vreg[k] : (t >= 1.0 ? vreg[(k + 1) % 3] : ereg[k]);
    consider(s0 + s * (s1 - s0), {e0 + t * (e1 - e0), reg});
  }
  return best;
}

V3 normalized_or_zero(const V3& v) {
  const double n = v.norm();
  return n > 0.0 ? V3(v / n) : V3::Zero();
}

// The frame FCL's capsules and cylinders are built in (centred, axis along z) for the segment
// s0 -> s1 (distinct points), in O.
fcl::Transform3d segment_frame(const V3& s0, const V3& s1) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() =
      Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), (s1 - s0).normalized()).toRotationMatrix();
  X.translation() = 0.5 * (s0 + s1);
  return X;
}

// The axis of a capsule or cylinder query mapped into O: its end points, its length and, when
// the length is positive, its segment_frame (else the identity).
struct SegmentInO {
  V3 s0, s1;
  double length = 0.0;
  fcl::Transform3d X = fcl::Transform3d::Identity();
};

// The input checks of distance_capsule and distance_cylinder (radius_m >= 0 and finite, both end
// points finite) and the mapping of the end points from W into O; nullopt when a check fails
// (the query then returns !ok).
std::optional<SegmentInO> segment_in_O(const Eigen::Isometry3d& X_OW, const V3& p_WS0,
                                       const V3& p_WS1, double radius_m) {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m) || !p_WS0.allFinite() || !p_WS1.allFinite())
    return std::nullopt;
  SegmentInO seg;
  seg.s0 = X_OW * p_WS0;
  seg.s1 = X_OW * p_WS1;
  seg.length = (seg.s1 - seg.s0).norm();
  if (seg.length > 0.0) seg.X = segment_frame(seg.s0, seg.s1);
  return seg;
}

}  // namespace

struct CollisionObject::Impl {
  std::vector<V3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> original_index;             // triangle -> index in the caller's mesh
  std::vector<V3> face_normal;                 // unit, zero when degenerate
  std::vector<V3> vertex_normal;               // angle-weighted pseudo-normals
  std::vector<std::array<V3, 3>> edge_normal;  // per triangle edge (ab, bc, ca)
  bool closed = false;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;
  std::unique_ptr<fcl::CollisionObjectd> object;  // the mesh at the identity of O
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();

  [[nodiscard]] V3 pseudo_normal(int tri, Region r) const {
    const auto& t = triangles[static_cast<std::size_t>(tri)];
    switch (r) {
      case kFace:
        return face_normal[static_cast<std::size_t>(tri)];
      case kVertA:
        return vertex_normal[static_cast<std::size_t>(t[0])];
      case kVertB:
        return vertex_normal[static_cast<std::size_t>(t[1])];
      case kVertC:
        return vertex_normal[static_cast<std::size_t>(t[2])];
      case kEdgeAB:
        return edge_normal[static_cast<std::size_t>(tri)][0];
      case kEdgeBC:
        return edge_normal[static_cast<std::size_t>(tri)][1];
      case kEdgeCA:
        return edge_normal[static_cast<std::size_t>(tri)][2];
    }
    return V3::Zero();
  }

  // Fills a ShapeDistance from the core point q (on the centre / axis, in O), the nearest surface
  // point p (in O) with its region on triangle tri, and the radius.
  void finish(ShapeDistance& out, const V3& q, const TriPoint& p, int tri, double radius,
              bool axis_crosses) const {
    const Impl& m = *this;
    const double d = (p.p - q).norm();
    const V3 n = m.pseudo_normal(tri, p.region);
    const bool inside = m.closed && !axis_crosses && (q - p.p).dot(n) < 0.0;
    out.ok = true;
    out.triangle = original_index[static_cast<std::size_t>(tri)];
    out.p_OA = p.p;
    if (axis_crosses) {
      out.signed_distance_m = -radius;  // the depth is at least the radius
    } else {
      out.signed_distance_m = (inside ? -d : d) - radius;
    }
    out.penetrating = axis_crosses || out.signed_distance_m < 0.0;
    out.distance_m = out.penetrating ? 0.0 : out.signed_distance_m;
    out.depth_m = out.penetrating ? -out.signed_distance_m : 0.0;
    if (!out.penetrating && d > 0.0)
      out.p_OB = q + (radius / d) * (p.p - q);
    else
      out.p_OB = q;
    out.p_WA = m.X_WO * out.p_OA;
    out.p_WB = m.X_WO * out.p_OB;
    out.n_W = m.X_WO.linear() * n;
  }

  // Nearest triangle to an FCL geometry placed at X_O (in O), or -1.
  [[nodiscard]] int nearest_triangle(const fcl::CollisionGeometryd& shape,
                                     const fcl::Transform3d& X_O) const {
    fcl::DistanceRequestd request;
    request.enable_nearest_points = false;
    request.enable_signed_distance = false;
    request.gjk_solver_type = fcl::GST_INDEP;
    fcl::DistanceResultd result;
    fcl::distance(model.get(), fcl::Transform3d::Identity(), &shape, X_O, request, result);
    // FCL may order the pair either way: take the primitive id that belongs to the mesh.
    if (result.o1 == model.get()) return static_cast<int>(result.b1);
    if (result.o2 == model.get()) return static_cast<int>(result.b2);
    return -1;
  }
};

CollisionObject::CollisionObject(const TriangleMesh& mesh_O) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const std::size_t nv = mesh_O.vertices_m.size();
  m.vertices = mesh_O.vertices_m;
  // Without lines (a, a, b) and zero-volume fins, whose normals would make inside/outside
  // ambiguous; triangle numbers reported to the caller are the input's.
  const TriangleMesh clean = clean_mesh(mesh_O, nullptr, &m.original_index);
  m.triangles = clean.triangles;
  if (m.triangles.empty()) return;
  const std::size_t nt = m.triangles.size();
  m.face_normal.resize(nt);
  m.vertex_normal.assign(nv, V3::Zero());
  m.edge_normal.assign(nt, {V3::Zero(), V3::Zero(), V3::Zero()});
  struct EdgeRef {
    std::uint64_t key;
    std::uint32_t tri;
    std::uint32_t k;
  };
  std::vector<EdgeRef> refs;
  refs.reserve(3 * nt);
  for (std::size_t i = 0; i < nt; ++i) {
    const auto& t = m.triangles[i];
    const V3& a = m.vertices[static_cast<std::size_t>(t[0])];
    const V3& b = m.vertices[static_cast<std::size_t>(t[1])];
    const V3& c = m.vertices[static_cast<std::size_t>(t[2])];
    const V3 n = normalized_or_zero((b - a).cross(c - a));
    m.face_normal[i] = n;
    const V3* p[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const V3 e1 = *p[(k + 1) % 3] - *p[k], e2 = *p[(k + 2) % 3] - *p[k];
      const double l1 = e1.norm(), l2 = e2.norm();
      if (l1 > 0.0 && l2 > 0.0) {
        const double angle = std::acos(std::clamp(e1.dot(e2) / (l1 * l2), -1.0, 1.0));
        m.vertex_normal[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])] += angle * n;
      }
      refs.push_back(
          {edge_key(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]),
           static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)});
    }
  }
  for (auto& v : m.vertex_normal) v = normalized_or_zero(v);
  std::sort(refs.begin(), refs.end(),
            [](const EdgeRef& x, const EdgeRef& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < refs.size();) {
    std::size_t j = i;
    V3 sum = V3::Zero();
    while (j < refs.size() && refs[j].key == refs[i].key) sum += m.face_normal[refs[j++].tri];
    sum = normalized_or_zero(sum);
    for (std::size_t k = i; k < j; ++k) m.edge_normal[refs[k].tri][refs[k].k] = sum;
    i = j;
  }
  const MeshReport report = check_mesh(clean);
  m.closed = report.consistently_oriented && report.outward;

  std::vector<fcl::Vector3d> points(m.vertices.begin(), m.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(nt);
  for (const auto& t : m.triangles)
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                      static_cast<std::size_t>(t[2]));
  m.model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  m.model->beginModel(static_cast<int>(nt), static_cast<int>(nv));
  m.model->addSubModel(points, tris);
  m.model->endModel();
  m.model->computeLocalAABB();
  m.object = std::make_unique<fcl::CollisionObjectd>(m.model, fcl::Transform3d::Identity());
}

CollisionObject::~CollisionObject() = default;
CollisionObject::CollisionObject(CollisionObject&&) noexcept = default;
CollisionObject& CollisionObject::operator=(CollisionObject&&) noexcept = default;

void CollisionObject::set_pose(const Eigen::Isometry3d& X_WO) {
  if (!impl_) return;  // moved from
  impl_->X_WO = X_WO;
  impl_->X_OW = X_WO.inverse();
}
const Eigen::Isometry3d& CollisionObject::pose() const noexcept { return impl_->X_WO; }
bool CollisionObject::empty() const noexcept { return !impl_ || !impl_->model; }
bool CollisionObject::closed() const noexcept { return impl_ && impl_->closed; }

ShapeDistance CollisionObject::distance_sphere(const V3& p_WS, double radius_m) const {
  ShapeDistance out;
  if (empty() || !(radius_m >= 0.0) || !std::isfinite(radius_m) || !p_WS.allFinite()) return out;
  const Impl& m = *impl_;
  const V3 c = m.X_OW * p_WS;
  // A point query (radius 0): FCL's sphere-triangle distance is exact, and the radius is
  // subtracted here, so FCL never sees an intersecting pair unless the centre is on the surface.
  const fcl::Sphered point(0.0);
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = c;
  const int tri = m.nearest_triangle(point, X);
  if (tri < 0) return out;
  const auto& t = m.triangles[static_cast<std::size_t>(tri)];
  const TriPoint p = closest_on_triangle(c, m.vertices[static_cast<std::size_t>(t[0])],
                                         m.vertices[static_cast<std::size_t>(t[1])],
                                         m.vertices[static_cast<std::size_t>(t[2])]);
  m.finish(out, c, p, tri, radius_m, false);
  return out;
}

ShapeDistance CollisionObject::distance_capsule(const V3& p_WS0, const V3& p_WS1,
                                                double radius_m) const {
  ShapeDistance out;
  if (empty()) return out;
  const Impl& m = *impl_;
  const std::optional<SegmentInO> seg = segment_in_O(m.X_OW, p_WS0, p_WS1, radius_m);
  if (!seg) return out;
  if (seg->length == 0.0) return distance_sphere(p_WS0, radius_m);
  // The bare axis (radius 0) through FCL: its GJK picks the nearest triangle (to ~1e-6 of GJK's
  // tolerance when two triangles are almost equally near), the exact points are computed below.
  const fcl::Capsuled segment(0.0, seg->length);
  const int tri = m.nearest_triangle(segment, seg->X);
  if (tri < 0) return out;
  const auto& t = m.triangles[static_cast<std::size_t>(tri)];
  const SegTriResult st = closest_segment_triangle(
      seg->s0, seg->s1, m.vertices[static_cast<std::size_t>(t[0])],
      m.vertices[static_cast<std::size_t>(t[1])], m.vertices[static_cast<std::size_t>(t[2])]);
  m.finish(out, st.q, st.p, tri, radius_m, st.d == 0.0);
  return out;
}

ShapeDistance CollisionObject::distance_cylinder(const V3& p_WS0, const V3& p_WS1,
                                                 double radius_m) const {
  ShapeDistance out;
  if (empty()) return out;
  const Impl& m = *impl_;
  const std::optional<SegmentInO> seg = segment_in_O(m.X_OW, p_WS0, p_WS1, radius_m);
  if (!seg || seg->length == 0.0) return out;
  const double length = seg->length;
  const fcl::Cylinderd cylinder(radius_m, length);
  const fcl::Transform3d& X = seg->X;
  // Touching: FCL's collision test (its distance query alone reported contact for a disk
  // parallel to a face 5 mm away when the cylinder's axis pointed down). Inside a closed solid
  // without touching: the centre tells.
  fcl::CollisionRequestd collide_request;
  fcl::CollisionResultd collide_result;
  fcl::collide(m.model.get(), fcl::Transform3d::Identity(), &cylinder, X, collide_request,
               collide_result);
  const bool touching = collide_result.isCollision();
  const bool inside =
      !touching && m.closed && distance_sphere(m.X_WO * X.translation(), 0.0).penetrating;
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.gjk_solver_type = fcl::GST_INDEP;
  // FCL's default (1e-6) leaves errors of a few micrometres on curved rims; 1e-9 costs ~10 %.
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  if (!touching && !inside) {
    fcl::distance(m.model.get(), fcl::Transform3d::Identity(), &cylinder, X, request, result);
  }
  const bool mesh_first = result.o1 == m.model.get();
  const int tri = mesh_first ? static_cast<int>(result.b1) : static_cast<int>(result.b2);
  out.ok = true;
  if (touching || inside) {
    // FCL gives no depth for mesh-shape pairs; the inscribed capsule's depth is a lower bound.
    const ShapeDistance core = distance_capsule(p_WS0, p_WS1, std::min(radius_m, 0.5 * length));
    out.penetrating = true;
    out.depth_m = std::max(core.penetrating ? core.depth_m : 0.0, 1e-9);
    out.signed_distance_m = -out.depth_m;
    out.p_OA = core.p_OA;
    out.p_OB = core.p_OB;
    out.triangle = core.triangle;
  } else {
    out.distance_m = result.min_distance;
    out.signed_distance_m = out.distance_m;
    out.p_OA = mesh_first ? result.nearest_points[0] : result.nearest_points[1];
    out.p_OB = mesh_first ? result.nearest_points[1] : result.nearest_points[0];
    out.triangle = tri >= 0 ? m.original_index[static_cast<std::size_t>(tri)] : -1;
  }
  out.p_WA = m.X_WO * out.p_OA;
  out.p_WB = m.X_WO * out.p_OB;
  return out;
}

}  // namespace graspkit::geometry
