// IkSolver `analytic`: closed-form inverse kinematics for fingers made of an abduction joint
// followed by two parallel flexion joints perpendicular to it (the reference hand,
// docs/hand.md): a 2-link planar arm in a plane turned by the abduction angle, plus the tip.
//
// Structure test, in the first joint's frame A (X_PJ of joint 1): a1 = axis 1,
// a2 = R_12 axis 2, a3 = R_12 R_23 axis 3. The finger qualifies when it has 3 joints,
// |a1 . a2| <= structure_tolerance and |a2 x a3| <= structure_tolerance (a3 = +-a2), and the
// two links seen in the plane normal to a2 are longer than 1e-9 m. Offsets along a2 are
// allowed (they are constant under both flexions: a lateral offset e of the plane from the
// abduction axis), and so are offsets of joint 2 from the abduction axis and a tip off the
// link axis.
//
// Solution, in the basis x = a2 x a1, y = a2, z = a1 of A, target T = (X, Y, Z):
//   v_x = +-sqrt(X^2 + Y^2 - e^2), q1 = atan2(Y, X) - atan2(e, v_x)   (two abduction branches)
//   then the planar problem in the complex plane c = z + i x: o2 + e^{i q2}(c23 + e^{i s q3} c3t)
//   = Z + i v_x, with the law of cosines for the elbow (two elbow branches).
// Every angle is wrapped by 2 pi into the joint range where possible; branches within the
// limits are kept, and the one nearest (Euclidean, in rad) to q_seed, or to the hand's
// preferred posture when no seed is given, wins.
//
// Unreachable (no branch within the limits, or the target outside the workspace): every branch
// clamped into the limits, and the preferred posture, are each improved by a bounded
// Levenberg-Marquardt descent on |FK(q) - T| (kinematics::descend_within_limits); the best is
// returned. Its residual is the distance to a local nearest point of the reachable set, an upper
// bound on the true distance that equals it whenever the nearest point lies in the basin of one
// of these five starts (always so in the tests: residual ~ distance for far targets).
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

using Cplx = std::complex<double>;
using Q3 = std::array<double, 3>;

struct PlanarFinger {
  Eigen::Isometry3d X_AH;   // H -> A
  Eigen::Vector3d x, y, z;  // basis of A
  double e = 0;             // lateral offset along y
  Cplx o2, c23, c3t;        // planar geometry at q2 = q3 = 0
  double b12 = 0;           // arg(c23) - arg(c3t): the elbow angle phi = gamma + b12
  double s3 = 1;            // a3 = s3 * a2
};

// Empty string when the finger has the structure, else why not. (No stream on the hot path:
// constructing one costs more than the whole solve.)
std::string detect(const FingerModel& f, double tol, PlanarFinger& out) {
  if (f.joints.size() != 3) return "it has " + std::to_string(f.joints.size()) + " joints, not 3";
  const Eigen::Vector3d a1 = f.joints[0].axis_J.normalized();
  const Eigen::Matrix3d R2 = f.joints[1].X_PJ.linear();
  const Eigen::Matrix3d R23 = R2 * f.joints[2].X_PJ.linear();
  const Eigen::Vector3d a2 = (R2 * f.joints[1].axis_J).normalized();
  const Eigen::Vector3d a3 = (R23 * f.joints[2].axis_J).normalized();
  if (std::abs(a1.dot(a2)) > tol) {
    std::ostringstream why;
    why << "axis 2 is not perpendicular to axis 1 (|a1.a2| = " << std::abs(a1.dot(a2)) << " > "
        << tol << ")";
    return why.str();
  }
  if (a2.cross(a3).norm() > tol) {
    std::ostringstream why;
    why << "axes 2 and 3 are not parallel (|a2 x a3| = " << a2.cross(a3).norm() << " > " << tol
        << ")";
    return why.str();
  }
  out.z = a1;
  out.y = (a2 - a2.dot(a1) * a1).normalized();
  out.x = out.y.cross(out.z);
  out.s3 = a2.dot(a3) > 0 ? 1.0 : -1.0;
  const Eigen::Vector3d t2 = f.joints[1].X_PJ.translation();
  const Eigen::Vector3d d23 = R2 * f.joints[2].X_PJ.translation();
  const Eigen::Vector3d d3t = R23 * f.p_LF;
  out.e = out.y.dot(t2 + d23 + d3t);
  out.o2 = Cplx(out.z.dot(t2), out.x.dot(t2));
  out.c23 = Cplx(out.z.dot(d23), out.x.dot(d23));
  out.c3t = Cplx(out.z.dot(d3t), out.x.dot(d3t));
  if (std::abs(out.c23) < 1e-9 || std::abs(out.c3t) < 1e-9) {
    return "a link has zero length in the flexion plane";
  }
  out.b12 = std::arg(out.c23) - std::arg(out.c3t);
  out.X_AH = f.joints[0].X_PJ.inverse(Eigen::Isometry);
  return {};
}

// q (within (-3 pi, 3 pi): sums of two atan2 results) wrapped by 2 pi into [lo, hi] when
// possible; `inside` says whether it is. Clamped into [lo, hi] either way.
double wrap_into(double q, double lo, double hi, bool& inside) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTol = 1e-12;
  if (q > kPi) q -= 2 * kPi;
  if (q > kPi) q -= 2 * kPi;
  if (q < -kPi) q += 2 * kPi;
  if (q < -kPi) q += 2 * kPi;
  if (q < lo - kTol && q + 2 * kPi <= hi + kTol) q += 2 * kPi;
  if (q > hi + kTol && q - 2 * kPi >= lo - kTol) q -= 2 * kPi;
  inside = q >= lo - kTol && q <= hi + kTol;
  return std::clamp(q, lo, hi);
}

struct FingerSolution {
  Q3 q{};
  double residual = 0;
};

// The four branches (exact when the target is in the unconstrained workspace, else the nearest
// unconstrained configuration); `inside` per branch. With gamma the elbow angle between the two
// planar links, c23 + e^{i phi} c3t = c23 (1 + e^{i gamma} l2 / l1), so each branch costs one
// atan2 (q2); q1 and gamma are shared by the two elbows.
int branches(const PlanarFinger& pf, const FingerModel& f, const Eigen::Vector3d& p_HF,
             double q1_ref, std::array<Q3, 4>& q, std::array<bool, 4>& inside, bool& exact) {
  const Eigen::Vector3d p = pf.X_AH * p_HF;
  const double X = pf.x.dot(p), Y = pf.y.dot(p), Z = pf.z.dot(p);
  const double rho2 = X * X + Y * Y;
  const double w2 = rho2 - pf.e * pf.e;
  exact = w2 >= 0;
  const double l1 = std::abs(pf.c23), l2 = std::abs(pf.c3t);
  const double azimuth = rho2 < 1e-24 ? q1_ref : std::atan2(Y, X);
  int n = 0;
  for (const double sigma : {1.0, -1.0}) {
    const double vx = sigma * std::sqrt(std::max(w2, 0.0));
    // On the abduction axis (rho = 0) any q1 does: keep the reference, or turn it by pi.
    const double q1 = rho2 < 1e-24 ? (sigma > 0 ? q1_ref : q1_ref + std::numbers::pi)
                                   : azimuth - std::atan2(pf.e, vx);
    const Cplx d = Cplx(Z, vx) - pf.o2;
    double cg = (std::norm(d) - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    if (cg > 1 || cg < -1) {
      exact = false;
      cg = std::clamp(cg, -1.0, 1.0);
    }
    const double gamma = std::acos(cg);
    const double sg_abs = std::sqrt(std::max(0.0, 1 - cg * cg));
    for (const double sg : {1.0, -1.0}) {
      const Cplx arm = pf.c23 * (1.0 + Cplx(cg, sg * sg_abs) * (l2 / l1));
      const Cplx rel = d * std::conj(arm);
      const double q2 = std::atan2(rel.imag(), rel.real());
      const double q3 = pf.s3 * (sg * gamma + pf.b12);
      bool in1 = false, in2 = false, in3 = false;
      q[n][0] = wrap_into(q1, f.joints[0].lower_rad, f.joints[0].upper_rad, in1);
      q[n][1] = wrap_into(q2, f.joints[1].lower_rad, f.joints[1].upper_rad, in2);
      q[n][2] = wrap_into(q3, f.joints[2].lower_rad, f.joints[2].upper_rad, in3);
      inside[n] = in1 && in2 && in3;
      ++n;
    }
  }
  return n;
}

double dist2(const Q3& a, const double* b) {
  double s = 0;
  for (std::size_t k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

class AnalyticIk final : public IkSolver {
 public:
  static constexpr ParamDecl kParams[] = {
      kinematics::kReachToleranceParam,
      {.name = "structure_tolerance",
       .type = ParamType::kDouble,
       .default_yaml = "1e-9",
       .min = 0.0,
       .max = 0.1,
       .doc = "largest |a1.a2| and |a2 x a3| (unit axes) accepted as abduction + 2-link planar; "
              "the closed form treats the axes as exactly perpendicular/parallel, so a tolerance "
              "t costs up to ~t times the finger length in position"},
      {.name = "refine_iterations",
       .type = ParamType::kInt,
       .default_yaml = "100",
       .min = 0.0,
       .max = 10000.0,
       .doc = "descent steps per start when a target is not reachable within the limits (to "
              "find the residual)"},
  };

  explicit AnalyticIk(const Params& params)
      : reach_tol_(params.get_double("reach_tolerance")),
        structure_tol_(params.get_double("structure_tolerance")),
        refine_iterations_(static_cast<int>(params.get_int("refine_iterations"))) {}

  IkResult solve(const IkRequest& request) override {
    IkResult result;
    if (std::string why = kinematics::check_ik_request(request); !why.empty()) {
      return failed(result, std::move(why));
    }
    const HandModel& hand = *request.hand;
    const std::size_t nf = hand.fingers.size();
    const std::size_t dof = kinematics::joint_count(hand);
    std::vector<PlanarFinger> planar(nf);
    for (std::size_t i = 0; i < nf; ++i) {
      const FingerModel& f = hand.fingers[i];
      const std::string why = detect(f, structure_tol_, planar[i]);
      if (!why.empty()) {
        fill_preferred(hand, request, result);
        return failed(result, "finger " + f.name + " is not abduction + 2-link planar (" + why +
                                  "); use ik plugin nlopt");
      }
    }
    result.q_rad.resize(dof);
    result.reachable.assign(nf, false);
    result.residual_m.assign(nf, 0.0);
    std::string unreachable;
    for (std::size_t i = 0; i < nf; ++i) {
      const FingerModel& f = hand.fingers[i];
      const std::size_t off = kinematics::joint_offset(hand, i);
      const double* ref =
          request.q_seed_rad.empty() ? preferred(hand, i) : request.q_seed_rad.data() + off;
      const FingerSolution s =
          solve_finger(planar[i], f, request.p_HF_targets[i], ref, !request.stop_at_unreachable);
      std::copy(s.q.begin(), s.q.end(), result.q_rad.begin() + static_cast<std::ptrdiff_t>(off));
      result.residual_m[i] = s.residual;
      result.reachable[i] = s.residual <= reach_tol_;
      if (!result.reachable[i] && request.stop_at_unreachable) {
        for (std::size_t k = i + 1; k < nf; ++k) {  // not solved: the preferred posture
          const std::size_t o = kinematics::joint_offset(hand, k);
          const double* p = preferred(hand, k);
          std::copy(p, p + 3, result.q_rad.begin() + static_cast<std::ptrdiff_t>(o));
        }
        return kinematics::stop_at_unreachable_finger(hand, i, result);
      }
      if (!result.reachable[i]) {
        std::ostringstream msg;
        msg << (unreachable.empty() ? "" : "; ") << "finger " << f.name
            << " cannot reach its target: " << s.residual
            << " m from the nearest point reached within the joint limits";
        unreachable += msg.str();
      }
    }
    if (!unreachable.empty()) {
      result.status = StageStatus::kInfeasible;
      result.reason = unreachable;
    }
    return result;
  }

 private:
  // distance: when unreachable, find the distance to the workspace (else residual = +inf).
  FingerSolution solve_finger(const PlanarFinger& pf, const FingerModel& f,
                              const Eigen::Vector3d& target, const double* ref,
                              bool distance) const {
    std::array<Q3, 4> q{};
    std::array<bool, 4> inside{};
    bool exact = false;
    const int n = branches(pf, f, target, ref[0], q, inside, exact);
    FingerSolution best;
    double best_d = std::numeric_limits<double>::infinity();
    if (exact) {
      for (int b = 0; b < n; ++b) {
        if (!inside[b]) continue;
        const double d = dist2(q[b], ref);
        if (d < best_d) {
          best_d = d;
          best.q = q[b];
        }
      }
    }
    if (best_d < std::numeric_limits<double>::infinity()) {
      best.residual = (kinematics::fingertip_position(f, best.q) - target).norm();
      if (best.residual <= reach_tol_) return best;
    }
    // Not reachable within the limits: the best bounded descent from each branch and from ref.
    best.residual = std::numeric_limits<double>::infinity();
    if (!distance) {
      std::copy(ref, ref + 3, best.q.begin());
      return best;
    }
    std::array<Q3, 5> starts{};
    for (int b = 0; b < n; ++b) starts[b] = q[b];
    for (std::size_t k = 0; k < 3; ++k) starts[4][k] = ref[k];
    for (Q3& s : starts) {
      const double r = kinematics::descend_within_limits(f, target, s, refine_iterations_);
      if (r < best.residual - 1e-15 ||
          (std::abs(r - best.residual) <= 1e-15 && dist2(s, ref) < dist2(best.q, ref))) {
        best.residual = r;
        best.q = s;
      }
    }
    return best;
  }

  static const double* preferred(const HandModel& hand, std::size_t i) {
    static const double kZero[3] = {0, 0, 0};
    if (i < hand.q_preferred_rad.size() && hand.q_preferred_rad[i].size() == 3) {
      return hand.q_preferred_rad[i].data();
    }
    return kZero;
  }

  static void fill_preferred(const HandModel& hand, const IkRequest& request, IkResult& result) {
    result.q_rad.clear();
    for (std::size_t i = 0; i < hand.fingers.size(); ++i) {
      const FingerModel& f = hand.fingers[i];
      std::vector<double> q(f.joints.size(), 0.0);
      if (i < hand.q_preferred_rad.size() && hand.q_preferred_rad[i].size() == q.size()) {
        q = hand.q_preferred_rad[i];
      }
      for (std::size_t k = 0; k < q.size(); ++k) {
        q[k] = std::clamp(q[k], f.joints[k].lower_rad, f.joints[k].upper_rad);
      }
      result.q_rad.insert(result.q_rad.end(), q.begin(), q.end());
      result.reachable.push_back(false);
      result.residual_m.push_back(
          (kinematics::fingertip_position(f, q) - request.p_HF_targets[i]).norm());
    }
  }

  static IkResult& failed(IkResult& result, std::string reason) {
    result.status = StageStatus::kFailed;
    result.reason = std::move(reason);
    return result;
  }

  double reach_tol_;
  double structure_tol_;
  int refine_iterations_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(graspkit::plugins::AnalyticIk, graspkit::IkSolver,
                                       "analytic",
                                       "Closed-form fingertip IK for abduction + 2-link planar "
                                       "fingers (the reference hand); all branches, joint limits"))
