// The integrator and the contact law on cases with known answers: free fall, frictionless
// slip, energy conservation without dissipation, angular momentum of a free spinning body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "paper_sim.hpp"

namespace graspkit::simulation {
namespace {

using testing::paper_plan;
using testing::run_paper;

TEST(Dynamics, FreeFallFollowsG) {
  SimOptions o = testing::short_options();
  o.scenario.hold_s = 0.3;
  // The hand 1 m above its place: no fingertip touches.
  const GraspSimulation sim = run_paper(paper_plan(), o, {0, 0, 1.0});
  const double dt = o.scenario.dt_s, g = 9.81;
  const Sample& last = sim.samples().back();
  const double t = last.t_s;
  ASSERT_GT(t, 0.29);
  // Semi-implicit Euler: v_n = -g n dt exactly, z_n = -g dt^2 n (n + 1) / 2, i.e. the exact
  // -g t^2 / 2 plus -g dt t / 2 (first order in dt).
  const double n = std::round(t / dt);
  EXPECT_NEAR(last.p_WO.z(), -g * dt * dt * n * (n + 1) / 2, 1e-12);
  EXPECT_NEAR(last.p_WO.z(), -g * t * t / 2, g * dt * t / 2 + 1e-12);
  EXPECT_NEAR(sim.world().body().v_WBcm.z(), -g * t, 1e-12);
  EXPECT_NEAR(last.p_WO.x(), 0.0, 1e-15);
  EXPECT_EQ(sim.summary().contacts_at_end, 0);
}

TEST(Dynamics, ZeroFrictionSlips) {
  SimOptions o = testing::short_options();
  o.friction = 0.0;
  o.scenario.hold_s = 0.2;
  const GraspSimulation sim = run_paper(paper_plan(), o);
  // The faces are vertical, so without friction nothing holds the object up: the normal forces
  // are horizontal and it falls freely while the fingertips slide along the faces (until its top
  // edge reaches them, 0.072 m down, after 0.12 s). At t = 0.1 s it has fallen 0.049 m. 2 %:
  // without the friction the plan relies on (t_i) the in-plane forces do not balance, so the
  // object also turns and tilts a little, and the tilted normals push it (measured: +1.0 %).
  const Sample* at = nullptr;
  for (const Sample& x : sim.samples()) {
    if (!at && x.t_s >= 0.1 - 1e-9) at = &x;
  }
  ASSERT_NE(at, nullptr);
  const double g = 9.81, t = at->t_s;
  EXPECT_NEAR(at->p_WO.z(), -g * t * t / 2, 0.02 * g * t * t / 2);
  EXPECT_EQ(at->fingers[0].mode, 2);  // sliding
  const SimSummary s = sim.summary();
  // The fingertips stay at z = 0.028 while the prism (0.1 m tall) falls: they slide up its faces
  // until its top passes them, 0.072 m later.
  EXPECT_GT(s.max_slip_m, 0.06);
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(s.lost);
}

double max_energy_error(double dt, double* kinetic_scale) {
  SimOptions o = testing::short_options();
  o.world.gravity_W.setZero();
  o.world.contact.c_xi = 0.0;
  o.world.contact.stick_damping = 0.0;
  o.friction = 0.0;
  o.initial_offset_m = {0.0005, 0.0003, 0.0};
  o.scenario.dt_s = dt;
  o.scenario.record_period_s = dt;
  const PlanResult plan = paper_plan();
  ActuatorSetup setup = actuator_setup(plan, {}, "energy");
  GraspSimulation sim = make_grasp_simulation(setup, o);
  sim.command(setup.q_target_rad, 0.0);
  const double e0 = sim.world().energy();
  double worst = 0, ke = 0;
  for (int i = 0; i < 300; ++i) {  // 0.3 s: ~20 periods of the slowest mode
    sim.advance(1e-3);
    worst = std::max(worst, std::abs(sim.world().energy() - e0));
    ke = std::max(ke, kinetic_energy(sim.world().body(), sim.world().object().mass));
  }
  *kinetic_scale = ke;
  return worst;
}

TEST(Dynamics, EnergyIsConservedWithoutDissipation) {
  // No damping, no friction, no gravity: the object oscillates between the fingertips and the
  // total (kinetic + k_e dr^3 / 3) energy must stay put. Semi-implicit Euler is symplectic: the
  // error is bounded and first order in dt, with no secular drift.
  double ke1 = 0, ke2 = 0;
  const double e1 = max_energy_error(2e-4, &ke1);
  const double e2 = max_energy_error(1e-4, &ke2);
  std::printf("energy error: %.3g J at dt 2e-4, %.3g J at dt 1e-4; peak kinetic %.3g J\n", e1, e2,
              ke1);
  ASSERT_GT(ke1, 1e-6);  // it really oscillates
  EXPECT_LT(e1, 0.05 * ke1);
  EXPECT_LT(e2, 0.6 * e1);  // first order: halving dt about halves the error
}

TEST(Dynamics, FreeSpinKeepsAngularMomentum) {
  PrismShape p;
  p.polygon_O_m = {{0, 0}, {0.04, 0}, {0.04, 0.02}, {0, 0.02}};
  p.height_m = 0.1;
  const MassProperties m = prism_mass_properties(p, 0.05);
  BodyState s = state_at(Eigen::Isometry3d::Identity(), m);
  s.w_WB = {2.0, -1.0, 3.0};
  auto L = [&] {
    const Eigen::Matrix3d R = s.q_WO.toRotationMatrix();
    return Eigen::Vector3d(R * m.I_Bcm_O * R.transpose() * s.w_WB);
  };
  const Eigen::Vector3d L0 = L();
  const double e0 = kinetic_energy(s, m);
  for (int i = 0; i < 5000; ++i) step_semi_implicit(s, m, {0, 0, 0}, {0, 0, 0}, 2e-4);
  // 1 s at 2e-4: the explicit gyroscopic term errs by O(dt |w|^2) per unit time.
  EXPECT_LT((L() - L0).norm(), 2e-2 * L0.norm());
  EXPECT_NEAR(kinetic_energy(s, m), e0, 2e-2 * e0);
  EXPECT_NEAR(s.q_WO.norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace graspkit::simulation
