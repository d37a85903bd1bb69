#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/reach_shell.hpp"
#include "graspkit/pipeline/palm_placement.hpp"
#include "graspkit/pipeline/palm_spatial.hpp"

namespace graspkit {
namespace {

// One pose that passed IK and the joint margin, waiting for its collision check.
struct SpatialPoseCandidate {
  Eigen::Isometry3d X_OH;
  std::size_t permutation;
  double margin;
  IkResult ik;
};

// The state of one search: the inputs, the counts, and the best pose so far.
class SpatialPalmSearch {
 public:
  SpatialPalmSearch(const std::shared_ptr<const HandModel>& hand, IkSolver& ik,
                    const HandCollisionChecker& collision, const std::vector<Eigen::Vector3d>& t,
                    const std::vector<double>& dr, const SpatialPalmOptions& options,
                    PalmSearchBudget* budget, PalmSearchResult& result,
                    const std::vector<Eigen::Vector3d>& normals)
      : hand_(hand),
        ik_(ik),
        collision_(collision),
        targets_(t),
        dr_(dr),
        options_(options),
        budget_(budget),
        result_(result),
        normals_(normals),
        outward_test_(options.outward_min_cos > -1.0 && normals.size() == t.size()),
        reach_(finger_reach_spheres(*hand, options.reach_slack_m)),
        permutations_(options.all_assignments ? finger_permutations(t.size())
                                              : finger_permutations(0)) {
    if (!options.all_assignments) {
      permutations_.front().resize(t.size());
      std::iota(permutations_.front().begin(), permutations_.front().end(), 0);
    }
    centroid_ = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : t) centroid_ += p;
    centroid_ /= static_cast<double>(t.size());
    for (std::size_t f = 0; f < hand->fingers.size(); ++f) {
      auto one = std::make_shared<HandModel>();
      one->name = hand->name;
      one->fingers = {hand->fingers[f]};
      if (f < hand->q_preferred_rad.size()) one->q_preferred_rad = {hand->q_preferred_rad[f]};
      IkRequest request;
      request.hand = std::move(one);
      request.stop_at_unreachable = true;
      finger_requests_.push_back(std::move(request));
    }
    finger_ik_.resize(hand->fingers.size() * t.size());
    if (options.reach_shell) {
      for (const FingerModel& f : hand->fingers) shells_.emplace_back(f);
    }
  }

  [[nodiscard]] const Eigen::Vector3d& centroid() const { return centroid_; }
  [[nodiscard]] std::size_t permutation_count() const { return permutations_.size(); }

  // Reach, IK and margin for every finger assignment at this palm pose (or only `only`).
  void evaluate(const Eigen::Isometry3d& X_OH, std::vector<SpatialPoseCandidate>& out,
                std::size_t only = std::numeric_limits<std::size_t>::max()) {
    // The palm's own shapes (the disc) reaching under the table: every assignment collides with
    // the support, known without IK or FCL. On the short scans (the mug) most side approaches
    // to low contacts end here rather than in IK and the collision test.
    if (collision_.options().support_plane && collision_.palm_table_m(X_OH) < 0.0) {
      const std::size_t n =
          only == std::numeric_limits<std::size_t>::max() ? permutations_.size() : 1;
      evaluated_ += n;
      result_.collision_support += n;
      return;
    }
    const Eigen::Isometry3d X_HO = X_OH.inverse();
    p_H_.clear();
    for (const Eigen::Vector3d& p : targets_) p_H_.push_back(X_HO * p);
    for (FingerIk& m : finger_ik_) m.state = m.shell = 0;
    for (std::size_t k = 0; k < permutations_.size(); ++k) {
      if (only != std::numeric_limits<std::size_t>::max() && k != only) continue;
      ++evaluated_;
      if ((evaluated_ & 63u) == 0 && budget_) {
        budget_->note(64);
        if (budget_->expired()) out_of_time_ = true;
      }
      const std::vector<int>& perm = permutations_[k];
      bool reachable = true;
      for (std::size_t f = 0; f < reach_.size() && reachable; ++f) {
        reachable =
            (p_H_[static_cast<std::size_t>(perm[f])] - reach_[f].base_H).norm() <= reach_[f].max_m;
      }
      if (!reachable) {
        ++result_.out_of_reach;
        continue;
      }
      // IK finger by finger, each (finger, target) pair solved once per pose and shared by the
      // assignments (6 assignments of 3 targets need at most 9 one-finger solves, not 18): the
      // IK stage solves each finger for its own target alone, so the joint values are those of
      // the whole-hand request.
      // The shell test of every finger before any solve: a pose fails IK when one finger does,
      // so a pair outside its shell makes the other fingers' solves moot.
      bool solved_all = true;
      for (std::size_t f = 0; f < reach_.size() && solved_all; ++f) {
        solved_all = in_shell(f, static_cast<std::size_t>(perm[f]));
      }
      for (std::size_t f = 0; f < reach_.size() && solved_all; ++f) {
        solved_all = finger_ik(f, static_cast<std::size_t>(perm[f])).ok;
      }
      if (!solved_all) {
        ++result_.ik_failed;
        continue;
      }
      IkResult solved;
      for (std::size_t f = 0; f < reach_.size(); ++f) {
        const FingerIk& m = finger_ik(f, static_cast<std::size_t>(perm[f]));
        solved.q_rad.insert(solved.q_rad.end(), m.q_rad.begin(), m.q_rad.end());
        solved.reachable.push_back(true);
        solved.residual_m.push_back(m.residual_m);
      }
      const double margin = joint_limit_margin(*hand_, solved.q_rad);
      if (margin < options_.joint_margin_min_rad) {
        ++result_.joint_margin;
        continue;
      }
      if (outward_test_) {
        bool outward = true;
        for (std::size_t f = 0; f < reach_.size() && outward; ++f) {
          const auto j = static_cast<std::size_t>(perm[f]);
          const Eigen::Vector3d u_O = X_OH.linear() * distal_direction(f, j);
          outward = u_O.dot(-normals_[j]) >= options_.outward_min_cos;
        }
        if (!outward) {
          ++result_.distal_inward;
          continue;
        }
      }
      ++result_.reachable_poses;
      out.push_back({X_OH, k, margin, std::move(solved)});
    }
  }

  // Collision checks in order of decreasing margin; the first free one with a margin above
  // `better_than` is chosen. The rest of the list is counted as not checked.
  bool choose(std::vector<SpatialPoseCandidate>& list, double better_than) {
    std::stable_sort(list.begin(), list.end(),
                     [](const SpatialPoseCandidate& a, const SpatialPoseCandidate& b) {
                       return a.margin > b.margin;
                     });
    for (std::size_t i = 0; i < list.size(); ++i) {
      SpatialPoseCandidate& c = list[i];
      if (budget_ && budget_->expired()) out_of_time_ = true;  // FCL costs far more than this
      if (c.margin <= better_than || i >= options_.max_collision_checks || out_of_time_) {
        result_.not_chosen += list.size() - i;
        return false;
      }
      const std::vector<int>& perm = permutations_[c.permutation];
      std::vector<double> dr_finger;
      for (int contact : perm) {
        const auto j = static_cast<std::size_t>(contact);
        dr_finger.push_back(j < dr_.size() ? dr_[j] : 0.0);
      }
      // The boolean test with early exit for every pose; the full report (every shape's exact
      // clearance) only for the pose chosen.
      std::string why;
      const HandHit hit = collision_.first_hit(c.X_OH, c.ik.q_rad, dr_finger,
                                               first_collision_.empty() ? &why : nullptr);
      ++result_.collision_checked;
      if (hit != HandHit::kNone) {
        if (hit == HandHit::kObject) {
          ++result_.collision_object;
        } else {
          ++result_.collision_support;
        }
        if (first_collision_.empty()) first_collision_ = why;
        continue;
      }
      HandCollisionReport report = collision_.check(c.X_OH, c.ik.q_rad, dr_finger);
      if (!report.collision_free) {  // both are exact; kept so a disagreement cannot pass a hit
        ++result_.collision_object;
        if (first_collision_.empty()) first_collision_ = report.reason;
        continue;
      }
      result_.not_chosen += list.size() - i - 1;
      if (result_.found) ++result_.not_chosen;  // the pose this one replaces
      result_.found = true;
      result_.X_OH = c.X_OH;
      result_.ik = std::move(c.ik);
      result_.collision = std::move(report);
      result_.joint_margin_rad = c.margin;
      result_.finger_contact = perm;
      permutation_ = c.permutation;
      return true;
    }
    return false;
  }

  [[nodiscard]] bool out_of_time() const { return out_of_time_; }
  [[nodiscard]] std::size_t evaluated() const { return evaluated_; }
  [[nodiscard]] std::size_t chosen_permutation() const { return permutation_; }
  [[nodiscard]] const std::string& first_collision() const { return first_collision_; }

 private:
  // One finger's IK for one target at the current pose (state 0: not solved yet).
  struct FingerIk {
    int state = 0;  // 0 not solved, 1 reached, -1 not
    bool ok = false;
    std::vector<double> q_rad;
    double residual_m = 0.0;
    Eigen::Vector3d u_H = Eigen::Vector3d::Zero();  // tip centre -> distal joint, unit (outward)
    bool u_known = false;                           // u_H computed for this solve
    int shell = 0;  // 0 not tested yet, 1 in the finger's shell, -1 outside (IK fails)
  };
  const FingerIk& finger_ik(std::size_t finger, std::size_t target) {
    FingerIk& m = finger_ik_[finger * targets_.size() + target];
    if (m.state != 0) return m;
    if (!in_shell(finger, target)) {
      m.ok = false;
      m.state = -1;
      return m;
    }
    IkRequest& request = finger_requests_[finger];
    request.p_HF_targets.assign(1, p_H_[target]);
    IkResult r = ik_.solve(request);
    m.ok = r.status == StageStatus::kOk && r.reachable.size() == 1 && r.reachable.front();
    m.state = m.ok ? 1 : -1;
    m.q_rad = std::move(r.q_rad);
    m.residual_m = r.residual_m.empty() ? 0.0 : r.residual_m.front();
    m.u_known = false;
    return m;
  }

  // Outside the finger's workspace shell (kinematics::FingerReachShell: no joint values within
  // the limits come within the IK tolerance of the target), IK would fail: the pair is counted as
  // it would be, without the solve. Once per pair and pose.
  bool in_shell(std::size_t finger, std::size_t target) {
    FingerIk& m = finger_ik_[finger * targets_.size() + target];
    if (m.shell == 0) {
      m.shell = finger >= shells_.size() ||
                        shells_[finger].may_reach(p_H_[target], options_.reach_slack_m)
                    ? 1
                    : -1;
    }
    return m.shell > 0;
  }

  // The distal link's direction from the fingertip centre for a solved (finger, target) pair,
  // computed when the outward test first asks (most solved pairs end at another finger's IK or
  // the margin): the last joint's frame maps the tip's offset p_LF, so u = -R p_LF / |p_LF|.
  const Eigen::Vector3d& distal_direction(std::size_t finger, std::size_t target) {
    FingerIk& m = finger_ik_[finger * targets_.size() + target];
    if (!m.u_known) {
      const FingerModel& model = hand_->fingers[finger];
      Eigen::Matrix3d R_HL;
      (void)kinematics::fingertip_position(model, m.q_rad, R_HL);
      const Eigen::Vector3d tip = R_HL * model.p_LF;
      m.u_H = tip.norm() > 0.0 ? Eigen::Vector3d(-tip / tip.norm()) : Eigen::Vector3d::Zero();
      m.u_known = true;
    }
    return m.u_H;
  }

  std::shared_ptr<const HandModel> hand_;
  IkSolver& ik_;
  const HandCollisionChecker& collision_;
  const std::vector<Eigen::Vector3d>& targets_;
  const std::vector<double>& dr_;
  const SpatialPalmOptions& options_;
  PalmSearchBudget* budget_;
  PalmSearchResult& result_;
  const std::vector<Eigen::Vector3d>& normals_;
  bool outward_test_;
  std::vector<FingerReach> reach_;
  std::vector<std::vector<int>> permutations_;
  Eigen::Vector3d centroid_;
  std::vector<IkRequest> finger_requests_;            // per finger: a one-finger hand
  std::vector<FingerIk> finger_ik_;                   // fingers x targets, for the current pose
  std::vector<kinematics::FingerReachShell> shells_;  // per finger; empty: no shell test
  std::vector<Eigen::Vector3d> p_H_;
  std::size_t evaluated_ = 0;
  bool out_of_time_ = false;
  std::size_t permutation_ = 0;
  std::string first_collision_;
};

std::string spatial_drop_summary(const PalmSearchResult& r, double margin_min_rad) {
  return fmt::format(
      "{} out of reach, {} IK failed, {} joint margin < {:.3g} rad, {}{} collide with the object, "
      "{} collide with the support plane, {} passed but not chosen",
      r.out_of_reach, r.ik_failed, r.joint_margin, margin_min_rad,
      r.distal_inward > 0
          ? fmt::format("{} distal link into its contact's surface, ", r.distal_inward)
          : "",
      r.collision_object, r.collision_support, r.not_chosen);
}

}  // namespace

PalmSearchBudget::PalmSearchBudget(double time_limit_s, bool progress)
    : time_limit_s_(time_limit_s),
      progress_(progress),
      start_(Clock::now()),
      deadline_(start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(std::min(time_limit_s, 1e6)))),
      last_print_(start_) {}

bool PalmSearchBudget::expired() const { return Clock::now() >= deadline_; }

void PalmSearchBudget::note(std::size_t poses) {
  if (poses == 0) ++candidates_;
  poses_ += poses;
  if (!progress_) return;
  const Clock::time_point now = Clock::now();
  if (now - last_print_ < std::chrono::seconds(1)) return;
  last_print_ = now;
  std::fprintf(stderr, "graspkit: palm search: %zu candidate tuples, %zu poses, %.1f s of %.3g s\n",
               candidates_, poses_, std::chrono::duration<double>(now - start_).count(),
               time_limit_s_);
}

Eigen::Isometry3d approach_pose(const Eigen::Vector3d& approach_O, double roll_rad,
                                const Eigen::Vector3d& origin_O) {
  const Eigen::Vector3d z = approach_O.normalized();
  // Reference x: e_x projected off the approach (palm-down with roll = -yaw gives palm_down_pose),
  // e_y when the approach is within ~8 deg of +-x.
  const Eigen::Vector3d e =
      std::abs(z.x()) < 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (e - e.dot(z) * z).normalized();
  Eigen::Matrix3d R0;
  R0.col(0) = x;
  R0.col(1) = z.cross(x);
  R0.col(2) = z;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R0 * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = origin_O;
  return X;
}

std::vector<Eigen::Vector3d> fibonacci_directions(int n) {
  std::vector<Eigen::Vector3d> d;
  if (n <= 1) return {-Eigen::Vector3d::UnitZ()};
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = -1.0 + (2.0 * i + 1.0) / n;  // from near -z (palm-down) up
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    d.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return d;
}

std::vector<std::vector<int>> finger_permutations(std::size_t k) {
  std::vector<int> p(k);
  std::iota(p.begin(), p.end(), 0);
  std::vector<std::vector<int>> all;
  do {
    all.push_back(p);
  } while (std::next_permutation(p.begin(), p.end()));
  return all;
}

PalmSearchResult search_spatial_palm_pose(const std::shared_ptr<const HandModel>& hand,
                                          IkSolver& ik, const HandCollisionChecker& collision,
                                          const std::vector<Eigen::Vector3d>& targets_O,
                                          const std::vector<double>& tip_deformation_m,
                                          const SpatialPalmOptions& options,
                                          PalmSearchBudget* budget,
                                          const std::vector<Eigen::Vector3d>& contact_normals_O) {
  PalmSearchResult result;
  result.spatial = true;
  if (targets_O.empty() || targets_O.size() != hand->fingers.size()) {
    result.reason = fmt::format("{} fingertip targets for a hand with {} fingers", targets_O.size(),
                                hand->fingers.size());
    return result;
  }
  if (budget) budget->note(0);
  SpatialPalmSearch search(hand, ik, collision, targets_O, tip_deformation_m, options, budget,
                           result, contact_normals_O);
  const std::vector<Eigen::Vector3d> directions = fibonacci_directions(options.directions);
  const int rolls = std::max(1, options.rolls);
  const int standoffs = std::max(
      1, static_cast<int>(std::floor(
             (options.standoff_max_m - options.standoff_min_m) / options.standoff_step_m + 1e-9)) +
             1);
  result.directions = directions.size();
  result.rolls = static_cast<std::size_t>(rolls);
  result.standoffs = static_cast<std::size_t>(standoffs);
  result.permutations = search.permutation_count();

  // Coarse pass: the whole grid.
  std::vector<SpatialPoseCandidate> coarse;
  constexpr double kAnyMargin = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& a : directions) {
    if (search.out_of_time()) break;
    for (int ir = 0; ir < rolls && !search.out_of_time(); ++ir) {
      const double roll = 2 * std::numbers::pi * ir / rolls;
      // The stand-off moves the origin only: one rotation for the whole column.
      Eigen::Isometry3d X = approach_pose(a, roll, Eigen::Vector3d::Zero());
      for (int is = 0; is < standoffs; ++is) {
        const double s = options.standoff_min_m + is * options.standoff_step_m;
        X.translation() = search.centroid() - s * a;
        search.evaluate(X, coarse);
      }
    }
    // Reachability only: the first direction with a collision-free pose ends the search (its
    // best-margin pose is the answer; every pose on the list was checked or counted).
    if (options.stop_at_first && !coarse.empty()) {
      if (search.choose(coarse, kAnyMargin)) break;
      coarse.clear();
    }
  }
  result.poses = search.evaluated();  // the whole grid unless stopped early or out of time
  if (!result.found) search.choose(coarse, kAnyMargin);

  // Fine passes around the best pose, with its finger assignment: rotations about H's x, y
  // (tilting the approach) and z (roll) by -h, 0, +h and stand-offs by -h_s, 0, +h_s.
  double h_angle = std::sqrt(4 * std::numbers::pi / static_cast<double>(directions.size())) / 2;
  double h_roll = std::numbers::pi / rolls;
  double h_standoff = options.standoff_step_m / 2;
  for (int level = 0; level < (options.stop_at_first ? 0 : options.refinements) && result.found &&
                      !search.out_of_time();
       ++level) {
    const Eigen::Isometry3d best = result.X_OH;
    const Eigen::Vector3d a = best.linear().col(2);
    const double s0 = (search.centroid() - best.translation()).dot(a);
    std::vector<SpatialPoseCandidate> fine;
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j) {
        for (int r = -1; r <= 1; ++r) {
          for (int t = -1; t <= 1; ++t) {
            if (i == 0 && j == 0 && r == 0 && t == 0) continue;
            Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
            X.linear() = best.linear() * (Eigen::AngleAxisd(i * h_angle, Eigen::Vector3d::UnitX()) *
                                          Eigen::AngleAxisd(j * h_angle, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(r * h_roll, Eigen::Vector3d::UnitZ()))
                                             .toRotationMatrix();
            const double s = s0 + t * h_standoff;
            X.translation() = search.centroid() - s * X.linear().col(2);
            search.evaluate(X, fine, search.chosen_permutation());
          }
        }
      }
    }
    search.choose(fine, result.joint_margin_rad);
    h_angle /= 2;
    h_roll /= 2;
    h_standoff /= 2;
  }
  result.time_limited = search.out_of_time();
  result.refined_poses = search.evaluated() - result.poses;

  const std::string searched = fmt::format(
      "{} poses ({} directions x {} rolls x {} stand-offs {:.3g}..{:.3g} m x {} finger "
      "assignments) and {} refined",
      result.poses, result.directions, result.rolls, result.standoffs, options.standoff_min_m,
      options.standoff_max_m, result.permutations, result.refined_poses);
  const std::string budget_note =
      result.time_limited
          ? fmt::format("; the palm search's time limit ({:.3g} s) ended the search",
                        budget ? budget->time_limit_s() : 0.0)
          : "";
  if (!result.found) {
    result.reason =
        fmt::format("no palm pose reaches every contact without collision: {}: {}{}", searched,
                    spatial_drop_summary(result, options.joint_margin_min_rad), budget_note);
    if (!search.first_collision().empty())
      result.reason += fmt::format(" (first collision: {})", search.first_collision());
    return result;
  }
  if (result.time_limited) {
    result.reason = "best pose so far" + budget_note;
  }
  const Eigen::Matrix3d R = result.X_OH.linear();
  result.approach_O = R.col(2);
  result.standoff_m = (search.centroid() - result.X_OH.translation()).dot(result.approach_O);
  const Eigen::Matrix3d R0 =
      approach_pose(result.approach_O, 0.0, Eigen::Vector3d::Zero()).linear();
  const Eigen::Matrix3d Rz = R0.transpose() * R;
  result.roll_rad = std::atan2(Rz(1, 0), Rz(0, 0));
  // rpy with R = Rz(yaw) Ry(pitch) Rx(roll), as hand.palm_rpy.
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
  result.rpy = {ypr[2], ypr[1], ypr[0]};
  return result;
}

}  // namespace graspkit
