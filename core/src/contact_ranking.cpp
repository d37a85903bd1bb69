#include "graspkit/core/contact_ranking.hpp"

#include <cmath>
#include <limits>

#include "graspkit/core/did_you_mean.hpp"
#include "graspkit/core/plugin_error.hpp"
#include "graspkit/core/stage_guard.hpp"

namespace graspkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void say(std::string* why_not, std::string text) {
  if (why_not) *why_not = std::move(text);
}

}  // namespace

RankingSpec ranking_spec(const Config& config, const YAML::Node& rank) {
  RankingSpec spec;
  spec.forces = YAML::Load("{plugin: pinv_polygon}");
  spec.index = YAML::Load("{plugin: contact_margin, with: {samples: 0}}");
  if (!rank.IsDefined() || rank.IsNull()) return spec;
  const std::string path = "stages.contacts.rank";
  if (!rank.IsMap()) {
    config.fail(rank, path,
                "expected {forces: {plugin, with}, index: {plugin, with}, scalar: NAME}");
  }
  const std::vector<std::string> known = {"forces", "index", "scalar"};
  for (auto it = rank.begin(); it != rank.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      config.fail(it->first, path + "." + key,
                  "unknown key" + did_you_mean(key, known) + "; known: forces, index, scalar");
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
  return spec;
}

SelectionContext make_selection_context(const GraspProblem& problem,
                                        std::shared_ptr<const RankingStages> ranking,
                                        std::shared_ptr<const ReachabilityStages> reach) {
  SelectionContext context;
  // Reachability needs forces (Eq. 9 depths), so it uses the ranking distributor; without one it
  // would have to invent forces, so it is left out.
  if (ranking) {
    context.score_name = ranking->scalar + " (" + ranking->forces_stage.plugin + " + " +
                         ranking->index_stage.plugin + ")";
    context.score = [problem, ranking](const ContactSet& set, std::string* why_not) {
      const ForcePlan plan =
          guarded(ranking->forces_stage, [&] { return ranking->forces->distribute(problem, set); });
      if (plan.status != StageStatus::kOk) {
        say(why_not, ranking->forces_stage.plugin + ": " + plan.reason);
        return kNaN;
      }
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
      return it->second;
    };
  }
  if (ranking && reach && reach->hand && reach->ik) {
    context.reachable = [problem, ranking, reach](const ContactSet& set, std::string* why_not) {
      const ForcePlan plan =
          guarded(ranking->forces_stage, [&] { return ranking->forces->distribute(problem, set); });
      if (plan.status != StageStatus::kOk) {
        say(why_not, "no forces for the fingertip targets: " + plan.reason);
        return false;
      }
      std::vector<double> dr;
      const std::vector<Eigen::Vector3d> targets =
          fingertip_targets(problem.fingertip, set, plan.normal_n, &dr);
      if (reach->palm_auto && reach->collision) {
        const PalmSearchResult found = guarded(reach->ik_stage, [&] {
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
