// Forward kinematics against poses computed by hand on the reference hand (docs/hand.md), the
// analytic Jacobian against central finite differences, and the bounded descent.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit::kinematics {
namespace {

const std::filesystem::path kHandYaml =
    std::filesystem::path(KINEMATICS_REPO_DIR) / "configs" / "hands" / "reference_hand.yaml";

constexpr double kBaseRadius = 0.045, kKnuckle = 0.015, kProximal = 0.065, kDistal = 0.050;
// The URDF writes the base yaw to 12 digits and position to 9: the hand-computed poses agree
// to ~1e-10 m; 1e-9 m is the bound.
constexpr double kPoseTol = 1e-9;

const HandModel& hand() {
  static const HandModel h = load_hand(kHandYaml).hand;
  return h;
}

// The reference finger in closed form: the plane of the finger is turned by theta_i + q1 about
// the palm normal; in it u = -L1 sin q2 - L2 sin(q2 + q3) (radial), w = d1 + L1 cos q2 +
// L2 cos(q2 + q3) (along the palm normal).
Eigen::Vector3d by_hand(std::size_t finger, double q1, double q2, double q3) {
  const double theta = finger * 2 * std::numbers::pi / 3;
  const double u = -kProximal * std::sin(q2) - kDistal * std::sin(q2 + q3);
  const double w = kKnuckle + kProximal * std::cos(q2) + kDistal * std::cos(q2 + q3);
  return Eigen::Vector3d(kBaseRadius * std::cos(theta) + u * std::cos(theta + q1),
                         kBaseRadius * std::sin(theta) + u * std::sin(theta + q1), w);
}

TEST(ForwardKinematics, StraightFingers) {
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double> q{0, 0, 0};
    const Eigen::Vector3d p = fingertip_position(hand().fingers[i], q);
    const double theta = i * 2 * std::numbers::pi / 3;
    EXPECT_LT((p - Eigen::Vector3d(kBaseRadius * std::cos(theta), kBaseRadius * std::sin(theta),
                                   kKnuckle + kProximal + kDistal))
                  .norm(),
              kPoseTol)
        << i;
  }
}

TEST(ForwardKinematics, HandComputedPoses) {
  const FingerModel& f1 = hand().fingers[0];
  // Proximal bent 90 deg inwards: the finger lies along -x at the knuckle height.
  EXPECT_LT((fingertip_position(f1, std::vector<double>{0, std::numbers::pi / 2, 0}) -
             Eigen::Vector3d(kBaseRadius - kProximal - kDistal, 0, kKnuckle))
                .norm(),
            kPoseTol);
  // Distal bent 90 deg inwards.
  EXPECT_LT((fingertip_position(f1, std::vector<double>{0, 0, std::numbers::pi / 2}) -
             Eigen::Vector3d(kBaseRadius - kDistal, 0, kKnuckle + kProximal))
                .norm(),
            kPoseTol);
  // Abduction +45 deg (counter-clockwise about the palm normal) with the proximal at 90 deg.
  const double c = std::sqrt(0.5);
  EXPECT_LT((fingertip_position(f1, std::vector<double>{std::numbers::pi / 4, std::numbers::pi / 2, 0}) -
             Eigen::Vector3d(kBaseRadius - (kProximal + kDistal) * c, -(kProximal + kDistal) * c,
                             kKnuckle))
                .norm(),
            kPoseTol);
  // General configurations on every finger.
  const double qs[][3] = {{0.3, -0.4, 1.1}, {-0.7, 1.2, 0.2}, {0.1, 0.5, 1.8}, {0.78, -0.6, -0.3}};
  for (std::size_t i = 0; i < 3; ++i) {
    for (const auto& q : qs) {
      const Eigen::Vector3d p = fingertip_position(hand().fingers[i], std::vector<double>(q, q + 3));
      EXPECT_LT((p - by_hand(i, q[0], q[1], q[2])).norm(), kPoseTol) << i;
    }
  }
}

TEST(ForwardKinematics, JointFrames) {
  const std::vector<double> q{0.3, -0.4, 1.1};
  for (std::size_t i = 0; i < 3; ++i) {
    const FingerPose pose = forward_kinematics(hand().fingers[i], q);
    ASSERT_EQ(pose.X_HJ.size(), 3u);
    const double theta = i * 2 * std::numbers::pi / 3;
    const Eigen::Vector3d base(kBaseRadius * std::cos(theta), kBaseRadius * std::sin(theta), 0);
    // Joint origins do not move with their own angle; the abduction axis is the palm normal.
    EXPECT_LT((pose.X_HJ[0].translation() - base).norm(), kPoseTol);
    EXPECT_LT((pose.X_HJ[1].translation() - (base + Eigen::Vector3d(0, 0, kKnuckle))).norm(),
              kPoseTol);
    EXPECT_LT((pose.X_HJ[0].linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(),
              kPoseTol);
    // The flexion axes (-y of the turned frame) are horizontal and perpendicular to the finger
    // plane, whose direction is theta + q1.
    const Eigen::Vector3d flex_axis = pose.X_HJ[1].linear() * -Eigen::Vector3d::UnitY();
    const Eigen::Vector3d expected(std::sin(theta + q[0]), -std::cos(theta + q[0]), 0);
    EXPECT_LT((flex_axis - expected).norm(), kPoseTol);
    // The elbow.
    const double u = -kProximal * std::sin(q[1]);
    const Eigen::Vector3d elbow = base + Eigen::Vector3d(u * std::cos(theta + q[0]),
                                                         u * std::sin(theta + q[0]),
                                                         kKnuckle + kProximal * std::cos(q[1]));
    EXPECT_LT((pose.X_HJ[2].translation() - elbow).norm(), kPoseTol);
    EXPECT_LT((pose.p_HF - fingertip_position(hand().fingers[i], q)).norm(), 1e-15);
  }
}

TEST(ForwardKinematics, WrongSizeThrows) {
  EXPECT_THROW((void)fingertip_position(hand().fingers[0], std::vector<double>{0, 0}),
               std::invalid_argument);
  Eigen::Matrix3Xd J(3, 2);
  Eigen::Vector3d p;
  EXPECT_THROW(fingertip_and_jacobian(hand().fingers[0], std::vector<double>{0, 0, 0}, p, J),
               std::invalid_argument);
}

// A random chain: arbitrary joint placements and axes, 5 joints, to test beyond the reference.
FingerModel random_chain(std::mt19937& rng, int joints) {
  std::uniform_real_distribution<double> u(-1, 1);
  FingerModel f;
  f.name = "random";
  for (int k = 0; k < joints; ++k) {
    JointModel j;
    j.name = "j" + std::to_string(k);
    j.X_PJ.translation() = 0.04 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.X_PJ.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    j.axis_J = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.lower_rad = -2;
    j.upper_rad = 2;
    f.joints.push_back(j);
  }
  f.p_LF = 0.03 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return f;
}

// Central differences with h = 1e-6 rad: truncation ~h^2 |p'''| / 6 < 1e-13 m (|p'''| < 0.3 m
// for these sizes) and rounding ~1e-16 * 0.2 m / 1e-6 = 2e-11 m, far below the 1e-7 bound.
void expect_jacobian_matches(const FingerModel& f, const std::vector<double>& q) {
  const Eigen::Matrix3Xd J = position_jacobian(f, q);
  constexpr double h = 1e-6;
  for (std::size_t k = 0; k < q.size(); ++k) {
    std::vector<double> qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const Eigen::Vector3d fd = (fingertip_position(f, qp) - fingertip_position(f, qm)) / (2 * h);
    EXPECT_LT((J.col(static_cast<Eigen::Index>(k)) - fd).norm(), 1e-7) << "joint " << k;
  }
}

TEST(Jacobian, MatchesFiniteDifferencesOnTheReferenceHand) {
  std::mt19937 rng(20240611);
  for (int n = 0; n < 200; ++n) {
    for (const FingerModel& f : hand().fingers) {
      std::vector<double> q;
      for (const JointModel& j : f.joints) {
        q.push_back(std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng));
      }
      expect_jacobian_matches(f, q);
    }
  }
}

TEST(Jacobian, MatchesFiniteDifferencesOnRandomChains) {
  std::mt19937 rng(7);
  for (int n = 0; n < 100; ++n) {
    const FingerModel f = random_chain(rng, 5);
    std::vector<double> q;
    for (int k = 0; k < 5; ++k) q.push_back(std::uniform_real_distribution<double>(-2, 2)(rng));
    expect_jacobian_matches(f, q);
  }
}

TEST(Jacobian, KnownColumnsOfTheStraightFinger) {
  // Straight finger 1 (along +z at x = 0.045): the abduction moves the tip not at all (it is on
  // the axis), flexion1 moves it along -x at (L1 + L2) m/rad, flexion2 at L2 m/rad.
  const Eigen::Matrix3Xd J = position_jacobian(hand().fingers[0], std::vector<double>{0, 0, 0});
  EXPECT_LT(J.col(0).norm(), kPoseTol);
  EXPECT_LT((J.col(1) - Eigen::Vector3d(-(kProximal + kDistal), 0, 0)).norm(), kPoseTol);
  EXPECT_LT((J.col(2) - Eigen::Vector3d(-kDistal, 0, 0)).norm(), kPoseTol);
}

TEST(Descend, ReachesReachableTargetAndStopsAtLimitsOtherwise) {
  const FingerModel& f1 = hand().fingers[0];
  const Eigen::Vector3d target = by_hand(0, 0.2, 0.3, 0.9);
  std::vector<double> q{0, -0.2, 0.9};
  EXPECT_LT(descend_within_limits(f1, target, q), 1e-10);
  EXPECT_TRUE(within_limits(f1, q));
  // 1 m straight out along the palm normal: the nearest reachable point is the straight finger
  // (q = 0 is within the limits), 1 - 0.13 m away.
  std::vector<double> q2{0.3, 0.4, 0.5};
  const double r = descend_within_limits(f1, Eigen::Vector3d(kBaseRadius, 0, 1.0), q2);
  EXPECT_NEAR(r, 1.0 - (kKnuckle + kProximal + kDistal), 1e-9);
  EXPECT_TRUE(within_limits(f1, q2));
}

}  // namespace
}  // namespace graspkit::kinematics
