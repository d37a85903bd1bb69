// Spatial problems through the pipeline, with the plugins loaded as a config loads them
// (configs/spatial_pentagon.yaml; docs/spatial.md).
//
// What is checked, and the tolerances:
// - the planar limit of the config (gravity 0, rotation_axes [z], torsion none): spatial_max_psi
//   reaches the paper case's closed-form optimum Psi (finger 2 at f_max) to 1e-7 relative, and
//   spatial_margin reports the same Psi (1e-12: the same closed form);
// - spatial_margin on the planar paper config equals contact_margin (Eq. 11) to 1e-12 relative
//   per finger;
// - the defaults (gravity, soft torsion, axes x, y, z): both planners feasible, equilibrium
//   residual with gravity <= 1e-9, no cone violation, the spatial JSON fields present; min_force
//   presses less in total and its Psi is not above spatial_max_psi's;
// - the hand reaches the spatial plan's targets (IK + collision, as configured);
// - planar-only plugins refuse the spatial problem, naming themselves;
// - bad input: a contact off the surface, a normal out of the object, a spatial key in a planar
//   config, a non-closed mesh, an object without a solid: clear errors naming the contact/key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

const std::string kSpatial = std::string(GRASPKIT_SOURCE_DIR) + "/configs/spatial_pentagon.yaml";
const std::string kPlanar = std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml";
const std::vector<std::string> kNoHand = {"hand=null", "stages.ik=null", "stages.actuator=null"};
const std::vector<std::string> kPlanarLimit = {"grasp.gravity=[0, 0, 0]", "grasp.rotation_axes=[z]",
                                               "grasp.torsion=none"};

// Sec. 6: finger 2 (p.n = -0.0137 m) at f_max = 5 N binds (see ipopt_nlopt_test).
const double kPaperPsi =
    2 * std::sin(0.25) * std::sqrt(5 / 4.2e5) + 2 * (0.25 - std::sin(0.25)) * (0.012 + 0.0137);

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

PlanResult plan(const std::string& file, const std::vector<std::string>& overrides) {
  const Config config = Config::load_file(file, overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

TEST(SpatialPipeline, PlanarLimitGivesTheEquation16Optimum) {
  const PlanResult r = plan(kSpatial, kNoHand + kPlanarLimit);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.forces.method_used, "spatial_max_psi");
  EXPECT_NEAR(r.forces.diagnostics.at("psi_m_rad"), kPaperPsi, 1e-7 * kPaperPsi);
  ASSERT_TRUE(r.index.has_value());
  EXPECT_NEAR(r.index->scalars.at("psi"), r.forces.diagnostics.at("psi_m_rad"), 1e-12 * kPaperPsi);
}

TEST(SpatialPipeline, SpatialMarginOnThePlanarConfigIsContactMargin) {
  const PlanResult eq11 = plan(kPlanar, kNoHand);
  const PlanResult ours =
      plan(kPlanar, kNoHand + std::vector<std::string>{"stages.index.plugin=spatial_margin",
                                                       "stages.index.with=null"});
  ASSERT_TRUE(eq11.feasible && ours.feasible);
  const auto& a = eq11.index->per_contact.at("phi");
  const auto& b = ours.index->per_contact.at("phi");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i], 1e-12 * std::abs(a[i]));
  EXPECT_NEAR(ours.index->scalars.at("psi"), eq11.index->scalars.at("psi"),
              1e-12 * eq11.index->scalars.at("psi"));
}

TEST(SpatialPipeline, GravityAndTorsionPlansHoldEveryConstraint) {
  const PlanResult best = plan(kSpatial, kNoHand);
  const PlanResult least =
      plan(kSpatial, kNoHand + std::vector<std::string>{"stages.forces.plugin=min_force"});
  for (const PlanResult* r : {&best, &least}) {
    ASSERT_TRUE(r->feasible) << r->reason;
    EXPECT_LE(r->forces.diagnostics.at("equilibrium_residual_rel"), 1e-9);
    EXPECT_EQ(r->forces.diagnostics.at("cone_violation_n"), 0.0);
    EXPECT_NEAR(r->forces.diagnostics.at("weight_n"), 0.0481 * 9.81, 1e-12);
    EXPECT_EQ(r->forces.torsion_nm.size(), 3u);
    EXPECT_EQ(r->forces.tangential_2d_n.size(), 3u);
    // The prism's weight is carried by friction along +z (t2 = +z for horizontal normals).
    double lift = 0.0;
    for (const Eigen::Vector3d& f : r->forces.force_O_n) lift += f.z();
    EXPECT_NEAR(lift, 0.0481 * 9.81, 1e-9);
  }
  EXPECT_LT(least.forces.diagnostics.at("total_normal_force_n"),
            best.forces.diagnostics.at("total_normal_force_n"));
  EXPECT_LE(least.index->scalars.at("psi"), best.index->scalars.at("psi"));
  // x and y rotation errors lower the margin below the planar optimum.
  EXPECT_LT(best.index->scalars.at("psi"), kPaperPsi);
  const std::string json = plan_json(best, "spatial_pentagon");
  for (const char* key :
       {"\"torsion\"", "\"tangent_frames\"", "\"center_of_mass\"", "\"model\": \"spatial\""}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
}

TEST(SpatialPipeline, IpoptMaxPsiAgreesWithSpatialMaxPsiOnTheConfig) {
  const PlanResult barrier = plan(kSpatial, kNoHand);
  const PlanResult ipopt =
      plan(kSpatial, kNoHand + std::vector<std::string>{"stages.forces.plugin=ipopt_max_psi"});
  ASSERT_TRUE(ipopt.feasible) << ipopt.reason;
  const double psi = barrier.forces.diagnostics.at("psi_m_rad");
  EXPECT_NEAR(ipopt.forces.diagnostics.at("psi_m_rad"), psi, 1e-6 * psi);
  EXPECT_EQ(ipopt.forces.torsion_nm.size(), 3u);
  const PlanResult limit =
      plan(kSpatial,
           kNoHand + kPlanarLimit + std::vector<std::string>{"stages.forces.plugin=ipopt_max_psi"});
  ASSERT_TRUE(limit.feasible) << limit.reason;
  EXPECT_NEAR(limit.forces.diagnostics.at("psi_m_rad"), kPaperPsi, 1e-7 * kPaperPsi);
}

TEST(SpatialPipeline, TheHandReachesTheSpatialPlan) {
  const PlanResult r = plan(kSpatial, {"stages.actuator=null"});
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_TRUE(r.ik.has_value());
  ASSERT_TRUE(r.collision.has_value());
  EXPECT_TRUE(r.collision->collision_free);
}

TEST(SpatialPipeline, PlanarOnlyPluginsRefuseNamingThemselves) {
  for (const char* plugin : {"pinv_polygon", "exact_max_psi", "nlopt_max_psi"}) {
    const PlanResult r =
        plan(kSpatial,
             kNoHand + std::vector<std::string>{std::string("stages.forces.plugin=") + plugin});
    EXPECT_FALSE(r.feasible) << plugin;
    EXPECT_THAT(r.reason, HasSubstr(plugin));
    EXPECT_THAT(r.reason, HasSubstr("planar problem only"));
  }
  const PlanResult r =
      plan(kSpatial, kNoHand + std::vector<std::string>{"stages.index.plugin=contact_margin"});
  ASSERT_TRUE(r.index.has_value());
  EXPECT_EQ(r.index->status, StageStatus::kInfeasible);
  EXPECT_THAT(r.index->reason, HasSubstr("contact_margin"));
}

TEST(SpatialPipeline, ContactsOffTheSurfaceOrFacingOutAreNamed) {
  const PlanResult off = plan(
      kSpatial, kNoHand + std::vector<std::string>{
                              "stages.contacts.with.points=[[0.0120, -0.0180, 0.028], [-0.0200, "
                              "-0.00130, 0.028], [0.00172, 0.0193, 0.028]]"});
  EXPECT_FALSE(off.feasible);
  EXPECT_THAT(off.reason, HasSubstr("contact 2"));
  EXPECT_THAT(off.reason, HasSubstr("6.30 mm off"));
  const PlanResult out = plan(
      kSpatial,
      kNoHand + std::vector<std::string>{
                    "stages.contacts.with.normals=[[0.663, -0.749, 0], [1, 0, 0], [0, -1, 0]]"});
  EXPECT_FALSE(out.feasible);
  EXPECT_THAT(out.reason, HasSubstr("contact 1: its normal"));
}

TEST(SpatialPipeline, BadSpatialConfigsAreErrorsNamingTheKey) {
  auto error_of = [](const std::string& file, const std::vector<std::string>& overrides) {
    try {
      (void)plan(file, overrides);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of(kPlanar, {"grasp.gravity=[0, 0, -9.81]"}),
              HasSubstr("grasp.gravity: applies to grasp.model: spatial only"));
  EXPECT_THAT(error_of(kSpatial, {"grasp.rotation_axes=[w]"}), HasSubstr("grasp.rotation_axes[0]"));
  EXPECT_THAT(error_of(kSpatial, {"grasp.torsion=hard"}), HasSubstr("grasp.torsion"));
  // A mass needs a shape for every model; without a mass a spatial problem still needs a solid.
  EXPECT_THAT(error_of(kSpatial, {"object={mass: 0.1}"}), HasSubstr("object.prism or object.mesh"));
  EXPECT_THAT(error_of(kSpatial, {"object=null"}), HasSubstr("a spatial problem needs a solid"));
  const std::string open_mesh =
      std::string(GRASPKIT_SOURCE_DIR) + "/tests/fixtures/meshes/open_box.obj";
  EXPECT_THAT(error_of(kSpatial, {"object={mass: 0.1, mesh: {file: " + open_mesh + "}}"}),
              HasSubstr("needs a closed mesh"));
}

}  // namespace
}  // namespace graspkit
