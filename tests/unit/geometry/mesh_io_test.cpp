// load_mesh / write_stl: round trips through assimp, and broken files as results.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/slice.hpp"

// assimp 5.2.5's ASCII STL reader leaks its half-built mesh and node (2.4 kB) when it throws on
// a truncated file (TruncatedAsciiStl); the frames are all inside libassimp.
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions() {
  return "leak:libassimp.so\n";
}

namespace graspkit::geometry {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
namespace fs = std::filesystem;

fs::path temp_dir() {
  return fs::temp_directory_path() / ("graspkit_geometry_" + std::to_string(::getpid()));
}

fs::path temp_file(const std::string& name) {
  fs::create_directories(temp_dir());
  return temp_dir() / name;
}

// Removes the files the tests wrote.
class TempCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(temp_dir(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new TempCleanup);

// configs/paper_pentagon.yaml, object.prism.polygon (A, B, C, D, E; counter-clockwise).
const std::vector<V2> kPentagon = {
    V2(-0.0137, 0.0193), V2(-0.0137, -0.0257), V2(0.00227415046091570, -0.0266091298323270),
    V2(0.0293108655353287, -0.00267676388528312), V2(0.0283, 0.0193)};
constexpr double kPentagonHeight = 0.100;

TEST(MeshIo, PentagonValuesMatchTheConfig) {
  // Guards the copy above against drift: the config must still print these digits.
  std::ifstream in(fs::path(GEOMETRY_REPO_DIR) / "configs/paper_pentagon.yaml");
  ASSERT_TRUE(in) << "configs/paper_pentagon.yaml not found";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (const char* s :
       {"[-0.0137, 0.0193]", "[-0.0137, -0.0257]", "[0.00227415046091570, -0.0266091298323270]",
        "[0.0293108655353287, -0.00267676388528312]", "[0.0283, 0.0193]", "height: 0.100"})
    EXPECT_NE(text.find(s), std::string::npos) << s;
}

// Rotates `got` so that it starts at the vertex nearest want[0], then compares vertex by vertex.
void expect_same_polygon(const std::vector<V2>& got, const std::vector<V2>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  std::size_t off = 0;
  for (std::size_t i = 1; i < got.size(); ++i)
    if ((got[i] - want[0]).norm() < (got[off] - want[0]).norm()) off = i;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const V2& g = got[(i + off) % got.size()];
    EXPECT_NEAR(g.x(), want[i].x(), tol) << "vertex " << i;
    EXPECT_NEAR(g.y(), want[i].y(), tol) << "vertex " << i;
  }
}

TEST(MeshIo, PentagonPrismRoundTripsThroughBinaryStl) {
  const TriangleMesh prism = prism_mesh(kPentagon, kPentagonHeight);
  // 2 x 5 vertices; caps 3 triangles each (n - 2), sides 2 x 5.
  ASSERT_EQ(prism.vertices_m.size(), 10u);
  ASSERT_EQ(prism.triangles.size(), 16u);
  const fs::path path = temp_file("pentagon.stl");
  const WriteResult w = write_stl(prism, path);
  ASSERT_TRUE(w.ok) << w.message;
  // 84-byte header + 50 bytes per facet.
  EXPECT_EQ(fs::file_size(path), 84u + 50u * 16u);

  const MeshLoadResult r = load_mesh(path);
  ASSERT_TRUE(r.ok) << r.message;
  // STL stores 3 vertices per facet (48); welding by position gives the 10 back.
  EXPECT_EQ(r.mesh.vertices_m.size(), 10u);
  EXPECT_EQ(r.mesh.triangles.size(), 16u);
  const MeshReport rep = check_mesh(r.mesh);
  EXPECT_TRUE(rep.watertight);
  EXPECT_TRUE(rep.consistently_oriented);
  EXPECT_TRUE(rep.outward);
  EXPECT_EQ(rep.boundary_edges, 0);
  EXPECT_EQ(rep.edge_count, 24);  // Euler: V - E + F = 2 -> 10 - 24 + 16 = 2
  // Shoelace area of the pentagon: 1.6326960655e-3 m^2, times 0.100 m = 1.6326960655e-4 m^3.
  // float32 storage perturbs each coordinate by <= 6e-8 relative, hence 1e-6 relative.
  EXPECT_NEAR(rep.volume_m3, 1.6326960655188654e-4, 1e-6 * 1.6327e-4);
  EXPECT_NEAR(polygon_area(kPentagon), 1.6326960655188654e-3, 1e-15);

  const SliceResult s = slice_mesh(r.mesh, 0.028);
  ASSERT_EQ(s.contour_count, 1);
  EXPECT_EQ(s.hole_count, 0);
  EXPECT_EQ(s.open_chain_count, 0);
  ASSERT_EQ(s.largest_outer, 0);
  // The side diagonals add one collinear point per edge (10 points); simplification at 1e-9 m
  // merges them, far below any edge length (16 mm) and above the float32 noise (9.3e-10 m).
  EXPECT_EQ(s.contours[0].points_m.size(), 10u);
  const std::vector<V2> simple = simplify_polygon(s.contours[0].points_m, 1e-9);
  EXPECT_GT(polygon_area(simple), 0.0);  // counter-clockwise
  // Vertical edges have equal x, y at both ends, so interpolation reproduces the float32
  // coordinate exactly; float32 rounding is <= 2^-30 m = 9.3e-10 m for |x| < 2^-5 m.
  expect_same_polygon(simple, kPentagon, 1e-9);
}

TEST(MeshIo, AppliesScaleThenPose) {
  const std::vector<V2> square = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  const fs::path path = temp_file("unit_cube.stl");
  ASSERT_TRUE(write_stl(prism_mesh(square, 1.0), path).ok);
  Eigen::Isometry3d X_OM = Eigen::Isometry3d::Identity();
  X_OM.linear() = Eigen::AngleAxisd(M_PI / 2, V3::UnitZ()).toRotationMatrix();
  X_OM.translation() = V3(1.0, 2.0, 3.0);
  const MeshLoadResult r = load_mesh(path, 0.001, X_OM);  // a "millimetre" file
  ASSERT_TRUE(r.ok) << r.message;
  const MeshReport rep = check_mesh(r.mesh);
  // Scaled to 1 mm, rotated +90 deg about z: x in [1 - 0.001, 1], y in [2, 2.001], z in [3, 3.001].
  EXPECT_NEAR(rep.bbox_min_m.x(), 0.999, 1e-12);
  EXPECT_NEAR(rep.bbox_max_m.x(), 1.000, 1e-12);
  EXPECT_NEAR(rep.bbox_min_m.y(), 2.000, 1e-12);
  EXPECT_NEAR(rep.bbox_max_m.y(), 2.001, 1e-12);
  EXPECT_NEAR(rep.bbox_min_m.z(), 3.000, 1e-12);
  EXPECT_NEAR(rep.bbox_max_m.z(), 3.001, 1e-12);
  EXPECT_NEAR(rep.volume_m3, 1e-9, 1e-18);  // a proper rotation keeps the orientation
  EXPECT_TRUE(rep.outward);
}

TEST(MeshIo, ObjWithTwoObjectsIsMerged) {
  const fs::path path = temp_file("two_tetrahedra.obj");
  {
    std::ofstream o(path);
    // Two unit right tetrahedra, the second shifted by 2 in x, as two OBJ objects. Each has
    // volume 1/6 and outward faces.
    o << "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
         "o second\nv 2 0 0\nv 3 0 0\nv 2 1 0\nv 2 0 1\n"
         "f 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n";
  }
  const MeshLoadResult r = load_mesh(path);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.mesh_count, 2);
  EXPECT_EQ(r.mesh.vertices_m.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 8u);
  const MeshReport rep = check_mesh(r.mesh);
  EXPECT_TRUE(rep.watertight);
  EXPECT_NEAR(rep.volume_m3, 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(rep.bbox_max_m.x(), 3.0, 0.0);
}

TEST(MeshIo, AsciiPlyWithQuadsIsTriangulated) {
  const fs::path path = temp_file("cube.ply");
  {
    std::ofstream o(path);
    // A unit cube with 6 quads, counter-clockwise seen from outside.
    o << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  }
  const MeshLoadResult r = load_mesh(path);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.mesh.vertices_m.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);  // each quad -> 2 triangles
  const MeshReport rep = check_mesh(r.mesh);
  EXPECT_TRUE(rep.consistently_oriented);
  EXPECT_NEAR(rep.volume_m3, 1.0, 1e-12);
}

// Every failure message begins with the path, so that logs point at the file.
void expect_names_file(const MeshLoadResult& r, const fs::path& path, const std::string& why) {
  std::printf("[ message  ] %s\n", r.message.c_str());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.mesh.triangles.empty());
  EXPECT_NE(r.message.find("'" + path.string() + "'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(why), std::string::npos) << r.message;
}

TEST(MeshIo, MissingFile) {
  const fs::path path = temp_file("does_not_exist.stl");
  const MeshLoadResult r = load_mesh(path);
  expect_names_file(r, path, "no such file");
}

TEST(MeshIo, TruncatedBinaryStl) {
  const fs::path good = temp_file("good.stl");
  const std::vector<V2> square = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  ASSERT_TRUE(write_stl(prism_mesh(square, 1.0), good).ok);  // 12 facets: 84 + 600 bytes
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 684u);
  const fs::path path = temp_file("truncated.stl");
  {
    std::ofstream o(path, std::ios::binary);
    o.write(bytes.data(), 84 + 50 * 3 + 20);  // the header promises 12 facets, 3.4 follow
  }
  const MeshLoadResult r = load_mesh(path);
  expect_names_file(r, path, "assimp");
}

TEST(MeshIo, TextFileNamedStl) {
  const fs::path path = fs::path(GEOMETRY_FIXTURES_DIR) / "not_a_mesh.stl";
  ASSERT_TRUE(fs::exists(path));
  expect_names_file(load_mesh(path), path, "assimp");
}

TEST(MeshIo, TruncatedAsciiStl) {
  const fs::path path = fs::path(GEOMETRY_FIXTURES_DIR) / "truncated_ascii.stl";
  ASSERT_TRUE(fs::exists(path));
  const MeshLoadResult r = load_mesh(path);
  std::printf("[ message  ] %s\n", r.message.c_str());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("'" + path.string() + "'"), std::string::npos) << r.message;
}

TEST(MeshIo, ObjWithoutFaces) {
  const fs::path path = fs::path(GEOMETRY_FIXTURES_DIR) / "empty.obj";
  ASSERT_TRUE(fs::exists(path));
  const MeshLoadResult r = load_mesh(path);
  std::printf("[ message  ] %s\n", r.message.c_str());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("'" + path.string() + "'"), std::string::npos) << r.message;
}

TEST(MeshIo, ZeroByteFile) {
  const fs::path path = temp_file("zero.obj");
  { std::ofstream o(path); }
  expect_names_file(load_mesh(path), path, "empty");
}

TEST(MeshIo, BadScale) {
  const fs::path path = fs::path(GEOMETRY_FIXTURES_DIR) / "empty.obj";
  expect_names_file(load_mesh(path, 0.0), path, "scale");
  expect_names_file(load_mesh(path, std::nan("")), path, "scale");
}

TEST(MeshIo, WriteToMissingDirectoryFails) {
  const fs::path path = temp_file("no_such_dir") / "x.stl";
  const WriteResult w = write_stl(prism_mesh(kPentagon, 0.1), path);
  EXPECT_FALSE(w.ok);
  EXPECT_NE(w.message.find(path.string()), std::string::npos) << w.message;
}

}  // namespace
}  // namespace graspkit::geometry
