// Comparisons over a set of objects (issue 19): problems given as meshes with masses, applied on
// top of the base pipeline config, and the success counts per problem and variant (planned,
// reachable with a hand, feasible) in the table, the JSON and the CSVs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../support/temp_dir.hpp"
#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/comparison/comparison_run.hpp"
#include "graspkit/comparison/comparison_spec.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

const std::string kMeshSource = GRASPKIT_SOURCE_DIR;
const std::string kConfigs = kMeshSource + "/configs";

// A comparison config read as if it were configs/<name>.
ComparisonSpec load_mesh_spec(const std::string& yaml) {
  const Config config = Config::load_string(yaml, "cmp.yaml", kConfigs);
  // Scanned once: every spec here names the same plugin folders (none beyond the build tree).
  static const PluginLoader loader(comparison_loader_options(config));
  return load_comparison(config, loader);
}

std::string mesh_spec_error(const std::string& yaml) {
  try {
    (void)load_mesh_spec(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << yaml;
  return "";
}

const std::string kMeshHeader =
    "base: spatial_auto.yaml\nvariants: [{name: a, set: {}}]\nmeasures: [{name: psi, plugin: "
    "spatial_margin}]\n";

// The x and y extent of a problem's mesh, m.
Eigen::Vector2d mesh_extent_xy(const GraspProblem& problem) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const Eigen::Vector3d& v : problem.mesh.vertices_O_m) {
    lo = lo.cwiseMin(v.head<2>());
    hi = hi.cwiseMax(v.head<2>());
  }
  return hi - lo;
}

TEST(MeshProblems, ReplaceTheBaseObjectsMeshMassAndPose) {
  const ComparisonSpec spec = load_mesh_spec(kMeshHeader + R"(
problems:
  - {mesh: objects/rounded_box.stl, mass: 0.25}
  - {name: turned, mesh: objects/rounded_box.stl, mass: 0.5, rpy: [0, 0, 1.5707963267948966],
     xyz: [0, 0, 0.001], set: {grasp.friction: 0.7}}
)");
  ASSERT_EQ(spec.problems.size(), 2u);
  EXPECT_EQ(spec.problems[0].name, "rounded_box");  // the mesh file's stem
  EXPECT_EQ(spec.problems[0].kind, "mesh");
  EXPECT_EQ(spec.problems[0].config, std::filesystem::path(kConfigs) / "spatial_auto.yaml");
  const std::string box = (std::filesystem::path(kConfigs) / "objects/rounded_box.stl").string();
  EXPECT_THAT(spec.problems[0].overrides, ::testing::Contains("object.mesh.file=" + box));

  const ComparisonVariant& a = spec.variants[0];
  const GraspProblem upright = problem_from_config(
      Config::load_file(spec.problems[0].config, cell_overrides(spec.problems[0], a)));
  const GraspProblem turned = problem_from_config(
      Config::load_file(spec.problems[1].config, cell_overrides(spec.problems[1], a)));
  EXPECT_EQ(upright.object_mass_kg, 0.25);
  EXPECT_EQ(turned.object_mass_kg, 0.5);
  EXPECT_EQ(turned.friction, 0.7);  // the problem's own set: on top
  // The shipped box is 44 x 32 x 80 mm (scripts/make_rounded_box.py): a quarter turn about z
  // swaps its x and y extents.
  EXPECT_NEAR(mesh_extent_xy(upright).x(), 0.044, 1e-6);
  EXPECT_NEAR(mesh_extent_xy(upright).y(), 0.032, 1e-6);
  EXPECT_NEAR(mesh_extent_xy(turned).x(), 0.032, 1e-6);
  EXPECT_NEAR(mesh_extent_xy(turned).y(), 0.044, 1e-6);
}

TEST(MeshProblems, BadEntriesNameTheFileAndKey) {
  const std::string problems = kMeshHeader + "problems:\n  - ";
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl}"),
              HasSubstr("cmp.yaml:5:5: problems[0].mass: missing: the object's mass in kg"));
  EXPECT_THAT(mesh_spec_error(problems + "{mass: 0.1}"),
              HasSubstr("problems[0].mesh: missing: the object's mesh file"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/no_such.stl, mass: 0.1}"),
              HasSubstr("cmp.yaml:5:12: problems[0].mesh: no such file: " + kConfigs +
                        "/objects/no_such.stl"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl, mass: -1}"),
              HasSubstr("problems[0].mass: must be >= 0"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl, mass: heavy}"),
              HasSubstr("problems[0].mass: expected a number"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl, mass: 1, rpy: [0, 1]}"),
              HasSubstr("problems[0].rpy: expected [x, y, z] in rad"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl, mass: 1, scale: 0}"),
              HasSubstr("problems[0].scale: must be > 0"));
  EXPECT_THAT(mesh_spec_error(problems + "{mesh: objects/rounded_box.stl, mass: 1, mas: 2}"),
              HasSubstr("problems[0].mas: unknown key (did you mean 'mass'"));
}

std::string read_mesh_test_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A finished cell with only the success fields set.
CellResult success_cell(bool planned, std::optional<bool> reachable, bool feasible) {
  CellResult c;
  c.done = true;
  c.planned = planned;
  c.reachable = reachable;
  c.has_hand = reachable.has_value();
  c.feasible = feasible;
  return c;
}

TEST(SuccessCounts, ReachableIsOverTheCellsWithAHand) {
  ComparisonResult r;
  r.spec.name = "objects";
  r.spec.variants = {{"a", {}}, {"b", {}}};
  r.spec.problems = {{"box", "mesh", "box.yaml", {}},
                     {"mug", "mesh", "mug.yaml", {}},
                     {"prism", "config", "prism.yaml", {}}};
  r.spec.curves_problem = "";
  r.started_utc = "2026-12-17T00:00:00Z";  // the OMPL log needs a start time
  // box: a reaches it, b plans but finds no palm pose; mug: neither plans (the selector found
  // no reachable tuple); prism: no hand, both plan.
  r.cells = {success_cell(true, true, true),         success_cell(true, false, false),
             success_cell(false, false, false),      success_cell(false, false, false),
             success_cell(true, std::nullopt, true), success_cell(true, std::nullopt, true)};
  const auto reachable = success_values(r, "reachable");
  EXPECT_EQ(reachable[0], (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(reachable[1], (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(std::isnan(reachable[2][0]) && std::isnan(reachable[2][1]));
  EXPECT_EQ(success_values(r, "planned")[0], (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(success_values(r, "feasible")[0], (std::vector<double>{1.0, 0.0}));

  const std::string table = comparison_table(r);
  EXPECT_THAT(table, ::testing::ContainsRegex("\nplanned +2/3 +2/3\n"));
  EXPECT_THAT(table, ::testing::ContainsRegex("\nreachable \\(palm found\\) +1/2 +0/2\n"));
  const nlohmann::json doc = nlohmann::json::parse(comparison_json(r));
  EXPECT_EQ(doc["stats"]["a"]["reachable"], 1);
  EXPECT_EQ(doc["stats"]["b"]["reachable"], 0);
  EXPECT_EQ(doc["stats"]["b"]["with_hand"], 2);
  EXPECT_TRUE(doc["cells"][4]["reachable"].is_null());

  test::TempDir dir;
  write_comparison(r, dir.path() / "out");
  EXPECT_EQ(read_mesh_test_file(dir.path() / "out" / "reachable.csv"),
            "problem,a,b\nbox,1,0\nmug,0,0\nprism,,\n");
}

TEST(SuccessCounts, TheHeldRowSaysWhichTrialsHadNoLift) {
  ComparisonResult r;
  r.spec.name = "objects";
  r.spec.variants = {{"a", {}}};
  r.spec.problems = {{"lifted", "mesh", "a.yaml", {}}, {"spatial", "mesh", "b.yaml", {}}};
  r.spec.simulate.samples = 2;
  r.cells = {success_cell(true, true, true), success_cell(true, true, true)};
  // Two trials lifted (one held); two without a lift report no `held`: held = not lost.
  r.cells[0].sim_runs = 2;
  r.cells[0].sim_held = 1;
  r.cells[0].sim_lifted = 2;
  r.cells[1].sim_runs = 2;
  r.cells[1].sim_held = 2;
  EXPECT_THAT(comparison_table(r),
              ::testing::ContainsRegex(
                  R"(sim held \(2 of 4 trials without a lift: not lost\) +3/4 \(75 %\))"));
  r.cells[1].sim_lifted = 2;
  EXPECT_THAT(comparison_table(r),
              ::testing::ContainsRegex(R"(sim held \(all trials\) +3/4 \(75 %\))"));
}

// A comparison's workers must not fork to read a mesh: a child forked by one thread while another
// held a lock (ASan's allocator) waits for it for ever, which hung full asan runs of
// cli.compare_mesh_problems until the reader's 120 s timeout (caught with gdb in the child's first
// malloc). Every mesh is read on the calling thread first, and the workers get that read back
// from the reader's cache. The box is copied to a fresh path, so no earlier test's read of it can
// answer for this one.
TEST(MeshProblems, WorkersReadNoMeshInAChildProcess) {
  const test::TempDir dir;
  const std::filesystem::path box = dir / "box.stl";
  std::filesystem::copy_file(std::filesystem::path(kConfigs) / "objects/rounded_box.stl", box);
  const std::string cheap =
      "{stages.contacts.with: {samples: 40, seed: 1, max_scored: 20, top_k: 1}, hand: null, "
      "stages.ik: null, stages.actuator: null}";
  const ComparisonSpec spec = load_mesh_spec(
      "base: spatial_auto.yaml\nvariants: [{name: a, set: {}}, {name: b, set: "
      "{stages.forces.plugin: min_force}}]\nmeasures: [{name: psi, plugin: spatial_margin}]\n"
      "problems:\n  - {name: one, mesh: " +
      box.string() + ", mass: 0.05, set: " + cheap + "}\n  - {name: two, mesh: " + box.string() +
      ", mass: 0.2, rpy: [0, 0, 1.5708], set: " + cheap + "}\n");
  const geometry::MeshReaderStats before = geometry::mesh_reader_stats();
  const PluginLoader loader{LoaderOptions{}};
  ComparisonOptions options;
  options.threads = 2;
  const ComparisonResult result = run_comparison(spec, loader, options);
  const geometry::MeshReaderStats after = geometry::mesh_reader_stats();
  ASSERT_EQ(result.threads, 2u);
  ASSERT_EQ(result.cells.size(), 4u);
  for (const CellResult& cell : result.cells) EXPECT_TRUE(cell.error.empty()) << cell.error;
  EXPECT_EQ(after.children_while_multithreaded - before.children_while_multithreaded, 0u);
  // One child, for the read-ahead's first cell; the other reads (the read-ahead's other three
  // cells, then each of the 4 cells' pipelines) come from the cache.
  EXPECT_EQ(after.children - before.children, 1u);
  EXPECT_GE(after.cache_hits - before.cache_hits, 4u);
}

// configs/compare_ycb.yaml names the five scans of ../shared/objects with their YCB masses.
TEST(MeshProblems, TheYcbComparisonNamesTheFiveScans) {
  const std::filesystem::path shared = std::filesystem::path(kMeshSource) / "../shared/objects";
  if (!std::filesystem::is_directory(shared)) {
    GTEST_SKIP() << "no " << shared << " (the YCB scans): compare_ycb.yaml not read";
  }
  const Config config = Config::load_file(kConfigs + "/compare_ycb.yaml");
  const PluginLoader loader(comparison_loader_options(config));
  const ComparisonSpec spec = load_comparison(config, loader);
  ASSERT_EQ(spec.problems.size(), 5u);
  // Masses from the YCB object list, as issue 19 gives them.
  const std::map<std::string, std::string> masses = {{"cracker_box", "0.411"},
                                                     {"mustard_bottle", "0.603"},
                                                     {"mug", "0.118"},
                                                     {"banana", "0.066"},
                                                     {"power_drill", "0.895"}};
  for (const ComparisonProblem& p : spec.problems) {
    ASSERT_TRUE(masses.count(p.name)) << p.name;
    EXPECT_THAT(p.overrides, ::testing::Contains("object.mass=" + masses.at(p.name))) << p.name;
  }
  EXPECT_GE(spec.variants.size(), 2u);
}

}  // namespace
}  // namespace graspkit
