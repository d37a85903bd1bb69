// graspkit compare's library side: reading a comparison, generating problems, running cells in
// parallel, stopping, and the statistics behind the table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../support/temp_dir.hpp"
#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/comparison/comparison_run.hpp"
#include "graspkit/comparison/comparison_spec.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

const std::string kSource = GRASPKIT_SOURCE_DIR;
const std::string kTiny = kSource + "/tests/fixtures/configs/compare_tiny.yaml";

ComparisonSpec load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const Config config = Config::load_file(file, overrides);
  const PluginLoader loader(loader_options(config));
  return load_comparison(config, loader);
}

ComparisonSpec load_text(const std::string& yaml) {
  const Config config = Config::load_string(yaml, "cmp.yaml", kSource + "/configs");
  const PluginLoader loader(loader_options(config));
  return load_comparison(config, loader);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return "";
}

ComparisonResult run(const ComparisonSpec& spec, std::size_t threads,
                     const std::atomic<bool>* stop = nullptr,
                     std::function<void(std::size_t, std::size_t)> progress = {}) {
  const PluginLoader loader{LoaderOptions{}};
  ComparisonOptions options;
  options.threads = threads;
  options.stop = stop;
  options.progress = std::move(progress);
  return run_comparison(spec, loader, options);
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ComparisonSpec, ReadsTheTinyConfig) {
  const ComparisonSpec spec = load(kTiny);
  ASSERT_EQ(spec.variants.size(), 3u);
  EXPECT_EQ(spec.variants[0].name, "eq15");
  EXPECT_EQ(spec.variants[0].overrides,
            std::vector<std::string>{"stages.forces.with={maximize_psi: false}"});
  EXPECT_EQ(spec.variants[1].overrides,
            std::vector<std::string>{"stages.forces.with={maximize_psi: true}"});
  ASSERT_EQ(spec.problems.size(), 4u);
  EXPECT_EQ(spec.problems[0].name, "paper_pentagon");
  EXPECT_EQ(spec.problems[1].name, "random-s7-1");
  EXPECT_EQ(spec.problems[1].kind, "random_planar");
  ASSERT_EQ(spec.measures.size(), 3u);
  EXPECT_EQ(spec.measures[2].params.get_int("samples"), 2000);
  EXPECT_EQ(spec.sweep.translations_m, (std::vector<double>{0.002, 0.008}));
  EXPECT_EQ(spec.repeats, 2);
  EXPECT_EQ(spec.curves_problem, "paper_pentagon");
}

TEST(ComparisonSpec, ErrorsNameTheKey) {
  EXPECT_THAT(error_of([] { load_text("base: paper_pentagon.yaml\nvariant: []\n"); }),
              HasSubstr("cmp.yaml:2:1: variant: unknown key (did you mean 'variants'?)"));
  EXPECT_THAT(error_of([] { load_text("variants: []\n"); }), HasSubstr("base: missing"));
  EXPECT_THAT(error_of([] { load_text("base: nothere.yaml\n"); }), HasSubstr("base: no such file"));
  EXPECT_THAT(error_of([] {
                load_text("base: paper_pentagon.yaml\nmeasures: [{name: m, plugin: analytic}]\n");
              }),
              HasSubstr("measures[0].plugin: 'analytic' is a graspkit.IkSolver; a measure needs an "
                        "graspkit.IndexEvaluator"));
  EXPECT_THAT(error_of([] {
                load_text("base: paper_pentagon.yaml\nvariants: [{name: a, set: {}}, {name: a}]\n");
              }),
              HasSubstr("variants[1].name: 'a' is used twice"));
  EXPECT_THAT(error_of([] { load_text("base: paper_pentagon.yaml\nvariants: [{name: 'a b'}]\n"); }),
              HasSubstr("'a b' is not a name"));
  EXPECT_THAT(error_of([] { load_text("base: paper_pentagon.yaml\nsimulate: {samples: -1}\n"); }),
              HasSubstr("simulate.samples"));
  EXPECT_THAT(error_of([] {
                load_text("base: paper_pentagon.yaml\nproblems: [{random_planar: {count: 0}}]\n");
              }),
              HasSubstr("problems[0].random_planar.count: must be >= 1"));
}

TEST(ComparisonSpec, VariantFlagsKeepBracketsTogether) {
  const ComparisonVariant v =
      parse_variant_flag("off:stages.actuator.with.initial_offset=[0.001,0.002,0],grasp.phi=0.2");
  EXPECT_EQ(v.name, "off");
  EXPECT_EQ(v.overrides,
            (std::vector<std::string>{"stages.actuator.with.initial_offset=[0.001,0.002,0]",
                                      "grasp.phi=0.2"}));
  EXPECT_THAT(error_of([] { parse_variant_flag("nocolon"); }),
              HasSubstr("--variant nocolon: expected NAME:KEY=VALUE"));
  EXPECT_THAT(error_of([] { parse_variant_flag("a:grasp.phi"); }),
              HasSubstr("'grasp.phi' is not KEY=VALUE"));
}

// Independent of the generator: every contact lies on an edge of its convex, counter-clockwise
// polygon, its normal is the edge's inward normal, and the problem plans as a pipeline config.
TEST(RandomPlanarProblems, ContactsLieOnEdgesWithInwardNormals) {
  const std::string base = kSource + "/configs/paper_pentagon.yaml";
  const auto problems = random_planar_problems(base, {}, 20, 3, false);
  ASSERT_EQ(problems.size(), 20u);
  EXPECT_EQ(problems[4].name, "random-s3-05");
  EXPECT_EQ(random_planar_problems(base, {}, 20, 3, false)[7].overrides, problems[7].overrides);
  EXPECT_NE(random_planar_problems(base, {}, 20, 4, false)[7].overrides, problems[7].overrides);
  const PluginLoader loader{LoaderOptions{}};
  for (const ComparisonProblem& p : problems) {
    const Config config = Config::load_file(p.config, p.overrides);
    EXPECT_FALSE(config.root()["hand"].IsDefined() && !config.root()["hand"].IsNull()) << p.name;
    const PlanResult plan = Pipeline(config, loader).plan();
    ASSERT_EQ(plan.contacts.contacts.size(), 3u) << p.name;
    const auto& v = plan.problem.prism.polygon_O_m;
    for (std::size_t e = 0; e < v.size(); ++e) {
      const Eigen::Vector2d a = v[e], b = v[(e + 1) % v.size()], c = v[(e + 2) % v.size()];
      const Eigen::Vector2d ab = b - a, bc = c - b;
      EXPECT_GT(ab.x() * bc.y() - ab.y() * bc.x(), 0.0) << p.name << " is not convex ccw at " << e;
    }
    for (const Contact& contact : plan.contacts.contacts) {
      double best = 1e9;
      Eigen::Vector2d inward = Eigen::Vector2d::Zero();
      for (std::size_t e = 0; e < v.size(); ++e) {
        const Eigen::Vector2d a = v[e], b = v[(e + 1) % v.size()];
        const Eigen::Vector2d p2 = contact.p_OC.head<2>();
        const double s = std::clamp((p2 - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        const double d = (p2 - (a + s * (b - a))).norm();
        if (d < best) best = d, inward = Eigen::Vector2d(-(b - a).y(), (b - a).x()).normalized();
      }
      EXPECT_LT(best, 1e-15) << p.name;
      EXPECT_NEAR(contact.n_hat_O.head<2>().dot(inward), 1.0, 1e-12) << p.name;
      EXPECT_DOUBLE_EQ(contact.p_OC.z(), 0.028) << p.name;  // the template's contact_height
    }
    // The generator promises force closure; planning the equilibrium needs it.
    EXPECT_TRUE(plan.feasible) << p.name << ": " << plan.reason;
  }
}

class TinyComparison : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new ComparisonSpec(load(kTiny));
    one_ = new ComparisonResult(run(*spec_, 1));
  }
  static void TearDownTestSuite() {
    delete one_;
    delete spec_;
  }
  static ComparisonSpec* spec_;
  static ComparisonResult* one_;
};
ComparisonSpec* TinyComparison::spec_ = nullptr;
ComparisonResult* TinyComparison::one_ = nullptr;

// Each cell equals planning that variant on that problem by itself and evaluating the measure.
TEST_F(TinyComparison, CellsEqualPlanningEachVariantAlone) {
  ASSERT_EQ(one_->done(), 12u);
  EXPECT_FALSE(one_->interrupted);
  const PluginLoader loader{LoaderOptions{}};
  for (std::size_t p = 0; p < spec_->problems.size(); ++p) {
    for (std::size_t v = 0; v < spec_->variants.size(); ++v) {
      std::vector<std::string> overrides = spec_->problems[p].overrides;
      for (const auto& o : spec_->variants[v].overrides) overrides.push_back(o);
      const Config config = Config::load_file(spec_->problems[p].config, overrides);
      const PlanResult plan = Pipeline(config, loader).plan();
      const CellResult& cell = one_->cell(p, v);
      ASSERT_TRUE(cell.planned) << cell.reason;
      EXPECT_EQ(cell.feasible, plan.feasible);
      EXPECT_EQ(cell.normal_n, plan.forces.normal_n);
      const auto margin =
          loader.create<IndexEvaluator>("contact_margin", spec_->measures[0].params);
      const IndexReport psi = margin->evaluate(plan.problem, plan.contacts, plan.forces);
      EXPECT_EQ(cell.measures[0].scalars.at("psi"), psi.scalars.at("psi"));
    }
  }
}

// The paper's problem: Eq. 9 targets from the compared forces equal the independent reference
// (tests/reference/paper_pentagon_reference.py, docs/paper-reproduction.md, to its 6 printed
// digits): p_r2.x = -0.0228651 (Eq. 15) and -0.0222497 (Eq. 16), p_r3.y = 0.0282759 and 0.0278792
// (the paper prints -0.0229, -0.0223, 0.0283, 0.0279); Eq. 16's Psi is above Eq. 15's.
TEST_F(TinyComparison, PaperProblemReproducesEqs15And16) {
  const double r = 0.012, k = 4.2e5;
  auto target_x2 = [&](const CellResult& c) {
    return -0.0137 - (r - std::sqrt(c.normal_n[1] / k));
  };
  auto target_y3 = [&](const CellResult& c) { return 0.0193 + (r - std::sqrt(c.normal_n[2] / k)); };
  const CellResult& eq15 = one_->cell(0, 0);
  const CellResult& eq16 = one_->cell(0, 1);
  EXPECT_NEAR(target_x2(eq15), -0.0228651, 5e-8);
  EXPECT_NEAR(target_y3(eq15), 0.0282759, 5e-8);
  EXPECT_NEAR(target_x2(eq16), -0.0222497, 5e-8);
  EXPECT_NEAR(target_y3(eq16), 0.0278792, 5e-8);
  EXPECT_GT(eq16.measures[0].scalars.at("psi"), eq15.measures[0].scalars.at("psi"));
  // exact_max_psi maximises Psi directly: never below the paper's planner.
  for (std::size_t p = 0; p < spec_->problems.size(); ++p) {
    EXPECT_GE(one_->cell(p, 2).measures[0].scalars.at("psi"),
              one_->cell(p, 1).measures[0].scalars.at("psi") * (1 - 1e-9))
        << spec_->problems[p].name;
  }
  ASSERT_TRUE(eq16.curve.has_value());
  EXPECT_EQ(eq16.curve->x.size(), 21u);
  EXPECT_FALSE(one_->cell(1, 1).curve.has_value());  // curves only for the chosen problem
}

TEST_F(TinyComparison, TwoThreadsGiveTheSameFiles) {
  const ComparisonResult two = run(*spec_, 2);
  EXPECT_EQ(two.threads, 2u);
  test::TempDir a, b;
  write_comparison(*one_, a.path());
  write_comparison(two, b.path());
  for (const char* file :
       {"cells.csv", "psi.csv", "epsilon.csv", "kept.csv", "kept_vs_error.csv", "curves.csv"}) {
    const std::string text = read(a.path() / file);
    EXPECT_GT(text.size(), 50u) << file;
    EXPECT_EQ(text, read(b.path() / file)) << file;
  }
  // Times are measured, so they differ; the file is there with one row per problem.
  const std::string times = read(b.path() / "time_total.csv");
  EXPECT_EQ(std::count(times.begin(), times.end(), '\n'), 5);
}

TEST_F(TinyComparison, StoppingKeepsTheFinishedCells) {
  std::atomic<bool> stop{false};
  const ComparisonResult part = run(*spec_, 1, &stop, [&](std::size_t done, std::size_t) {
    if (done == 5) stop.store(true);
  });
  EXPECT_TRUE(part.interrupted);
  EXPECT_EQ(part.done(), 5u);  // one thread: the stop is seen before the sixth cell
  for (std::size_t i = 0; i < part.cells.size(); ++i) {
    EXPECT_EQ(part.cells[i].done, i < 5) << i;
    if (part.cells[i].done) {
      EXPECT_EQ(part.cells[i].normal_n, one_->cells[i].normal_n);
    }
  }
  test::TempDir dir;
  write_comparison(part, dir.path());
  const std::string cells = read(dir.path() / "cells.csv");
  EXPECT_EQ(std::count(cells.begin(), cells.end(), '\n'), 6);  // header + 5 rows
  EXPECT_THAT(read(dir.path() / "summary.json"), HasSubstr("\"interrupted\": true"));
  EXPECT_THAT(comparison_table(part), HasSubstr("5/12 cells"));
}

TEST_F(TinyComparison, TableHasVariantsAsColumns) {
  const std::string table = comparison_table(*one_);
  EXPECT_THAT(table, HasSubstr("3 variants x 4 problems, 12/12 cells"));
  EXPECT_THAT(table, ::testing::ContainsRegex("over 4 problems +eq15 +eq16 +exact"));
  EXPECT_THAT(table, ::testing::ContainsRegex("planned +4/4 +4/4 +4/4"));
  EXPECT_THAT(table, HasSubstr("kept @ 8 mm"));
  EXPECT_THAT(table, HasSubstr("psi vs kept: Pearson"));
  // Measure rows carry the unit each plugin declares for its primary (kOutputs).
  EXPECT_THAT(table, HasSubstr("psi.psi [m rad]  median"));
  EXPECT_THAT(table, HasSubstr("epsilon.epsilon_l1 [1]  median"));
  EXPECT_THAT(table, HasSubstr("kept.kept_fraction [1]  median"));
}

TEST_F(TinyComparison, SummaryJsonHasTheDeclaredUnits) {
  test::TempDir dir;
  write_comparison(*one_, dir.path());
  const auto summary = nlohmann::json::parse(read(dir.path() / "summary.json"));
  const auto& psi = summary["measures"][0];
  ASSERT_EQ(psi["name"], "psi");
  EXPECT_EQ(psi["primary_unit"], "m rad");
  EXPECT_EQ(psi["primary_better"], "larger");
  EXPECT_EQ(psi["output_units"]["phi"], "m rad");
  EXPECT_EQ(psi["units"], nlohmann::json({{"samples", ""}}));  // the parameters', as before
  EXPECT_EQ(summary["measures"][2]["primary_unit"], "1");
  EXPECT_EQ(summary["measures"][2]["output_units"]["phi_rad"], "rad");
}

TEST(ComparisonRun, BadVariantIsReportedBeforeAnyWork) {
  ComparisonSpec spec = load(kTiny);
  spec.variants.push_back(parse_variant_flag("typo:stages.forces.plugin=pinv_polygn"));
  const PluginLoader loader{LoaderOptions{}};
  const std::string e = error_of([&] { validate_comparison(spec, loader); });
  EXPECT_THAT(e, HasSubstr("variant 'typo' on problem 'paper_pentagon'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'pinv_polygon'"));
}

TEST(ComparisonRun, SimulatedPoseErrorsAreSeededAndBounded) {
  SimulationTrials t;
  t.max_translation_m = 0.004;
  t.max_rotation_rad = 0.1;
  EXPECT_EQ(simulated_pose_error(t, 3, 5), simulated_pose_error(t, 3, 5));
  EXPECT_NE(simulated_pose_error(t, 3, 5), simulated_pose_error(t, 3, 6));
  EXPECT_NE(simulated_pose_error(t, 3, 5), simulated_pose_error(t, 4, 5));
  double far = 0, turned = 0;
  for (std::size_t s = 0; s < 2000; ++s) {
    const auto e = simulated_pose_error(t, 0, s);
    const double d = std::hypot(e[0], e[1]);
    EXPECT_LE(d, 0.004);
    EXPECT_LE(std::abs(e[2]), 0.1);
    far += d > 0.004 * std::sqrt(0.5) ? 1 : 0;  // uniform in the disc: half the area
    turned += e[2] > 0 ? 1 : 0;
  }
  EXPECT_NEAR(far / 2000, 0.5, 0.05);
  EXPECT_NEAR(turned / 2000, 0.5, 0.05);
}

TEST(ComparisonStats, QuantilesAndCorrelations) {
  // numpy.percentile([4, 1, 3, 2, nan-free]) with linear interpolation: q1 1.75, median 2.5,
  // q3 3.25.
  const Summary s = summarize({4, 1, 3, std::nan(""), 2});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  // x = 1..5, y = 2, 1, 4, 3, 5 (one problem per row, one variant): Pearson = Spearman = 0.8
  // (sum of d^2 = 4, rho = 1 - 6*4 / (5*24)).
  const std::vector<std::vector<double>> x = {{1}, {2}, {3}, {4}, {5}};
  const std::vector<std::vector<double>> y = {{2}, {1}, {4}, {3}, {5}};
  const Correlation c = correlate(x, y);
  EXPECT_EQ(c.n, 5u);
  EXPECT_NEAR(c.pearson, 0.8, 1e-12);
  EXPECT_NEAR(c.spearman, 0.8, 1e-12);
  EXPECT_EQ(c.pairs, 0u);  // one variant: no pairs within a problem
  // Two variants on two problems: higher x with higher y in one problem, lower in the other.
  const Correlation d = correlate({{1, 2}, {1, 2}}, {{0.5, 0.6}, {0.6, 0.5}});
  EXPECT_EQ(d.pairs, 2u);
  EXPECT_DOUBLE_EQ(d.concordance, 0.5);
}

}  // namespace
}  // namespace graspkit
