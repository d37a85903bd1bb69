// Comparisons a plugin author can trust (issue 17): plugin folders named by the comparison and
// its pipeline configs, a variant that switches a stage's plugin drops the old plugin's with:,
// statistics over the problems every variant has a value for, and the measures' declared units.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../../support/temp_dir.hpp"
#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/comparison/comparison_run.hpp"
#include "graspkit/comparison/comparison_spec.hpp"
#include "graspkit/host/plugin_error.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kTrustSource = GRASPKIT_SOURCE_DIR;
const std::string kTrustFixtures = GRASPKIT_FIXTURE_PLUGIN_DIR;

// A planner-only pipeline config (the paper's pentagon without the hand), written to `dir`.
std::filesystem::path write_planar_base(const test::TempDir& dir, const std::string& name,
                                        const std::string& extra) {
  return dir.write(name, extra + R"(
fingertip: {radius: 0.012, stiffness: 4.2e+5}
grasp: {friction: 0.5, f_max: 5.0, phi: 0.25, contact_height: 0.028}
object:
  mass: 0.0481
  prism:
    height: 0.100
    polygon: [[-0.0137, 0.0193], [-0.0137, -0.0257], [0.00227415, -0.02660913],
              [0.02931087, -0.00267676], [0.0283, 0.0193]]
stages:
  contacts: {plugin: fixed, with: {points: [[0.0120, -0.0180], [-0.0137, -0.00130], [0.00172, 0.0193]], normals: [[-0.663, 0.749], [1.0, 0.0], [0.0, -1.0]]}}
  forces:   {plugin: pinv_polygon, with: {maximize_psi: false}}
)");
}

// GRASPKIT_PLUGIN_PATH set for one scope, restored after.
class ScopedPluginPath {
 public:
  explicit ScopedPluginPath(const std::string& value) {
    if (const char* old = std::getenv("GRASPKIT_PLUGIN_PATH")) old_ = old;
    setenv("GRASPKIT_PLUGIN_PATH", value.c_str(), 1);
  }
  ~ScopedPluginPath() {
    if (old_) {
      setenv("GRASPKIT_PLUGIN_PATH", old_->c_str(), 1);
    } else {
      unsetenv("GRASPKIT_PLUGIN_PATH");
    }
  }
  ScopedPluginPath(const ScopedPluginPath&) = delete;
  ScopedPluginPath& operator=(const ScopedPluginPath&) = delete;

 private:
  std::optional<std::string> old_;
};

ComparisonSpec load_trust_spec(const std::filesystem::path& file) {
  const Config config = Config::load_file(file);
  const PluginLoader loader(comparison_loader_options(config));
  return load_comparison(config, loader);
}

TEST(ComparisonPluginPaths, TheComparisonConfigNamesPluginFolders) {
  const ScopedPluginPath no_environment("");
  test::TempDir dir;
  write_planar_base(dir, "base.yaml", "");
  // throws_on_call is an IndexEvaluator found only in the fixture folder.
  const auto file = dir.write("cmp.yaml", "plugin_paths: [" + kTrustFixtures +
                                              "]\nbase: base.yaml\n"
                                              "measures: [{name: odd, plugin: throws_on_call}]\n");
  const ComparisonSpec spec = load_trust_spec(file);
  ASSERT_EQ(spec.measures.size(), 1u);
  EXPECT_EQ(spec.measures[0].plugin, "throws_on_call");
}

TEST(ComparisonPluginPaths, TheBaseConfigsPluginFoldersServeStagesAndMeasures) {
  const ScopedPluginPath no_environment("");
  test::TempDir dir;
  write_planar_base(dir, "base.yaml", "plugin_paths: [" + kTrustFixtures + "]\n");
  const auto file = dir.write("cmp.yaml",
                              "base: base.yaml\n"
                              "variants: [{name: echo, set: {stages.forces: {plugin: echo_forces, "
                              "with: {gain: 2.5}}}}]\n"
                              "measures: [{name: psi, plugin: contact_margin}]\n");
  const Config config = Config::load_file(file);
  const PluginLoader loader(comparison_loader_options(config));
  const ComparisonSpec spec = load_comparison(config, loader);
  validate_comparison(spec, loader);
  const ComparisonResult result = run_comparison(spec, loader);
  ASSERT_EQ(result.done(), 1u);
  // echo_forces (found only in the base's folder) gives every finger its gain, 2.5 N, which does
  // not balance the paper's contacts: the host's result check refuses the plan, naming the
  // plugin and the library it was loaded from.
  EXPECT_THAT(result.cell(0, 0).reason,
              ::testing::HasSubstr("forces plugin 'echo_forces' (graspkit_fixture_good.so): the "
                                   "forces are not in equilibrium"));
}

TEST(ComparisonPluginPaths, SearchOrderIsEnvironmentComparisonThenItsPipelineConfigs) {
  test::TempDir dir;
  const std::string env_dir = (dir.path() / "from_env").string();
  const std::string cmp_dir = (dir.path() / "from_comparison").string();
  const std::string base_dir = (dir.path() / "from_base").string();
  write_planar_base(dir, "base.yaml", "plugin_paths: [from_base, " + kTrustFixtures + "]\n");
  const auto file = dir.write("cmp.yaml",
                              "plugin_paths: [from_comparison]\nbase: base.yaml\n"
                              "measures: [{name: odd, plugin: throws_on_call}]\n");
  const ScopedPluginPath environment(env_dir);
  const Config config = Config::load_file(file);
  const PluginLoader loader(comparison_loader_options(config));
  const auto& dirs = loader.search_dirs();
  ASSERT_GE(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], env_dir);
  EXPECT_EQ(dirs[1], cmp_dir);
  EXPECT_EQ(dirs[2], base_dir);
  EXPECT_EQ(dirs[3], kTrustFixtures);
  EXPECT_EQ(load_comparison(config, loader).measures[0].plugin, "throws_on_call");
}

TEST(ComparisonPluginPaths, EnvironmentStillWorks) {
  const ScopedPluginPath environment(kTrustFixtures);
  test::TempDir dir;
  write_planar_base(dir, "base.yaml", "");
  const auto file =
      dir.write("cmp.yaml", "base: base.yaml\nmeasures: [{name: odd, plugin: throws_on_call}]\n");
  EXPECT_EQ(load_trust_spec(file).measures[0].plugin, "throws_on_call");
}

// A problem whose forces stage has a with: block, and variants that switch its plugin.
struct SwitchedStage {
  test::TempDir dir;
  ComparisonSpec spec;
  SwitchedStage() {
    write_planar_base(dir, "base.yaml", "");
    const auto file = dir.write("cmp.yaml",
                                "base: base.yaml\n"
                                "variants:\n"
                                "  - {name: eq15, set: {}}\n"
                                "  - {name: exact, set: {stages.forces.plugin: exact_max_psi}}\n"
                                "  - {name: own_with, set: [stages.forces.plugin=exact_max_psi, "
                                "\"stages.forces.with={n_min: 0.02}\"]}\n"
                                "  - {name: same, set: {stages.forces.plugin: pinv_polygon}}\n"
                                "measures: [{name: psi, plugin: contact_margin}]\n");
    spec = load_trust_spec(file);
  }
};

TEST(VariantStageSwitch, DropsTheOldPluginsWithUnlessTheVariantSetsIt) {
  SwitchedStage s;
  const ComparisonProblem& p = s.spec.problems[0];
  std::vector<DroppedWith> dropped;
  const auto exact = cell_overrides(p, s.spec.variants[1], &dropped);
  EXPECT_EQ(exact, (std::vector<std::string>{"stages.forces.with={}",
                                             "stages.forces.plugin=exact_max_psi"}));
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].stage, "forces");
  EXPECT_EQ(dropped[0].from_plugin, "pinv_polygon");
  EXPECT_EQ(dropped[0].to_plugin, "exact_max_psi");
  EXPECT_EQ(dropped[0].keys, std::vector<std::string>{"maximize_psi"});
  EXPECT_THAT(dropped_with_text("exact", dropped[0]),
              HasSubstr("variant 'exact': stages.forces.plugin is exact_max_psi, not the "
                        "problem's pinv_polygon, so pinv_polygon's stages.forces.with "
                        "{maximize_psi} is dropped"));
  // Its own with:, or the same plugin: nothing dropped, the overrides as written.
  for (std::size_t v : {std::size_t{0}, std::size_t{2}, std::size_t{3}}) {
    std::vector<DroppedWith> none;
    EXPECT_EQ(cell_overrides(p, s.spec.variants[v], &none), s.spec.variants[v].overrides);
    EXPECT_TRUE(none.empty()) << s.spec.variants[v].name;
  }
}

TEST(VariantStageSwitch, SwitchedVariantsPlanAndTheSummarySaysWhatWasDropped) {
  SwitchedStage s;
  const PluginLoader loader{LoaderOptions{}};
  // Before: exact_max_psi was given pinv_polygon's maximize_psi and refused it.
  validate_comparison(s.spec, loader);
  const ComparisonResult r = run_comparison(s.spec, loader);
  ASSERT_EQ(r.done(), 4u);
  for (std::size_t v = 0; v < 4; ++v) EXPECT_TRUE(r.cell(0, v).planned) << r.cell(0, v).reason;
  // `same` keeps maximize_psi: false, so it plans Eq. 15's forces exactly as eq15 does.
  EXPECT_EQ(r.cell(0, 3).normal_n, r.cell(0, 0).normal_n);
  EXPECT_EQ(r.cell(0, 3).method_used, r.cell(0, 0).method_used);
  const nlohmann::json doc = nlohmann::json::parse(comparison_json(r));
  EXPECT_TRUE(doc["variants"][0]["dropped_with"].empty());
  ASSERT_EQ(doc["variants"][1]["dropped_with"].size(), 1u);
  EXPECT_EQ(doc["variants"][1]["dropped_with"][0]["stage"], "forces");
  EXPECT_EQ(doc["variants"][1]["dropped_with"][0]["from"], "pinv_polygon");
  EXPECT_EQ(doc["variants"][1]["dropped_with"][0]["keys"][0], "maximize_psi");
  EXPECT_TRUE(doc["variants"][2]["dropped_with"].empty());
}

// Two variants on three problems; b did not plan the third. Independent numbers: a's psi is
// 1, 2, 100 and b's 3, 4; over the two common problems the medians are 1.5 and 3.5, while a's
// own median (over its three) is 2.
ComparisonResult two_variants_three_problems(const std::string& statistics) {
  ComparisonResult r;
  r.spec.name = "synthetic";
  r.spec.variants = {{"a", {}}, {"b", {}}};
  for (const char* name : {"p1", "p2", "p3"}) r.spec.problems.push_back({name, "config", {}, {}});
  // A measure built by hand declares no outputs: its row says "[?]", never a guessed unit.
  r.spec.measures.push_back({"psi", "contact_margin", Params{}, {{"samples", ""}}});
  r.spec.statistics = statistics;
  const double psi[3][2] = {{1, 3}, {2, 4}, {100, std::nan("")}};
  for (std::size_t p = 0; p < 3; ++p) {
    for (std::size_t v = 0; v < 2; ++v) {
      CellResult c;
      c.done = true;
      c.planned = std::isfinite(psi[p][v]);
      c.feasible = c.planned;
      c.time_s = {{"total", 0.001 * static_cast<double>(p + 1)}};
      if (c.planned) {
        MeasureValue m;
        m.primary = "psi";
        m.scalars["psi"] = psi[p][v];
        c.measures.push_back(m);
      }
      r.cells.push_back(c);
    }
  }
  return r;
}

TEST(CommonSubset, MediansAreOverTheProblemsEveryVariantPlanned) {
  const ComparisonResult r = two_variants_three_problems("common");
  const std::string table = comparison_table(r);
  EXPECT_THAT(table,
              ::testing::ContainsRegex("psi.psi \\[\\?\\]  median \\(2 common\\) +1.5 +3.5"));
  EXPECT_THAT(table, ::testing::ContainsRegex("planned +3/3 +2/3"));
  EXPECT_THAT(table, HasSubstr("over the problems every variant has a value for"));
  const nlohmann::json doc = nlohmann::json::parse(comparison_json(r));
  const nlohmann::json& m = doc["measures"][0];
  EXPECT_EQ(m["statistics"], "common");
  EXPECT_EQ(m["common_count"], 2);
  EXPECT_EQ(m["summary"]["a"]["median"], 1.5);
  EXPECT_EQ(m["summary"]["a"]["count"], 2);
  EXPECT_EQ(m["summary"]["b"]["median"], 3.5);
  EXPECT_EQ(m["summary_per_variant"]["a"]["median"], 2.0);
  EXPECT_EQ(m["summary_per_variant"]["a"]["count"], 3);
  EXPECT_EQ(doc["stats"]["b"]["planned"], 2);
  EXPECT_EQ(doc["statistics"]["set"], "common");
  EXPECT_EQ(doc["statistics"]["time_common_count"]["total"], 3);
}

TEST(CommonSubset, PerVariantKeepsEachVariantsOwnProblems) {
  const ComparisonResult r = two_variants_three_problems("per_variant");
  const std::string table = comparison_table(r);
  EXPECT_THAT(table, ::testing::ContainsRegex(
                         "psi.psi \\[\\?\\]  median \\(each variant's own\\) +2 +3.5"));
  const nlohmann::json doc = nlohmann::json::parse(comparison_json(r));
  EXPECT_EQ(doc["measures"][0]["summary"]["a"]["median"], 2.0);
  EXPECT_EQ(doc["statistics"]["set"], "per_variant");
}

TEST(CommonSubset, StatisticsKeyIsChecked) {
  test::TempDir dir;
  write_planar_base(dir, "base.yaml", "");
  const auto bad = dir.write("cmp.yaml", "base: base.yaml\nstatistics: mean\n");
  try {
    (void)load_trust_spec(bad);
    ADD_FAILURE() << "statistics: mean was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cmp.yaml:2:13: statistics: expected common"));
  }
  const auto good = dir.write("ok.yaml", "base: base.yaml\nstatistics: per_variant\n");
  EXPECT_EQ(load_trust_spec(good).statistics, "per_variant");
}

TEST(MeasureUnits, TheTableStatesTheKeptBoundAndTheFeasibleRowOnlySaysHandWithOne) {
  test::TempDir dir;
  write_planar_base(dir, "base.yaml", "");
  // The default measures: monte_carlo_contact keeps its declared default bound, 2 mm.
  const auto file = dir.write("cmp.yaml", "base: base.yaml\nvariants: [{name: a, set: {}}]\n");
  const ComparisonSpec spec = load_trust_spec(file);
  ASSERT_EQ(spec.measures[2].name, "kept");
  EXPECT_EQ(spec.measures[2].units.at("max_translation"), "m");
  EXPECT_EQ(spec.measures[2].units.at("samples"), "");
  const PluginLoader loader{LoaderOptions{}};
  const ComparisonResult r = run_comparison(spec, loader);
  const std::string table = comparison_table(r);
  EXPECT_THAT(table,
              HasSubstr("kept: monte_carlo_contact with max_translation 0.002 m, phi -1 rad"));
  EXPECT_THAT(table, ::testing::ContainsRegex("\nfeasible +1/1"));
  EXPECT_THAT(table, Not(HasSubstr("with hand")));
  const nlohmann::json doc = nlohmann::json::parse(comparison_json(r));
  EXPECT_EQ(doc["measures"][2]["units"]["max_translation"], "m");
}

TEST(MeasureUnits, MixedProblemsCountThoseWithAHand) {
  // compare_tiny: the paper's pentagon with its hand and three generated problems without.
  const Config config =
      Config::load_file(kTrustSource + "/tests/fixtures/configs/compare_tiny.yaml",
                        {"problems=[base, {random_planar: {count: 1, seed: 7}}]", "repeats=1"});
  const PluginLoader loader(comparison_loader_options(config));
  const ComparisonResult r = run_comparison(load_comparison(config, loader), loader);
  EXPECT_THAT(comparison_table(r), HasSubstr("feasible (1 of 2 problems with hand)"));
}

}  // namespace
}  // namespace graspkit
