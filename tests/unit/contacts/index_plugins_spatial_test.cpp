// IndexEvaluators ferrari_canny and monte_carlo_contact on spatial problems, through the plugin
// loader, with hand-made force plans: the plugins agree with the mechanics they wrap, pick the
// documented defaults (rho, torsion lever) and stay deterministic for a seed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"

namespace graspkit {
namespace {

using V3 = Eigen::Vector3d;

std::shared_ptr<IndexEvaluator> make(const PluginLoader& loader, const std::string& name,
                                     const std::vector<std::pair<std::string, ParamValue>>& set) {
  Params params;
  for (const ParamInfo& p : loader.load_class(name).params) params.set(p.name, parse_default(p));
  for (const auto& [key, value] : set) params.set(key, value);
  return loader.create<IndexEvaluator>(name, params);
}

PluginLoader& loader() {
  static PluginLoader instance([] {
    LoaderOptions options;
    options.use_environment = false;
    return options;
  }());
  return instance;
}

// A 40 mm cube as a spatial prism, three contacts on three faces at different heights.
GraspProblem cube_problem() {
  GraspProblem p;
  p.model = GraspModel::kSpatial;
  p.prism.polygon_O_m = {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}};
  p.prism.height_m = 0.04;
  p.friction = 0.5;
  p.f_max_n = 5.0;
  return p;
}

ContactSet cube_contacts() {
  ContactSet c;
  c.contacts = {{V3(0.02, 0.003, 0.015), V3(-1, 0, 0)},
                {V3(-0.02, -0.004, 0.025), V3(1, 0, 0)},
                {V3(0.002, 0.02, 0.02), V3(0, -1, 0)}};
  return c;
}

ForcePlan plan_with(std::vector<double> normal) {
  ForcePlan plan;
  plan.normal_n = std::move(normal);
  return plan;
}

double direct_epsilon(const ContactSet& c, const std::vector<double>& levers, double rho,
                      mechanics::ForceNormalization norm) {
  std::vector<V3> p, n;
  for (const Contact& k : c.contacts) {
    p.push_back(k.p_OC);
    n.push_back(k.n_hat_O);
  }
  mechanics::SpatialEpsilonParams params{0.5, 8, rho, norm};
  const auto r = mechanics::epsilon_l1_spatial(p, n, levers, params);
  EXPECT_TRUE(r.ok) << r.reason;
  return r.epsilon;
}

TEST(FerrariCannySpatial, DefaultsAndTorsionLever) {
  const auto index = make(loader(), "ferrari_canny", {});
  GraspProblem problem = cube_problem();
  const ContactSet contacts = cube_contacts();
  const double rho = std::sqrt(0.02 * 0.02 * 2 + 0.04 * 0.04);  // the top corners
  const double r = problem.fingertip.radius_m, k_e = problem.fingertip.stiffness_n_per_m2;

  // Soft torsion (the default) with a plan: the lever at each planned force's depth.
  const std::vector<double> n = {1.0, 2.0, 3.0};
  const IndexReport planned = index->evaluate(problem, contacts, plan_with(n));
  ASSERT_EQ(planned.status, StageStatus::kOk) << planned.reason;
  EXPECT_NEAR(planned.scalars.at("torque_scale_m"), rho, 1e-15);
  EXPECT_EQ(planned.scalars.at("cone_edges"), 8.0);
  EXPECT_EQ(planned.scalars.at("torsion_lever_from_plan"), 1.0);
  std::vector<double> levers;
  for (double f : n) levers.push_back(mechanics::torsion_lever_m(r, std::sqrt(f / k_e)));
  EXPECT_EQ(planned.per_contact.at("torsion_lever_m"), levers);
  EXPECT_NEAR(planned.scalars.at("epsilon_l1"),
              direct_epsilon(contacts, levers, rho, mechanics::ForceNormalization::kUnitForce),
              1e-15);
  EXPECT_GT(planned.scalars.at("epsilon_l1"), 0.0);
  EXPECT_EQ(planned.scalars.at("force_closure"), 1.0);

  // No usable plan: the lever at f_max.
  const IndexReport unplanned = index->evaluate(problem, contacts, ForcePlan{});
  ASSERT_EQ(unplanned.status, StageStatus::kOk) << unplanned.reason;
  EXPECT_EQ(unplanned.scalars.at("torsion_lever_from_plan"), 0.0);
  const double at_max = mechanics::torsion_lever_m(r, std::sqrt(problem.f_max_n / k_e));
  for (double e : unplanned.per_contact.at("torsion_lever_m")) EXPECT_EQ(e, at_max);

  // Point contacts: no torsion wrenches, a smaller epsilon.
  problem.torsion = TorsionModel::kNone;
  const IndexReport hard = index->evaluate(problem, contacts, plan_with(n));
  ASSERT_EQ(hard.status, StageStatus::kOk) << hard.reason;
  EXPECT_EQ(hard.scalars.at("torsion"), 0.0);
  EXPECT_NEAR(hard.scalars.at("epsilon_l1"),
              direct_epsilon(contacts, {}, rho, mechanics::ForceNormalization::kUnitForce), 1e-15);
  EXPECT_LT(hard.scalars.at("epsilon_l1"), planned.scalars.at("epsilon_l1"));
}

TEST(FerrariCannySpatial, UnitNormalAndZeroWithoutClosure) {
  const auto unit_normal =
      make(loader(), "ferrari_canny",
           {{"force_normalization", std::string("unit_normal")}, {"torque_scale", 0.05}});
  GraspProblem problem = cube_problem();
  problem.torsion = TorsionModel::kNone;
  const IndexReport r = unit_normal->evaluate(problem, cube_contacts(), ForcePlan{});
  ASSERT_EQ(r.status, StageStatus::kOk) << r.reason;
  EXPECT_NEAR(r.scalars.at("epsilon_l1"),
              direct_epsilon(cube_contacts(), {}, 0.05, mechanics::ForceNormalization::kUnitNormal),
              1e-15);
  // Two point contacts cannot resist the moment about the line through them.
  ContactSet two = cube_contacts();
  two.contacts.pop_back();
  const IndexReport open = unit_normal->evaluate(problem, two, ForcePlan{});
  ASSERT_EQ(open.status, StageStatus::kOk) << open.reason;
  EXPECT_EQ(open.scalars.at("epsilon_l1"), 0.0);
  EXPECT_EQ(open.scalars.at("force_closure"), 0.0);
}

TEST(MonteCarloContactSpatial, SeededZeroRangeAndPrismVsMesh) {
  GraspProblem problem = cube_problem();
  const ContactSet contacts = cube_contacts();
  const ForcePlan plan = plan_with({1.0, 1.5, 2.0});
  const auto none = make(loader(), "monte_carlo_contact",
                         {{"samples", std::int64_t{300}}, {"max_translation", 0.0}, {"phi", 0.0}});
  const IndexReport zero = none->evaluate(problem, contacts, plan);
  ASSERT_EQ(zero.status, StageStatus::kOk) << zero.reason;
  EXPECT_EQ(zero.scalars.at("kept_fraction"), 1.0);
  EXPECT_EQ(zero.scalars.at("kept_stderr"), 0.0);

  const auto mc = make(loader(), "monte_carlo_contact",
                       {{"samples", std::int64_t{4000}}, {"max_translation", 0.003}});
  const IndexReport a = mc->evaluate(problem, contacts, plan);
  const IndexReport b = mc->evaluate(problem, contacts, plan);
  ASSERT_EQ(a.status, StageStatus::kOk) << a.reason;
  EXPECT_EQ(a.scalars, b.scalars);
  EXPECT_EQ(a.per_contact, b.per_contact);
  const double p = a.scalars.at("kept_fraction");
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1.0);
  EXPECT_EQ(a.scalars.at("phi_rad"), problem.phi_rad);
  EXPECT_EQ(a.per_contact.at("kept_fraction_finger").size(), 3u);

  // The same cube given as a mesh: the same solid, the same samples, the same answer.
  const geometry::TriangleMesh m =
      geometry::prism_mesh(problem.prism.polygon_O_m, problem.prism.height_m);
  problem.mesh.vertices_O_m = m.vertices_m;
  problem.mesh.triangles = m.triangles;
  const IndexReport c = mc->evaluate(problem, contacts, plan);
  ASSERT_EQ(c.status, StageStatus::kOk) << c.reason;
  EXPECT_EQ(c.scalars.at("kept_fraction"), p);

  // One force missing: a clear refusal.
  const IndexReport bad = mc->evaluate(problem, contacts, plan_with({1.0, 1.0}));
  EXPECT_EQ(bad.status, StageStatus::kInfeasible);
  EXPECT_NE(bad.reason.find("one normal force per contact"), std::string::npos) << bad.reason;
}

}  // namespace
}  // namespace graspkit
