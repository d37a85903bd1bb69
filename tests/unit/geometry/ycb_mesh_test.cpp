// The real scanned meshes (YCB google_16k, in ../shared/objects relative to the project root;
// see SOURCES.md there; skipped, naming the folder, when it is absent): load, report, slice,
// outline, distance. Reference counts and volumes are SOURCES.md's, computed independently there
// (a pure-python parser).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "graspkit/geometry/collision.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"

namespace graspkit::geometry {
namespace {

namespace fs = std::filesystem;
using V3 = Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Expected {
  const char* file;
  int welded_vertices;     // SOURCES.md, "welded"
  int non_manifold_edges;  // SOURCES.md, "nonmanifold_e"
  int degenerate;          // SOURCES.md, "degen"
  double volume_m3;        // SOURCES.md, 6 significant digits
  int loops[3];            // SOURCES.md, closed loops at 25/50/75 % of the height
};

const Expected kMeshes[] = {
    {"cracker_box.obj", 8194, 0, 0, 0.00217329, {1, 1, 1}},
    {"mug.obj", 8185, 3, 6, 0.000138121, {3, 3, 3}},
    {"mustard_bottle.stl", 8193, 1, 2, 0.000612039, {1, 1, 1}},
    {"power_drill.stl", 8193, 1, 2, 0.000580897, {1, 1, 14}},
    {"banana.ply", 8194, 0, 0, 0.000171533, {1, 1, 1}},
};

class YcbMesh : public ::testing::TestWithParam<Expected> {};

TEST_P(YcbMesh, LoadsReportsAndSlices) {
  const fs::path dir = GRASPKIT_OBJECTS_DIR;
  if (!fs::is_directory(dir)) GTEST_SKIP() << "object meshes folder not found: " << dir;
  const Expected& x = GetParam();
  const fs::path path = dir / x.file;
  ASSERT_TRUE(fs::exists(path)) << path;

  auto t0 = Clock::now();
  const MeshLoadResult r = load_mesh(path);
  const double load_ms = ms_since(t0);
  ASSERT_TRUE(r.ok) << r.message;
  t0 = Clock::now();
  const MeshReport rep = check_mesh(r.mesh);
  const double check_ms = ms_since(t0);
  std::printf("[ ycb      ] %-18s imported %d vertices -> %s\n", x.file, r.imported_vertices,
              describe(rep).c_str());
  EXPECT_EQ(rep.triangle_count, 16384);
  EXPECT_EQ(rep.vertex_count, x.welded_vertices);
  EXPECT_EQ(rep.non_manifold_edges, x.non_manifold_edges);
  EXPECT_EQ(rep.degenerate_triangles, x.degenerate);
  EXPECT_EQ(rep.boundary_edges, 0);
  EXPECT_TRUE(rep.watertight);
  EXPECT_TRUE(rep.outward);
  // Printed to 6 significant digits: half a unit of the 6th digit is 5e-6 relative.
  EXPECT_NEAR(rep.volume_m3, x.volume_m3, 5e-6 * x.volume_m3);

  // The scan defects (SOURCES.md) are lines (a, a, b) and zero-volume fins left by welding:
  // cleaned, every mesh is a closed, consistently oriented 2-manifold.
  CleanStats stats;
  const MeshReport cleaned = check_mesh(clean_mesh(r.mesh, &stats));
  std::printf("[ ycb      ] %-18s clean_mesh: %d lines, %d fin pairs dropped -> %s\n", x.file,
              stats.repeated_index, stats.fin_pairs,
              cleaned.consistently_oriented ? "closed 2-manifold" : "still defective");
  EXPECT_EQ(stats.repeated_index, x.degenerate);
  EXPECT_EQ(stats.fin_pairs, x.non_manifold_edges);
  EXPECT_TRUE(cleaned.consistently_oriented);
  EXPECT_EQ(cleaned.degenerate_triangles, 0);
  EXPECT_NEAR(cleaned.volume_m3, rep.volume_m3, 1e-12 * rep.volume_m3);

  const double zmin = rep.bbox_min_m.z(), h = rep.bbox_max_m.z() - zmin;
  double slice_ms = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double z = zmin + 0.25 * (k + 1) * h;
    t0 = Clock::now();
    const SliceResult s = slice_mesh(r.mesh, z);
    slice_ms += ms_since(t0);
    std::size_t points = 0;
    for (const auto& c : s.contours) points += c.points_m.size();
    const auto outline = planar_outline(s, 5e-4);
    const Contour* outer = s.largest_outer_contour();
    std::printf(
        "[ ycb      ] %-18s z = %.4f m: %d contours (%d holes, %d open, %d degenerate), "
        "%zu points; largest outer %.2f cm^2; outline(0.5 mm) %zu vertices\n",
        x.file, z, s.contour_count, s.hole_count, s.open_chain_count, s.degenerate_contours, points,
        outer ? outer->area_m2 * 1e4 : 0.0, outline.size());
    EXPECT_GE(s.contour_count, 1);
    EXPECT_EQ(s.contour_count, x.loops[k]) << "at " << 25 * (k + 1) << " %";
    EXPECT_EQ(s.open_chain_count, 0);
    ASSERT_NE(outer, nullptr);
    EXPECT_GE(outline.size(), 3u);
    EXPECT_GT(polygon_area(outline), 0.0);
    EXPECT_LE(polygon_area(outline), polygon_area(convex_hull(outer->points_m)) + 1e-15);
  }

  t0 = Clock::now();
  const CollisionObject obj(r.mesh);
  const double bvh_ms = ms_since(t0);
  EXPECT_TRUE(obj.closed());
  // Spheres on a ring around the bbox centre, 5 cm outside the bbox radius: all apart.
  const V3 centre = 0.5 * (rep.bbox_min_m + rep.bbox_max_m);
  const double ring = 0.5 * (rep.bbox_max_m - rep.bbox_min_m).norm() + 0.05;
  const int reps = 500;
  t0 = Clock::now();
  int apart = 0;
  for (int i = 0; i < reps; ++i) {
    const double a = 2 * M_PI * i / reps;
    const ShapeDistance d =
        obj.distance_sphere(centre + ring * V3(std::cos(a), std::sin(a), 0.0), 0.012);
    apart += d.ok && !d.penetrating && d.distance_m > 0.0 ? 1 : 0;
  }
  const double sphere_us = 1e3 * ms_since(t0) / reps;
  EXPECT_EQ(apart, reps);
  std::printf(
      "[ ycb      ] %-18s load %.1f ms, check %.2f ms, slice %.3f ms each, BVH %.1f ms, "
      "sphere distance %.1f us\n",
      x.file, load_ms, check_ms, slice_ms / 3, bvh_ms, sphere_us);
  // And one inside: the centre of the cracker box's bbox is inside the box.
  if (std::string(x.file) == "cracker_box.obj") {
    const ShapeDistance in = obj.distance_sphere(centre, 0.005);
    EXPECT_TRUE(in.penetrating);
    EXPECT_GT(in.depth_m, 0.03);  // the box is 7.2 cm thick: its centre is > 3 cm inside
  }
}

INSTANTIATE_TEST_SUITE_P(Objects, YcbMesh, ::testing::ValuesIn(kMeshes),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                           std::string n = info.param.file;
                           for (char& c : n)
                             if (c == '.') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace graspkit::geometry
