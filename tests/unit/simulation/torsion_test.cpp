// Torsional friction in the soft contact (soft_contact.hpp, docs/simulation.md "Torsion"): the
// twist spring's stiffness and its limit on the elliptic limit surface ||(F_t, M / e)|| <= mu f_n,
// and a grasp that needs it: a box pinched by two fingertips whose line misses the centre of mass
// by d, so the weight's moment m g d about that line can only be carried about the contact
// normals. Without torsion it swings about the pinch line; with it it hangs still.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "graspkit/simulation/grasp_world.hpp"
#include "graspkit/simulation/soft_contact.hpp"

namespace graspkit::simulation {
namespace {

constexpr double kRadius = 0.012, kKe = 4.2e5, kMu = 0.5, kDepth = 3.4e-3;

SoftContactParams contact_params(bool torsion) {
  SoftContactParams p;
  p.radius_m = kRadius;
  p.k_e = kKe;
  p.friction = kMu;
  p.torsion = torsion;
  return p;
}

// A flat face z = 0 of a body at rest at the origin (outward normal +z), the sphere dr deep.
SurfaceContact flat_face(double dr) {
  SurfaceContact g;
  g.touching = true;
  g.depth_m = dr;
  g.p_OC = Eigen::Vector3d::Zero();
  g.n_out_O = Eigen::Vector3d::UnitZ();
  return g;
}

TEST(Torsion, TwistSpringIsMindlinsAndSlidesOnTheLimitSurface) {
  const SoftContactParams p = contact_params(true);
  // Independent numbers: a^2 = dr (2r - dr); k_theta = (2/3) k_t a^2 (Mindlin, Hertz contact);
  // e = (3 pi / 16) a; f_n = k_e dr^2 (at rest, no damping term).
  const double a2 = kDepth * (2 * kRadius - kDepth);
  const double k_theta = 2.0 / 3.0 * 2e5 * a2;  // 9.339 N m/rad
  const double e = 3 * std::numbers::pi / 16 * std::sqrt(a2);
  const double fn = kKe * kDepth * kDepth;  // 4.855 N
  EXPECT_NEAR(twist_stiffness(p, kDepth), k_theta, 1e-12 * k_theta);
  ContactMemory mem;
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Twist the fingertip about the normal by 1e-5 rad per step with no relative angular speed
  // in the damper (dt large, w small: w dt = 1e-5, c_theta w = c_t / k_t k_theta 1e-5 / dt).
  const double dt = 1.0, w = 1e-5;
  ContactForce f = soft_contact_force(p, flat_face(kDepth), X, Eigen::Vector3d::Zero(), mem,
                                      Eigen::Vector3d(0, 0, w), dt);
  const double c_theta = 20.0 / 2e5 * k_theta;
  EXPECT_EQ(f.mode, ContactMode::kStick);
  EXPECT_NEAR(f.normal_n, fn, 1e-12);
  // Reported about the inward normal (-z here), as the plan's torsion_nm: the sign flips.
  EXPECT_NEAR(f.moment_nm, -(k_theta * w * dt + c_theta * w), 1e-12);
  // Keep twisting: the moment saturates at the pure-torsion limit mu f_n e (0.0120 N m), it
  // slides, and the anchor keeps the spring at that moment.
  for (int i = 0; i < 2000; ++i) {
    f = soft_contact_force(p, flat_face(kDepth), X, Eigen::Vector3d::Zero(), mem,
                           Eigen::Vector3d(0, 0, w), dt);
  }
  EXPECT_EQ(f.mode, ContactMode::kSlip);
  EXPECT_NEAR(f.moment_nm, -kMu * fn * e, 1e-9);
  EXPECT_NEAR(f.friction_use, 1.0, 1e-12);
  EXPECT_GT(mem.twist_slip_rad, 0.0);
  // With a tangential load too (the fingertip 5 um off its anchor along x: k_t s = 1 N) the
  // two share the ellipse: ||(F_t, M / e)|| = mu f_n, in the trial's proportion.
  ContactMemory both;
  const Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  (void)soft_contact_force(p, flat_face(kDepth), X, v0, both);  // anchors at the origin
  SurfaceContact shifted = flat_face(kDepth);
  shifted.p_OC = {5e-6, 0, 0};
  both.twist_rad = 0.01;  // far past the limit: the trial moment is 0.0934 N m
  f = soft_contact_force(p, shifted, X, v0, both, Eigen::Vector3d::Zero(), 1e-3);
  EXPECT_EQ(f.mode, ContactMode::kSlip);
  const double t_trial = 2e5 * 5e-6, m_trial = k_theta * 0.01;
  const double scale = kMu * fn / std::hypot(t_trial, m_trial / e);
  EXPECT_NEAR(f.tangential_W.x(), t_trial * scale, 1e-9);
  EXPECT_NEAR(f.moment_nm, -m_trial * scale, 1e-12);
  EXPECT_NEAR(std::hypot(f.tangential_W.norm(), f.moment_nm / e), kMu * fn, 1e-9);
  // Off, the same calls give no moment.
  ContactMemory off_mem;
  const ContactForce off =
      soft_contact_force(contact_params(false), flat_face(kDepth), X, Eigen::Vector3d::Zero(),
                         off_mem, Eigen::Vector3d(0, 0, 1.0), dt);
  EXPECT_EQ(off.moment_nm, 0.0);
}

// A fingertip held still in a faceted concave crease (the mug scan's inner wall: two facets whose
// normals differ by 1.4 deg), its centre on their bisector, so that the nearest surface point
// alternates between the two facets from step to step (0.2 mm apart: (r - dr) * 0.0244). The
// point contact's anchor is that surface point, so every flip stretches its spring by 0.2 mm
// (40 N against mu f_n = 2.4 N) and it slides; with torsion on, the anchor is the centre, which
// does not move, and nothing slides.
TEST(Torsion, FacetFlipsInAConcaveCreaseDoNotSlideTheCentreAnchoredContact) {
  const double half = 0.0122;  // rad: half the facets' 1.4 deg
  const Eigen::Vector3d centre(0, 0, kRadius - kDepth);
  auto facet = [&](double sign) {
    SurfaceContact g;
    g.touching = true;
    g.depth_m = kDepth;
    g.n_out_O = Eigen::Vector3d(sign * std::sin(half), 0, std::cos(half));
    g.p_OC = centre - (kRadius - kDepth) * g.n_out_O;
    return g;
  };
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (const bool torsion : {false, true}) {
    ContactMemory mem;
    int slips = 0;
    for (int i = 0; i < 100; ++i) {
      const ContactForce f = soft_contact_force(contact_params(torsion), facet(i % 2 ? 1 : -1), X,
                                                zero, mem, zero, 2e-4);
      slips += f.mode == ContactMode::kSlip;
    }
    std::printf("[ torsion  ] crease flips, torsion %s: %d of 100 steps slide, slip %.3g m\n",
                torsion ? "on" : "off", slips, mem.slip_m);
    if (torsion) {
      EXPECT_EQ(slips, 0);
      EXPECT_EQ(mem.slip_m, 0.0);
    } else {
      // 99 flips, each moving the anchor by 0.2 mm less the spring's mu f_n / k_t = 12 um.
      EXPECT_EQ(slips, 99);
      EXPECT_GT(mem.slip_m, 99 * 0.15e-3);
    }
  }
}

// Two one-joint fingers pressing a 40 mm cube (50 g) from -x and +x, dr = 3.4 mm each, at
// y = d = 10 mm off the centre of mass, held still (no command: the servos keep q0). No support,
// gravity -z. Returns the largest rotation over `seconds` and the final moments.
struct PinchRun {
  double max_rotation_rad = 0.0;
  double final_roll_rad = 0.0;
  double moment_1_nm = 0.0, moment_2_nm = 0.0;
  int touching_at_end = 0;
};

PinchRun pinch_off_centre(bool torsion, double seconds) {
  constexpr double half = 0.02, d = 0.01;
  PrismShape box;
  box.polygon_O_m = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  box.height_m = 2 * half;
  auto hand = std::make_shared<HandModel>();
  for (const double side : {-1.0, 1.0}) {
    FingerModel f;
    JointModel j;
    j.X_PJ = Eigen::Translation3d(side * (half + kRadius - kDepth), d, half);
    j.axis_J = Eigen::Vector3d::UnitZ();
    j.lower_rad = -1.0;
    j.upper_rad = 1.0;
    f.joints.push_back(j);
    hand->fingers.push_back(f);  // p_LF = 0: the tip at the joint, which does not move
  }
  hand->q_preferred_rad = {{0.0}, {0.0}};
  ObjectModel object;
  object.prism = box;
  object.mass = prism_mass_properties(box, 0.05);
  WorldParams w;
  w.contact = contact_params(torsion);
  GraspWorld world(hand, object, w, Eigen::Isometry3d::Identity(), {0.0, 0.0},
                   Eigen::Isometry3d::Identity());
  PinchRun out;
  const double dt = 2e-4;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
    world.step(dt);
    out.max_rotation_rad =
        std::max(out.max_rotation_rad, Eigen::AngleAxisd(world.X_WO().linear()).angle());
  }
  out.final_roll_rad = rpy_of(world.X_WO().linear()).x();
  out.moment_1_nm = world.contacts()[0].moment_nm;
  out.moment_2_nm = world.contacts()[1].moment_nm;
  for (const ContactForce& c : world.contacts())
    out.touching_at_end += c.mode != ContactMode::kNone;
  return out;
}

TEST(Torsion, OffCentrePinchSwingsWithoutTwistFrictionAndHangsStillWithIt) {
  // The weight's moment about the pinch line (x through y = d, z = h/2): (0, -d, 0) x (0, 0, -m g)
  // = m g d = 4.905e-3 N m about +x (the centre-of-mass side goes down: roll > 0).
  // Each contact carries half about its normal (+-x): 2.45e-3 N m, against the limit
  // mu f_n e = 0.5 * 4.855 N * 4.93 mm = 0.0120 N m (20 %). The twist springs in parallel give
  // the static roll m g d / (2 k_theta) = 4.905e-3 / (2 * 9.339) = 2.63e-4 rad.
  const double mgd = 0.05 * 9.81 * 0.01;
  const double a2 = kDepth * (2 * kRadius - kDepth);
  const double k_theta = 2.0 / 3.0 * 2e5 * a2;
  const PinchRun without = pinch_off_centre(false, 0.5);
  const PinchRun with = pinch_off_centre(true, 0.5);
  std::printf(
      "[ torsion  ] off-centre pinch: max rotation %.3g rad without, %.3g rad with "
      "(roll %.4g, moments %.4g, %.4g N m)\n",
      without.max_rotation_rad, with.max_rotation_rad, with.final_roll_rad, with.moment_1_nm,
      with.moment_2_nm);
  // Point contacts: nothing resists turning about the line through both contacts, so the cube
  // swings like a pendulum (quarter period ~0.1 s) through more than a radian.
  EXPECT_GT(without.max_rotation_rad, 1.0);
  // Twist friction: it hangs at the elastic twist, still in both fingers.
  EXPECT_EQ(with.touching_at_end, 2);
  EXPECT_LT(with.max_rotation_rad, 3 * mgd / (2 * k_theta));
  EXPECT_NEAR(std::abs(with.final_roll_rad), mgd / (2 * k_theta), 0.1 * mgd / (2 * k_theta));
  // Each normal carries half the moment; the two normals point opposite ways, so the signed
  // moments about them are opposite.
  EXPECT_NEAR(std::abs(with.moment_1_nm), mgd / 2, 0.05 * mgd / 2);
  EXPECT_NEAR(with.moment_1_nm, -with.moment_2_nm, 0.05 * mgd / 2);
}

}  // namespace
}  // namespace graspkit::simulation
