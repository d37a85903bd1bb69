// The IK plugins `analytic` and `nlopt`, loaded from the build tree as a pipeline loads them, on
// the reference hand (configs/hands/reference_hand.yaml, docs/hand.md).
//
// What is checked, and the tolerances:
// - FK/IK round trips on seeded random joint values within the limits: |FK(q_ik) - target|
//   < 1e-9 m (analytic: closed form, rounding only ~1e-16 x 0.2 m, so 1e-9 leaves 1e6 room
//   for ill-conditioned branches) and < 1e-6 m (nlopt: its reach_tolerance); outputs within
//   the limits exactly (they are clamped); both plugins reach the same fingertip positions;
//   with q_seed = the truth, analytic returns the truth (1e-7 rad, away from singularities);
// - unreachable targets (far away, behind the palm, inside the finger's dead zone) are
//   kInfeasible with a reason naming the finger, and the residual is at most what a dense
//   search of the joint box (41^3 points, refined by descent) finds, +1e-7 m;
// - the paper's Eq. 16 fingertip targets are reachable from the documented palm pose, with
//   margins to the joint limits and without the links entering the pentagonal prism;
// - a finger that is not abduction + 2-link planar: analytic reports kFailed and names nlopt,
//   which solves it; nlopt also solves a 4-joint finger.
// Timings are printed, not asserted (machine-dependent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../../support/plugin_defaults.hpp"
#include "../../support/sanitizer.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
namespace kin = kinematics;

const std::filesystem::path kHandYaml =
    std::filesystem::path(KINEMATICS_REPO_DIR) / "configs" / "hands" / "reference_hand.yaml";

constexpr double kAnalyticTol = 1e-9;
constexpr double kNloptTol = 1e-6;

const PluginLoader& loader() {
  static const PluginLoader instance{LoaderOptions{}};
  return instance;
}

std::shared_ptr<IkSolver> make(const std::string& name,
                               const std::map<std::string, ParamValue>& with = {}) {
  return test::make_plugin<IkSolver>(loader(), name, with);
}

std::shared_ptr<const HandModel> reference_hand() {
  static const auto hand = std::make_shared<const HandModel>(kin::load_hand(kHandYaml).hand);
  return hand;
}

std::vector<double> random_q(const HandModel& hand, std::mt19937& rng) {
  std::vector<double> q;
  for (const FingerModel& f : hand.fingers) {
    for (const JointModel& j : f.joints) {
      q.push_back(std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng));
    }
  }
  return q;
}

std::vector<double> finger_q(const HandModel& hand, const std::vector<double>& q, std::size_t i) {
  const auto off = static_cast<std::ptrdiff_t>(kin::joint_offset(hand, i));
  const auto n = static_cast<std::ptrdiff_t>(hand.fingers[i].joints.size());
  return std::vector<double>(q.begin() + off, q.begin() + off + n);
}

std::vector<Eigen::Vector3d> fk_all(const HandModel& hand, const std::vector<double>& q) {
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < hand.fingers.size(); ++i) {
    p.push_back(kin::fingertip_position(hand.fingers[i], finger_q(hand, q, i)));
  }
  return p;
}

void expect_within_limits(const HandModel& hand, const IkResult& r, const std::string& what) {
  ASSERT_EQ(r.q_rad.size(), kin::joint_count(hand)) << what;
  for (std::size_t i = 0; i < hand.fingers.size(); ++i) {
    EXPECT_TRUE(kin::within_limits(hand.fingers[i], finger_q(hand, r.q_rad, i), 0.0))
        << what << " finger " << i;
  }
}

// Round trips: q -> FK -> IK -> FK.
void round_trips(const std::string& plugin, double tol, int samples, std::uint32_t seed) {
  const auto hand = reference_hand();
  const auto solver = make(plugin);
  std::mt19937 rng(seed);
  for (int n = 0; n < samples; ++n) {
    const std::vector<double> q_true = random_q(*hand, rng);
    IkRequest req{hand, fk_all(*hand, q_true), {}};
    const IkResult r = solver->solve(req);
    const std::string what = plugin + " sample " + std::to_string(n);
    ASSERT_EQ(r.status, StageStatus::kOk) << what << ": " << r.reason;
    expect_within_limits(*hand, r, what);
    const auto p = fk_all(*hand, r.q_rad);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_TRUE(r.reachable[i]) << what;
      EXPECT_LT((p[i] - req.p_HF_targets[i]).norm(), tol) << what << " finger " << i;
      EXPECT_LT(r.residual_m[i], tol) << what;
    }
  }
}

TEST(AnalyticIk, RoundTrips) { round_trips("analytic", kAnalyticTol, 2000, 11); }
TEST(NloptIk, RoundTrips) { round_trips("nlopt", kNloptTol, 300, 12); }
TEST(NloptIk, RoundTripsLbfgs) {
  const auto hand = reference_hand();
  const auto solver = make("nlopt", {{"algorithm", ParamValue(std::string("lbfgs"))}});
  std::mt19937 rng(13);
  for (int n = 0; n < 100; ++n) {
    const std::vector<double> q_true = random_q(*hand, rng);
    const IkResult r = solver->solve(IkRequest{hand, fk_all(*hand, q_true), {}});
    ASSERT_EQ(r.status, StageStatus::kOk) << n << ": " << r.reason;
    for (double res : r.residual_m) EXPECT_LT(res, kNloptTol) << n;
    expect_within_limits(*hand, r, "lbfgs");
  }
}

TEST(AnalyticIk, SeedSelectsTheBranch) {
  const auto hand = reference_hand();
  const auto solver = make("analytic");
  std::mt19937 rng(21);
  int compared = 0;
  for (int n = 0; n < 500; ++n) {
    const std::vector<double> q_true = random_q(*hand, rng);
    const IkResult r = solver->solve(IkRequest{hand, fk_all(*hand, q_true), q_true});
    ASSERT_EQ(r.status, StageStatus::kOk);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto qt = finger_q(*hand, q_true, i);
      // Skip ill-conditioned configurations: elbow straight, or the tip near the abduction axis.
      const auto pose = kin::forward_kinematics(hand->fingers[i], qt);
      const Eigen::Vector3d d = pose.p_HF - pose.X_HJ[0].translation();
      if (std::abs(qt[2]) < 0.05 || std::hypot(d.x(), d.y()) < 1e-3) continue;
      const auto qo = finger_q(*hand, r.q_rad, i);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(qo[k], qt[k], 1e-7) << n << " " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(AnalyticIk, PreferredPostureChoosesBetweenBranches) {
  // A target reachable by both elbow branches within the limits: q3 = +-0.3. With no seed the
  // preferred posture (q3 = 0.9) picks the positive elbow; a seed with q3 < 0 the other one.
  const auto hand = reference_hand();
  const auto solver = make("analytic");
  const double q_up[] = {0.1, 0.2, 0.3};
  // The mirrored elbow is q2' = q2 + 2 atan2(L2 sin q3, L1 + L2 cos q3) = 0.459, q3' = -0.3,
  // also within the limits; the abduction + pi branches are outside +-45 deg.
  std::vector<double> q_all(9, 0.0);
  for (std::size_t i = 0; i < 3; ++i) std::copy(q_up, q_up + 3, q_all.begin() + 3 * i);
  const auto targets = fk_all(*hand, q_all);
  const IkResult a = solver->solve(IkRequest{hand, targets, {}});
  ASSERT_EQ(a.status, StageStatus::kOk);
  EXPECT_NEAR(a.q_rad[2], 0.3, 1e-9);
  std::vector<double> seed(9, 0.0);
  for (std::size_t i = 0; i < 3; ++i) seed[3 * i + 2] = -0.3;
  const IkResult b = solver->solve(IkRequest{hand, targets, seed});
  ASSERT_EQ(b.status, StageStatus::kOk);
  EXPECT_NEAR(b.q_rad[2], -0.3, 1e-9);
  EXPECT_GT(b.q_rad[1], 0.2);  // the other elbow: proximal further in
  const auto pa = fk_all(*hand, a.q_rad), pb = fk_all(*hand, b.q_rad);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT((pa[i] - targets[i]).norm(), kAnalyticTol);
    EXPECT_LT((pb[i] - targets[i]).norm(), kAnalyticTol);
  }
}

// Upper bound on the distance from `target` to the fingertip workspace within the limits: the
// best of a 41^3 grid of the joint box, refined by the bounded descent.
double searched_distance(const FingerModel& f, const Eigen::Vector3d& target) {
  constexpr int kN = 41;
  double best = 1e9;
  std::vector<double> best_q(3), q(3);
  for (int a = 0; a < kN; ++a) {
    for (int b = 0; b < kN; ++b) {
      for (int c = 0; c < kN; ++c) {
        const int idx[3] = {a, b, c};
        for (std::size_t k = 0; k < 3; ++k) {
          q[k] = f.joints[k].lower_rad +
                 (f.joints[k].upper_rad - f.joints[k].lower_rad) * idx[k] / (kN - 1);
        }
        const double d = (kin::fingertip_position(f, q) - target).norm();
        if (d < best) {
          best = d;
          best_q = q;
        }
      }
    }
  }
  return kin::descend_within_limits(f, target, best_q, 500);
}

TEST(IkPlugins, AgreeWhereBothSucceed) {
  const auto hand = reference_hand();
  const auto analytic = make("analytic"), nlopt = make("nlopt");
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  int both = 0, only_one = 0, unreachable = 0;
  double worse_a = -1, worse_b = -1;
  // 60 under the sanitizers (each case exercises the same code; the dense search of the
  // unreachable ones took 136 s of the asan run at 300), 300 in the default preset.
  const int samples = test::kSanitized ? 60 : 300;
  for (int n = 0; n < samples; ++n) {
    // Half round-trip targets, half random points near the workspace (some unreachable).
    std::vector<Eigen::Vector3d> targets = fk_all(*hand, random_q(*hand, rng));
    if (n % 2 == 1) {
      for (auto& t : targets) t += 0.03 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    const IkResult a = analytic->solve(IkRequest{hand, targets, {}});
    const IkResult b = nlopt->solve(IkRequest{hand, targets, {}});
    expect_within_limits(*hand, a, "analytic");
    expect_within_limits(*hand, b, "nlopt");
    const auto pa = fk_all(*hand, a.q_rad), pb = fk_all(*hand, b.q_rad);
    for (std::size_t i = 0; i < 3; ++i) {
      if (a.reachable[i] && b.reachable[i]) {
        ++both;
        EXPECT_LT((pa[i] - pb[i]).norm(), kAnalyticTol + kNloptTol) << n;
      } else if (a.reachable[i] != b.reachable[i]) {
        ++only_one;
        ADD_FAILURE() << "sample " << n << " finger " << i << ": analytic " << a.residual_m[i]
                      << " m, nlopt " << b.residual_m[i] << " m";
      } else {
        // Both unreachable: each residual is a local distance to the same set; compare both
        // with the dense search.
        ++unreachable;
        const double searched = searched_distance(hand->fingers[i], targets[i]);
        worse_a = std::max(worse_a, a.residual_m[i] - searched);
        worse_b = std::max(worse_b, b.residual_m[i] - searched);
        EXPECT_LE(a.residual_m[i], searched + 1e-7) << "analytic, sample " << n << " finger " << i;
        EXPECT_LE(b.residual_m[i], searched + 1e-7) << "nlopt, sample " << n << " finger " << i;
      }
    }
  }
  std::cout << "[ agree    ] both reachable " << both << ", disagreeing " << only_one
            << ", both unreachable " << unreachable << " (largest excess over the search: analytic "
            << worse_a << " m, nlopt " << worse_b << " m)\n";
  // Half the samples are round trips (all three fingers reachable) and some of the perturbed
  // ones stay reachable: at least 4 reachable pairs per 3 samples (more than 400 of 900 at 300).
  EXPECT_GT(both, samples * 4 / 3);
}

TEST(IkPlugins, UnreachableTargetsAreDetected) {
  const auto hand = reference_hand();
  const FingerModel& f1 = hand->fingers[0];
  const std::vector<double> q_ok(9, 0.2);
  const auto reachable_targets = fk_all(*hand, q_ok);
  struct Case {
    const char* what;
    Eigen::Vector3d target;
    double known = -1;  // the exact distance where known
  };
  const Case cases[] = {
      // 1 m out along the palm normal above finger 1: the straight finger is nearest.
      {"far along the normal", Eigen::Vector3d(0.045, 0, 1.0), 1.0 - 0.13},
      {"far sideways", Eigen::Vector3d(0.3, 0.2, 0.05)},
      {"behind the palm", Eigen::Vector3d(0, 0, -0.08)},
      // 5 mm below the flexion1 axis: inside the dead zone (flexion2 <= 110 deg keeps the tip
      // >= 67 mm from that axis).
      {"dead zone", Eigen::Vector3d(0.045, 0, 0.020)},
  };
  for (const char* plugin : {"analytic", "nlopt"}) {
    const auto solver = make(plugin);
    for (const Case& c : cases) {
      std::vector<Eigen::Vector3d> targets = reachable_targets;
      targets[0] = c.target;
      const IkResult r = solver->solve(IkRequest{hand, targets, {}});
      const std::string what = std::string(plugin) + " " + c.what;
      EXPECT_EQ(r.status, StageStatus::kInfeasible) << what;
      EXPECT_THAT(r.reason, HasSubstr("finger f1 cannot reach")) << what;
      EXPECT_THAT(r.reason, ::testing::Not(HasSubstr("f2"))) << what;
      ASSERT_EQ(r.reachable.size(), 3u);
      EXPECT_FALSE(r.reachable[0]) << what;
      EXPECT_TRUE(r.reachable[1] && r.reachable[2]) << what;
      expect_within_limits(*hand, r, what);
      // The residual is what it says: the distance actually left.
      const double left =
          (kin::fingertip_position(f1, finger_q(*hand, r.q_rad, 0)) - c.target).norm();
      EXPECT_NEAR(r.residual_m[0], left, 1e-12) << what;
      const double searched = searched_distance(f1, c.target);
      EXPECT_GT(r.residual_m[0], 0.01) << what;
      EXPECT_LE(r.residual_m[0], searched + 1e-7) << what;
      if (c.known > 0) {
        EXPECT_NEAR(r.residual_m[0], c.known, 1e-7) << what;
      }
      std::cout << "[ residual ] " << what << ": " << r.residual_m[0] << " m (search " << searched
                << " m)\n";
    }
  }
}

// ---- The paper's grasp (Sec. 6, Eq. 16) -------------------------------------------------------

// The palm pose documented in docs/hand.md: H at (0, 0, 0.145) m in the object frame O, palm
// normal -z (fingers point down), yaw -50 deg: R_OH = Rz(-50 deg) Rx(180 deg).
Eigen::Isometry3d paper_palm_pose() {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  X_OH.linear() = (Eigen::AngleAxisd(-50 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_OH.translation() = Eigen::Vector3d(0, 0, 0.145);
  return X_OH;
}

const Eigen::Vector3d kEq16_O[] = {
    {0.01769, -0.02443, 0.028}, {-0.02225, -0.0013, 0.028}, {0.00172, 0.02788, 0.028}};

// The pentagon of configs/paper_pentagon.yaml (counter-clockwise), height 0.100 m.
const double kPentagon[][2] = {{-0.0137, 0.0193},
                               {-0.0137, -0.0257},
                               {0.00227415046091570, -0.0266091298323270},
                               {0.0293108655353287, -0.00267676388528312},
                               {0.0283, 0.0193}};

// Distance from a point to the prism (0 inside).
double prism_distance(const Eigen::Vector3d& p) {
  double outside = -1e9, edge = 1e9;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector2d a(kPentagon[k][0], kPentagon[k][1]);
    const Eigen::Vector2d b(kPentagon[(k + 1) % 5][0], kPentagon[(k + 1) % 5][1]);
    const Eigen::Vector2d e = b - a, x = p.head<2>() - a;
    const Eigen::Vector2d n(e.y(), -e.x());
    outside = std::max(outside, x.dot(n.normalized()));
    const double t = std::clamp(x.dot(e) / e.squaredNorm(), 0.0, 1.0);
    edge = std::min(edge, (x - t * e).norm());
  }
  const double d_xy = outside <= 0 ? 0.0 : edge;
  const double d_z = std::max({p.z() - 0.100, -p.z(), 0.0});
  return std::hypot(d_xy, d_z);
}

// Smallest distance from the segment a-b to the prism, sampled every 0.1 mm.
double segment_prism_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const int n = std::max(2, static_cast<int>((b - a).norm() / 1e-4));
  double best = 1e9;
  for (int k = 0; k <= n; ++k) best = std::min(best, prism_distance(a + (b - a) * k / n));
  return best;
}

TEST(PaperGrasp, Eq16TargetsAreReachable) {
  const auto hand = reference_hand();
  const Eigen::Isometry3d X_OH = paper_palm_pose();
  std::vector<Eigen::Vector3d> targets_H;
  for (const auto& p_O : kEq16_O) targets_H.push_back(X_OH.inverse() * p_O);
  for (const char* plugin : {"analytic", "nlopt"}) {
    const IkResult r = make(plugin)->solve(IkRequest{hand, targets_H, {}});
    ASSERT_EQ(r.status, StageStatus::kOk) << plugin << ": " << r.reason;
    for (std::size_t i = 0; i < 3; ++i) {
      const FingerModel& f = hand->fingers[i];
      const auto q = finger_q(*hand, r.q_rad, i);
      std::cout << "[ paper    ] " << plugin << " finger " << i + 1 << " q = (" << q[0] << ", "
                << q[1] << ", " << q[2] << ") rad, residual " << r.residual_m[i] << " m\n";
      EXPECT_LT(r.residual_m[i], std::string(plugin) == "analytic" ? kAnalyticTol : kNloptTol);
      // Margins to the joint limits of at least 0.3 rad (17 deg) on every joint.
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_GT(q[k] - f.joints[k].lower_rad, 0.3) << plugin << " " << f.joints[k].name;
        EXPECT_GT(f.joints[k].upper_rad - q[k], 0.3) << plugin << " " << f.joints[k].name;
      }
      // No link enters the object: proximal (radius 8 mm) and distal (7 mm) capsules along the
      // link axes stay clear of the prism by 1 mm; the tip centre is r - dr ~ 8.6 mm from it.
      const auto pose = kin::forward_kinematics(f, q);
      const Eigen::Vector3d knuckle = X_OH * pose.X_HJ[1].translation();
      const Eigen::Vector3d elbow = X_OH * pose.X_HJ[2].translation();
      const Eigen::Vector3d tip = X_OH * pose.p_HF;
      const double proximal_gap = segment_prism_distance(knuckle, elbow) - 0.008;
      const double distal_gap = segment_prism_distance(elbow, tip) - 0.007;
      std::cout << "[ paper    ] " << plugin << " finger " << i + 1 << " clearance: proximal "
                << proximal_gap << " m, distal " << distal_gap << " m, flexion1 joint z "
                << knuckle.z() << " m\n";
      EXPECT_GT(proximal_gap, 0.001) << plugin << " proximal";
      EXPECT_GT(distal_gap, 0.001) << plugin << " distal";
      EXPECT_NEAR(prism_distance(tip), 0.0086, 0.0006) << plugin << " tip";
      // The distal link leans inwards (30..50 deg from the vertical), so the contact normal
      // meets the hemispherical dome, not its rim.
      const Eigen::Vector3d distal_dir = (tip - elbow).normalized();
      const double lean = std::acos(-distal_dir.z()) * 180 / std::numbers::pi;
      EXPECT_GT(lean, 30) << plugin;
      EXPECT_LT(lean, 50) << plugin;
    }
  }
}

// ---- Structure detection, other chains --------------------------------------------------------

TEST(AnalyticIk, RejectsNonPlanarFingerAndNloptSolvesIt) {
  HandModel bent = *reference_hand();
  bent.fingers[1].joints[1].axis_J = Eigen::Vector3d(0, -1, 0.1).normalized();
  const auto hand = std::make_shared<const HandModel>(bent);
  std::mt19937 rng(41);
  const auto q_true = random_q(*hand, rng);
  const auto targets = fk_all(*hand, q_true);
  const IkResult a = make("analytic")->solve(IkRequest{hand, targets, {}});
  EXPECT_EQ(a.status, StageStatus::kFailed);
  EXPECT_THAT(a.reason, HasSubstr("finger f2 is not abduction + 2-link planar"));
  EXPECT_THAT(a.reason, HasSubstr("use ik plugin nlopt"));
  expect_within_limits(*hand, a, "analytic failed");
  const IkResult b = make("nlopt")->solve(IkRequest{hand, targets, {}});
  ASSERT_EQ(b.status, StageStatus::kOk) << b.reason;
  const auto p = fk_all(*hand, b.q_rad);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT((p[i] - targets[i]).norm(), kNloptTol);
}

TEST(NloptIk, SolvesAFourJointFinger) {
  // Finger 1 with its distal link split by an extra flexion joint (30 + 20 mm).
  HandModel h;
  h.name = "four";
  FingerModel f = reference_hand()->fingers[0];
  f.joints[2].X_PJ.translation() = Eigen::Vector3d(0, 0, 0.065);
  JointModel extra = f.joints[2];
  extra.name = "f1_flexion3";
  extra.X_PJ = Eigen::Isometry3d::Identity();
  extra.X_PJ.translation() = Eigen::Vector3d(0, 0, 0.030);
  extra.lower_rad = -0.3;
  extra.upper_rad = 1.2;
  f.joints.push_back(extra);
  f.p_LF = Eigen::Vector3d(0, 0, 0.020);
  h.fingers.push_back(f);
  h.q_preferred_rad.push_back({0, -0.2, 0.6, 0.3});
  const auto hand = std::make_shared<const HandModel>(h);
  const auto solver = make("nlopt");
  std::mt19937 rng(51);
  for (int n = 0; n < 100; ++n) {
    const auto q_true = random_q(*hand, rng);
    const auto targets = fk_all(*hand, q_true);
    const IkResult r = solver->solve(IkRequest{hand, targets, {}});
    ASSERT_EQ(r.status, StageStatus::kOk) << n << ": " << r.reason;
    EXPECT_LT((fk_all(*hand, r.q_rad)[0] - targets[0]).norm(), kNloptTol) << n;
    expect_within_limits(*hand, r, "four joints");
  }
  // The analytic plugin refuses it.
  const IkResult a =
      make("analytic")->solve(IkRequest{hand, fk_all(*hand, std::vector<double>(4, 0.1)), {}});
  EXPECT_EQ(a.status, StageStatus::kFailed);
  EXPECT_THAT(a.reason, HasSubstr("4 joints, not 3"));
}

TEST(IkPlugins, BadRequestsFail) {
  for (const char* plugin : {"analytic", "nlopt"}) {
    const auto solver = make(plugin);
    EXPECT_EQ(solver->solve(IkRequest{}).status, StageStatus::kFailed) << plugin;
    const IkResult r = solver->solve(IkRequest{reference_hand(), {Eigen::Vector3d::Zero()}, {}});
    EXPECT_EQ(r.status, StageStatus::kFailed) << plugin;
    EXPECT_THAT(r.reason, HasSubstr("1 fingertip targets for a hand with 3 fingers"));
    const auto targets = fk_all(*reference_hand(), std::vector<double>(9, 0.1));
    const IkResult s = solver->solve(IkRequest{reference_hand(), targets, {0.1, 0.2}});
    EXPECT_EQ(s.status, StageStatus::kFailed) << plugin;
    EXPECT_THAT(s.reason, HasSubstr("q_seed_rad has 2 values"));
  }
}

TEST(IkPlugins, Timing) {
  const auto hand = reference_hand();
  std::mt19937 rng(61);
  std::vector<std::vector<Eigen::Vector3d>> requests;
  for (int n = 0; n < 200; ++n) requests.push_back(fk_all(*hand, random_q(*hand, rng)));
  for (const auto& [plugin, reps] : {std::pair{"analytic", 50}, std::pair{"nlopt", 2}}) {
    const auto solver = make(plugin);
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int rep = 0; rep < reps; ++rep) {
      for (const auto& targets : requests)
        sink += solver->solve(IkRequest{hand, targets, {}}).q_rad[0];
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[ timing   ] " << plugin << ": " << 1e6 * s / (reps * requests.size() * 3.0)
              << " us per finger (" << sink * 0 << ")\n";
  }
}

}  // namespace
}  // namespace graspkit
