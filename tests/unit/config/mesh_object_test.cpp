// object.mesh in a config: loaded, sliced at grasp.contact_height into the polygon the planar
// planners use, with errors located in the config.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../../support/temp_dir.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

// The paper's pentagon (configs/paper_pentagon.yaml), counter-clockwise, m.
const std::vector<Eigen::Vector2d> kPentagon = {
    {-0.0137, 0.0193}, {-0.0137, -0.0257}, {0.00227415046091570, -0.0266091298323270},
    {0.0293108655353287, -0.00267676388528312}, {0.0283, 0.0193}};

GraspProblem load(const test::TempDir& dir, const std::string& object) {
  const std::string yaml = "grasp: {contact_height: 0.028}\nobject:\n" + object;
  return problem_from_config(Config::load_string(yaml, "m.yaml", dir.path()));
}

std::string error_of(const test::TempDir& dir, const std::string& object) {
  try {
    load(dir, object);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

TEST(MeshObject, PentagonStlSlicesToThePrismPolygon) {
  test::TempDir dir;
  const geometry::TriangleMesh prism = geometry::prism_mesh(kPentagon, 0.100);
  ASSERT_TRUE(geometry::write_stl(prism, dir / "pentagon.stl").ok);
  const GraspProblem p = load(dir, "  mass: 0.0481\n  mesh: {file: pentagon.stl}\n");
  ASSERT_EQ(p.prism.polygon_O_m.size(), kPentagon.size());
  // The outline may start at another vertex: find the first one, then compare in order. Binary
  // STL stores float32; below 0.031 m its rounding is at most 9.3e-10 m, hence 2e-9.
  std::size_t start = 0;
  while (start < 5 && (p.prism.polygon_O_m[start] - kPentagon[0]).norm() > 2e-9) ++start;
  ASSERT_LT(start, 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_LT((p.prism.polygon_O_m[(start + i) % 5] - kPentagon[i]).norm(), 2e-9) << "vertex " << i;
  }
  EXPECT_NEAR(p.prism.height_m, 0.100, 2e-9);
  EXPECT_EQ(p.mesh.triangles.size(), prism.triangles.size());
}

TEST(MeshObject, ScaleAndPoseApply) {
  test::TempDir dir;
  // The pentagon in millimetres, lying 10 mm lower than the object frame wants it.
  std::vector<Eigen::Vector2d> mm;
  for (const auto& v : kPentagon) mm.push_back(1000.0 * v);
  geometry::TriangleMesh prism = geometry::prism_mesh(mm, 100.0);
  geometry::transform_mesh(prism, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -10.0)));
  ASSERT_TRUE(geometry::write_stl(prism, dir / "mm.stl").ok);
  const GraspProblem p = load(dir, "  mesh: {file: mm.stl, scale: 0.001, xyz: [0, 0, 0.01]}\n");
  EXPECT_EQ(p.prism.polygon_O_m.size(), 5u);
  EXPECT_NEAR(p.prism.height_m, 0.100, 1e-8);
}

TEST(MeshObject, ErrorsNameTheKeyAndTheReason) {
  test::TempDir dir;
  EXPECT_THAT(error_of(dir, "  mesh: {file: missing.stl}\n"),
              HasSubstr("m.yaml:3:16: object.mesh.file: cannot load mesh"));
  dir.write("text.stl", "not a mesh at all\n");
  EXPECT_THAT(error_of(dir, "  mesh: {file: text.stl}\n"), HasSubstr("text.stl"));
  const geometry::TriangleMesh low = geometry::prism_mesh(kPentagon, 0.010);
  ASSERT_TRUE(geometry::write_stl(low, dir / "low.stl").ok);
  EXPECT_THAT(error_of(dir, "  mesh: {file: low.stl}\n"),
              HasSubstr("the slice at grasp.contact_height = 0.028 m is empty"));
  EXPECT_THAT(error_of(dir, "  mesh: {file: low.stl}\n  prism: {height: 1, polygon: [[0,0],[1,0],[0,1]]}\n"),
              HasSubstr("give either object.prism or object.mesh, not both"));
  EXPECT_THAT(error_of(dir, "  mesh: {file: low.stl, xyz: [0, 0]}\n"),
              HasSubstr("object.mesh.xyz: needs 3 numbers"));
  EXPECT_THAT(error_of(dir, "  meshh: {file: low.stl}\n"),
              HasSubstr("object.meshh: unknown key (did you mean 'mesh'?)"));
}

}  // namespace
}  // namespace graspkit
