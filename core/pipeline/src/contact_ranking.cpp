#include "graspkit/pipeline/contact_ranking.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "graspkit/host/plugin_error.hpp"
#include "graspkit/host/stage_guard.hpp"
#include "graspkit/util/did_you_mean.hpp"

namespace graspkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void say(std::string* why_not, std::string text) {
  if (why_not) *why_not = std::move(text);
}

// The ranking distributor's normal forces for the candidate that score planned last, for
// reachable: the triple search (triple_selection.cpp) scores each further finger order of a
// candidate right before checking its reachability, and reachable takes those forces instead of
// planning the same candidate a second time. A candidate is the exact bits of its contacts
// (points and normals, in finger order); only ok plans are kept.
// Only the last candidate, not every scored one: the first finger order of a candidate is scored
// in the ranking pass, thousands of calls before the best few are checked for reachability, and
// keeping every scored plan for them cost more than it saved (configs/pentagon_auto.yaml: 2065
// candidates scored, 10 checked; timing_s.contacts 13.2 -> 15.4 ms, the page faults of its
// ~0.4 MB on this machine, against ~40 us of distribute() saved). Thread-safe.
class LastPlan {
 public:
  void store(const ContactSet& set, const std::vector<double>& normal_n) {
    const std::lock_guard<std::mutex> lock(mutex_);
    bits_.clear();  // keeps its capacity: no allocation per candidate
    for (const Contact& c : set.contacts) {
      for (int k = 0; k < 3; ++k) bits_.push_back(std::bit_cast<std::uint64_t>(c.p_OC[k]));
      for (int k = 0; k < 3; ++k) bits_.push_back(std::bit_cast<std::uint64_t>(c.n_hat_O[k]));
    }
    normal_n_ = normal_n;
  }

  // The kept forces into normal_n when `set` is the candidate planned last.
  bool find(const ContactSet& set, std::vector<double>& normal_n) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (bits_.empty() || bits_.size() != 6 * set.contacts.size()) return false;
    const std::uint64_t* w = bits_.data();
    for (const Contact& c : set.contacts) {
      for (int k = 0; k < 3; ++k) {
        if (*w++ != std::bit_cast<std::uint64_t>(c.p_OC[k])) return false;
      }
      for (int k = 0; k < 3; ++k) {
        if (*w++ != std::bit_cast<std::uint64_t>(c.n_hat_O[k])) return false;
      }
    }
    normal_n = normal_n_;
    return true;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::uint64_t> bits_;  // empty: nothing kept yet
  std::vector<double> normal_n_;
};

}  // namespace

RankingSpec ranking_spec(const Config& config, const YAML::Node& rank, GraspModel model) {
  RankingSpec spec;
  if (model == GraspModel::kSpatial) {  // the planar defaults refuse spatial problems
    spec.forces = YAML::Load("{plugin: min_force}");
    spec.index = YAML::Load("{plugin: ferrari_canny}");
    spec.scalar = "epsilon_l1";
  } else {
    spec.forces = YAML::Load("{plugin: pinv_polygon}");
    spec.index = YAML::Load("{plugin: contact_margin, with: {samples: 0}}");
  }
  if (!rank.IsDefined() || rank.IsNull()) return spec;
  const std::string path = "stages.contacts.rank";
  if (!rank.IsMap()) {
    config.fail(rank, path,
                "expected {forces: {plugin, with}, index: {plugin, with}, scalar: NAME, "
                "order: max|min}");
  }
  const std::vector<std::string> known = {"forces", "index", "scalar", "order"};
  for (auto it = rank.begin(); it != rank.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      config.fail(
          it->first, path + "." + key,
          "unknown key" + did_you_mean(key, known) + "; known: forces, index, scalar, order");
    }
  }
  if (rank["forces"].IsDefined()) spec.forces = rank["forces"];
  if (rank["index"].IsDefined()) spec.index = rank["index"];
  if (const YAML::Node scalar = rank["scalar"]; scalar.IsDefined()) {
    if (!scalar.IsScalar() || scalar.Scalar().empty()) {
      config.fail(scalar, path + ".scalar", "expected the name of one of the index's scalars");
    }
    spec.scalar = scalar.Scalar();
  }
  if (const YAML::Node order = rank["order"]; order.IsDefined()) {
    if (!order.IsScalar() || (order.Scalar() != "max" && order.Scalar() != "min")) {
      config.fail(order, path + ".order",
                  "expected max (the largest scalar first) or min (the least first)");
    }
    spec.minimize = order.Scalar() == "min";
  }
  return spec;
}

SelectionContext make_selection_context(const GraspProblem& problem,
                                        std::shared_ptr<const RankingStages> ranking,
                                        std::shared_ptr<const ReachabilityStages> reach) {
  SelectionContext context;
  // Reachability needs forces (Eq. 9 depths), so it uses the ranking distributor; without one it
  // would have to invent forces, so it is left out.
  const bool reachability = ranking && reach && reach->hand && reach->ik;
  // Only when reachable will ask for the forces again.
  const auto forces = reachability ? std::make_shared<LastPlan>() : nullptr;
  if (ranking) {
    context.score_name = (ranking->minimize ? "-" : "") + ranking->scalar + " (" +
                         (ranking->minimize ? "order: min; " : "") + ranking->forces_stage.plugin +
                         " + " + ranking->index_stage.plugin + ")";
    context.score = [problem, ranking, forces](const ContactSet& set, std::string* why_not) {
      const ForcePlan plan =
          guarded(ranking->forces_stage, [&] { return ranking->forces->distribute(problem, set); });
      if (plan.status != StageStatus::kOk) {
        say(why_not, ranking->forces_stage.plugin + ": " + plan.reason);
        return kNaN;
      }
      if (forces) forces->store(set, plan.normal_n);
      const IndexReport report = guarded(
          ranking->index_stage, [&] { return ranking->index->evaluate(problem, set, plan); });
      if (report.status != StageStatus::kOk) {
        say(why_not, ranking->index_stage.plugin + ": " + report.reason);
        return kNaN;
      }
      const auto it = report.scalars.find(ranking->scalar);
      if (it == report.scalars.end()) {
        std::string names;
        for (const auto& [name, value] : report.scalars)
          names += (names.empty() ? "" : ", ") + name;
        say(why_not, ranking->index_stage.plugin + " reports no scalar '" + ranking->scalar +
                         "' (it has: " + names + ")");
        return kNaN;
      }
      if (!std::isfinite(it->second)) {
        say(why_not, ranking->index_stage.plugin + ": " + ranking->scalar + " is not finite");
        return kNaN;
      }
      return ranking->minimize ? -it->second : it->second;
    };
  }
  if (reachability) {
    context.reachable = [problem, ranking, reach, forces](const ContactSet& set,
                                                          std::string* why_not) {
      std::vector<double> normal_n;
      if (!forces->find(set, normal_n)) {  // not the candidate scored last: plan it here
        ForcePlan plan = guarded(ranking->forces_stage,
                                 [&] { return ranking->forces->distribute(problem, set); });
        if (plan.status != StageStatus::kOk) {
          say(why_not, "no forces for the fingertip targets: " + plan.reason);
          return false;
        }
        normal_n = std::move(plan.normal_n);
      }
      std::vector<double> dr;
      const std::vector<Eigen::Vector3d> targets =
          fingertip_targets(problem.fingertip, set, normal_n, &dr);
      if (reach->palm_auto && reach->collision) {
        const PalmSearchResult found = guarded(reach->ik_stage, [&] {
          if (problem.model == GraspModel::kSpatial) {  // any side, any finger assignment
            // The normals for the selector's distal-link test (outward_min_cos).
            std::vector<Eigen::Vector3d> normals;
            for (const Contact& c : set.contacts) normals.push_back(c.n_hat_O);
            return search_spatial_palm_pose(reach->hand, *reach->ik, *reach->collision, targets, dr,
                                            reach->spatial_palm, reach->budget.get(), normals);
          }
          return search_palm_pose(reach->hand, *reach->ik, *reach->collision, targets, dr,
                                  reach->palm_search);
        });
        if (!found.found) say(why_not, "palm: " + found.reason);
        return found.found;
      }
      IkRequest request;
      request.hand = reach->hand;
      const Eigen::Isometry3d X_HO = reach->X_OH.inverse();
      for (const Eigen::Vector3d& p_OF : targets) request.p_HF_targets.push_back(X_HO * p_OF);
      const IkResult ik = guarded(reach->ik_stage, [&] { return reach->ik->solve(request); });
      if (ik.status != StageStatus::kOk) {
        say(why_not, ik.reason);
        return false;
      }
      if (reach->collision) {
        const HandCollisionReport hit = reach->collision->check(reach->X_OH, ik.q_rad, dr);
        if (!hit.collision_free) {
          say(why_not, "collision: " + hit.reason);
          return false;
        }
      }
      return true;
    };
  }
  // Finger bearings from the palm pose; with palm_auto the yaw is searched later, so X_OH is a
  // nominal palm-down pose and only the bearings' cyclic order (which fixes the assignment of
  // contacts to fingers) carries over.
  if (reach && reach->hand) {
    for (const FingerModel& finger : reach->hand->fingers) {
      Eigen::Vector3d p_H = Eigen::Vector3d::Zero();
      if (!finger.joints.empty()) p_H = finger.joints.front().X_PJ.translation();
      const Eigen::Vector3d p_O = reach->X_OH * p_H;
      context.finger_bearing_rad.push_back(std::atan2(p_O.y(), p_O.x()));
    }
  }
  return context;
}

}  // namespace graspkit
