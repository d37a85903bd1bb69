// The paper's grasp in simulation (Sec. 6.2, Fig. 6; Sec. 6.3): the static check against the
// plan's forces, the two Fig. 6 cases, the lift, a case that must fail, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <fstream>

#include "../../support/temp_dir.hpp"
#include "paper_sim.hpp"

namespace graspkit::simulation {
namespace {

using testing::paper_plan;
using testing::run_paper;
using testing::short_options;

TEST(PaperGrasp, SteadyForcesEqualThePlan) {
  // Fingertips at Eq. 16's targets, no pose error, gravity on. The plan (Eq. 4) balances the
  // in-plane forces; the stick springs must take up t_i, which moves the object by ~t_i / k_t
  // (~9 um) and shifts n_i by 2 k_e dr d(dr) ~ 0.03 N. The components along the plan's n_hat_i
  // and t_hat_i = z x n_hat_i must match n_i, t_i within 2 % of the finger's planned force
  // |(n_i, t_i)| (2 % of t_1 = 0.010 N alone would be 0.2 mN, below the model's resolution).
  const PlanResult plan = paper_plan();
  ASSERT_TRUE(plan.feasible);
  const GraspSimulation sim = run_paper(plan, short_options());
  ASSERT_TRUE(sim.summary().converged) << sim.summary().reason;
  const auto& contacts = sim.world().contacts();
  const Eigen::Matrix3d R = sim.world().X_WO().linear();
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE("finger " + std::to_string(i + 1));
    const Eigen::Vector3d n_hat = plan.contacts.contacts[i].n_hat_O.normalized();
    const Eigen::Vector3d t_hat = Eigen::Vector3d::UnitZ().cross(n_hat);
    const Eigen::Vector3d f_O = R.transpose() * contacts[i].force_on_object_W;
    const double n = plan.forces.normal_n[i], t = plan.forces.tangential_n[i];
    const double scale = std::hypot(n, t);
    std::printf("finger %zu: n %.4f (plan %.4f), t %.4f (plan %.4f), z %.4f N\n", i + 1,
                f_O.dot(n_hat), n, f_O.dot(t_hat), t, f_O.z());
    EXPECT_NEAR(f_O.dot(n_hat), n, 0.02 * scale);
    EXPECT_NEAR(f_O.dot(t_hat), t, 0.02 * scale);
    // The vertical share: each finger carries part of the weight, 0.0481 kg x 9.81 = 0.472 N.
    EXPECT_LT(std::abs(f_O.z()), 0.472);
  }
  double lift = 0;
  for (const auto& c : contacts) lift += (R.transpose() * c.force_on_object_W).z();
  EXPECT_NEAR(lift, 0.0481 * 9.81, 1e-3);  // static: the fingers carry the weight
}

TEST(PaperGrasp, Fig6CaseWithoutErrorConverges) {
  const SimSummary s = run_paper(paper_plan(), short_options()).summary();
  EXPECT_TRUE(s.converged) << s.reason;
  EXPECT_FALSE(s.lost);
  // Only the stick springs' take-up and the weight move it: ~1e-5 m, ~1e-4 rad.
  EXPECT_LT(s.final_position_error_m, 1e-4);
  EXPECT_LT(s.final_rotation_error_rad, 1e-3);
  EXPECT_EQ(s.contacts_at_hold_end, 3);
}

TEST(PaperGrasp, Fig6CaseWithErrorConverges) {
  // Sec. 6.2's second case: p_obj = (0.001, 0.001) m, theta_obj = -0.1 rad.
  SimOptions o = short_options();
  o.initial_offset_m = {0.001, 0.001, 0.0};
  o.initial_rpy_rad = {0.0, 0.0, -0.1};
  const SimSummary s = run_paper(paper_plan(), o).summary();
  EXPECT_TRUE(s.converged) << s.reason;
  EXPECT_FALSE(s.lost);
  EXPECT_EQ(s.contacts_at_hold_end, 3);
  // It settles near where it started (the fingers slide it partway back), not at the origin:
  // within the start error's size, and still rotated.
  EXPECT_LT(s.final_position_error_m, 0.003);
  EXPECT_LT(s.final_rotation_error_rad, 0.1 + 1e-3);
  EXPECT_LT(s.settling_time_s, 0.3);
}

TEST(PaperGrasp, LiftHolds) {
  SimOptions o = short_options();
  o.initial_offset_m = {0.001, 0.001, 0.0};
  o.initial_rpy_rad = {0.0, 0.0, -0.1};
  o.scenario.lift_height_m = 0.02;
  o.scenario.lift_speed_m_s = 0.1;
  const GraspSimulation sim = run_paper(paper_plan(), o);
  const SimSummary s = sim.summary();
  ASSERT_TRUE(s.held.has_value());
  EXPECT_TRUE(*s.held) << s.reason;
  EXPECT_TRUE(s.reason.empty()) << s.reason;
  // The object rose with the hand: 0.02 m within the stick springs' sag (< 0.1 mm).
  const double rise = sim.samples().back().p_WO.z() - s.final_position_m.z();
  EXPECT_NEAR(rise, 0.02, 1e-4);
}

TEST(PaperGrasp, LargePoseErrorWithEq15TargetsLosesTheObject) {
  // Eq. 15's targets and the object 12 mm towards finger 2 (more than the fingertip radius):
  // finger 2's centre starts inside the object, the others lose contact; it is thrown out.
  SimOptions o = short_options();
  o.initial_offset_m = {-0.012, 0.0, 0.0};
  const PlanResult plan = paper_plan({"stages.forces.with.maximize_psi=false"});
  ASSERT_EQ(plan.forces.method_used, "equilibrium");
  const SimSummary s = run_paper(plan, o).summary();
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(s.lost);
  EXPECT_NE(s.reason.find("object lost"), std::string::npos) << s.reason;
}

TEST(PaperGrasp, MeshOfThePrismGivesThePrismsResult) {
  // The pentagonal prism written as a closed triangle mesh: the mesh path (mesh mass properties,
  // sphere-triangle contacts) must reproduce the exact prism path on Fig. 6's second case.
  const PlanResult prism_plan = paper_plan();
  const auto& poly = prism_plan.problem.prism.polygon_O_m;
  const double h = prism_plan.problem.prism.height_m;
  graspkit::test::TempDir dir;
  const auto file = dir.path() / "pentagon.obj";
  {
    std::ofstream out(file);
    out.precision(17);
    for (double z : {0.0, h}) {
      for (const auto& p : poly) out << "v " << p.x() << " " << p.y() << " " << z << "\n";
    }
    const int n = static_cast<int>(poly.size());
    for (int i = 1; i + 1 < n; ++i) out << "f 1 " << i + 2 << " " << i + 1 << "\n";  // base, -z
    for (int i = 1; i + 1 < n; ++i)
      out << "f " << n + 1 << " " << n + i + 1 << " " << n + i + 2 << "\n";
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      out << "f " << i + 1 << " " << j + 1 << " " << n + j + 1 << "\n";
      out << "f " << i + 1 << " " << n + j + 1 << " " << n + i + 1 << "\n";
    }
  }
  const PlanResult mesh_plan =
      paper_plan({"object.prism=null", "object.mesh.file=" + file.string()});
  ASSERT_TRUE(mesh_plan.feasible) << mesh_plan.reason;
  ASSERT_FALSE(mesh_plan.problem.mesh.triangles.empty());
  SimOptions o = short_options();
  o.initial_offset_m = {0.001, 0.001, 0.0};
  o.initial_rpy_rad = {0.0, 0.0, -0.1};
  const SimSummary a = run_paper(prism_plan, o).summary();
  const SimSummary b = run_paper(mesh_plan, o).summary();
  EXPECT_TRUE(b.converged) << b.reason;
  // 1e-9 m / rad: the same geometry by two exact routes; only the rounding differs.
  EXPECT_NEAR(b.final_position_error_m, a.final_position_error_m, 1e-9);
  EXPECT_NEAR(b.final_rotation_error_rad, a.final_rotation_error_rad, 1e-9);
}

TEST(PaperGrasp, SameConfigSameCsv) {
  SimOptions o = short_options();
  o.initial_offset_m = {0.001, 0.001, 0.0};
  o.initial_rpy_rad = {0.0, 0.0, -0.1};
  o.scenario.hold_s = 0.2;
  const PlanResult plan = paper_plan();
  const std::string a = run_paper(plan, o).csv();
  const std::string b = run_paper(plan, o).csv();
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace graspkit::simulation
