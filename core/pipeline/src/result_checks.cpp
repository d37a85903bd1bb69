// The host's checks of contact selections, index reports, IK results and execution reports
// (result_checks.hpp); the force plan's are in force_plan_checks.cpp.
#include "graspkit/pipeline/result_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <span>
#include <variant>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/pipeline/spatial_contact_check.hpp"

namespace graspkit {
namespace {

std::string ik_check_mm(const Eigen::Vector3d& p) {
  return fmt::format("({:.3g}, {:.3g}, {:.3g}) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
}

// One candidate's sizes, finite values and unit normals; `which` names it in the message.
// `contact_count` is the hand's finger count, or the first candidate's size without a hand.
std::string selection_check_candidate(const ContactSet& set, std::size_t contact_count, bool hand,
                                      const std::string& which) {
  if (set.contacts.empty()) return which + " has no contacts";
  if (set.contacts.size() != contact_count) {
    return hand ? fmt::format("{} has {} contacts for the hand's {} fingers", which,
                              set.contacts.size(), contact_count)
                : fmt::format("{} has {} contacts, candidate 1 has {}", which, set.contacts.size(),
                              contact_count);
  }
  if (!set.labels.empty() && set.labels.size() != set.contacts.size()) {
    return fmt::format("{} has {} labels for {} contacts (give one per contact or none)", which,
                       set.labels.size(), set.contacts.size());
  }
  for (std::size_t i = 0; i < set.contacts.size(); ++i) {
    const Contact& c = set.contacts[i];
    if (!c.p_OC.allFinite()) {
      return fmt::format("{}: contact {} point ({}, {}, {}) m is not finite", which, i + 1,
                         c.p_OC.x(), c.p_OC.y(), c.p_OC.z());
    }
    if (!c.n_hat_O.allFinite()) {
      return fmt::format("{}: contact {} normal ({}, {}, {}) is not finite", which, i + 1,
                         c.n_hat_O.x(), c.n_hat_O.y(), c.n_hat_O.z());
    }
    const double length = c.n_hat_O.norm();
    if (!(std::abs(length - 1.0) <= kUnitNormalTolerance)) {
      return fmt::format("{}: contact {} normal has length {:.9g}, not 1 (within {:g})", which,
                         i + 1, length, kUnitNormalTolerance);
    }
  }
  return "";
}

}  // namespace

std::string plugin_violation(const StageInfo& stage, const std::string& condition) {
  return fmt::format("{} plugin '{}' ({}): {}", stage.stage, stage.plugin,
                     stage.library.filename().string(), condition);
}

std::string check_contact_selection(const GraspProblem& problem, const ContactSelection& selection,
                                    std::size_t hand_fingers) {
  for (std::size_t k = 0; k < selection.candidates.size(); ++k) {
    const ContactSet& set = selection.candidates[k];
    const std::string which = fmt::format("candidate {}", k + 1);
    const std::size_t count =
        hand_fingers > 0 ? hand_fingers : selection.candidates.front().contacts.size();
    if (std::string bad = selection_check_candidate(set, count, hand_fingers > 0, which);
        !bad.empty())
      return bad;
    // A planar problem without a polygon (a config without `object:`) has no surface to be on.
    const bool has_polygon = problem.prism.polygon_O_m.size() >= 3;
    const std::string off = problem.model == GraspModel::kSpatial
                                ? check_spatial_contacts(problem, set)
                            : has_polygon ? check_prism_contacts(problem.prism, set)
                                          : "";
    if (!off.empty()) return which + ": " + off;
  }
  return "";
}

std::string check_index_report(const ContactSet& contacts, const IndexReport& report,
                               const std::vector<OutputInfo>& declared) {
  const std::size_t count = contacts.contacts.size();
  if (report.primary.empty()) return "names no primary scalar (IndexReport::primary is empty)";
  const auto primary = report.scalars.find(report.primary);
  if (primary == report.scalars.end()) {
    return fmt::format("primary scalar '{}' is not among its scalars", report.primary);
  }
  if (!std::isfinite(primary->second)) {
    return fmt::format("primary scalar {} = {} is not finite", report.primary, primary->second);
  }
  if (!declared.empty()) {
    const OutputInfo* primary = primary_output(declared);
    if (primary && primary->name != report.primary) {
      return fmt::format("names '{}' as its primary scalar, but declares '{}' as the primary",
                         report.primary, primary->name);
    }
    for (const auto& [name, value] : report.scalars) {
      if (!find_output(declared, name, OutputKind::kScalar)) {
        return fmt::format("reports scalar '{}', which its outputs (kOutputs) do not declare",
                           name);
      }
    }
    for (const auto& [name, values] : report.per_contact) {
      if (!find_output(declared, name, OutputKind::kPerContact)) {
        return fmt::format("reports per-contact '{}', which its outputs (kOutputs) do not declare",
                           name);
      }
    }
  }
  for (const auto& [name, values] : report.per_contact) {
    if (values.size() != count) {
      return fmt::format("per-contact '{}' has {} values for {} contacts", name, values.size(),
                         count);
    }
  }
  for (const Curve& curve : report.curves) {
    if (curve.y.size() != count) {
      return fmt::format("curve '{}' has {} rows for {} contacts", curve.name, curve.y.size(),
                         count);
    }
    for (std::size_t i = 0; i < curve.y.size(); ++i) {
      if (curve.y[i].size() != curve.x.size()) {
        return fmt::format("curve '{}' row {} has {} values for {} x values", curve.name, i + 1,
                           curve.y[i].size(), curve.x.size());
      }
    }
  }
  return "";
}

std::string check_ik_result(const IkRequest& request, const IkResult& result,
                            double reach_tolerance_m) {
  const HandModel& hand = *request.hand;
  const std::size_t fingers = hand.fingers.size();
  const std::size_t joints = kinematics::joint_count(hand);
  if (result.q_rad.size() != joints) {
    return fmt::format("returned {} joint angles for a hand with {} joints", result.q_rad.size(),
                       joints);
  }
  if (result.reachable.size() != fingers) {
    return fmt::format("returned {} reachable flags for {} fingers", result.reachable.size(),
                       fingers);
  }
  if (result.residual_m.size() != fingers) {
    return fmt::format("returned {} residuals for {} fingers", result.residual_m.size(), fingers);
  }
  for (std::size_t f = 0; f < fingers; ++f) {
    if (!result.reachable[f])
      return fmt::format("status ok, but finger {} is marked unreachable", f + 1);
  }
  const double fk_tolerance_m = reach_tolerance_m + kFingertipTolerance_m;
  for (std::size_t f = 0; f < fingers && f < request.p_HF_targets.size(); ++f) {
    const FingerModel& finger = hand.fingers[f];
    const std::size_t offset = kinematics::joint_offset(hand, f);
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
      const JointModel& joint = finger.joints[j];
      const double q = result.q_rad[offset + j];
      if (!std::isfinite(q)) {
        return fmt::format("finger {} joint '{}' angle {} is not finite", f + 1, joint.name, q);
      }
      if (q < joint.lower_rad - kJointLimitTolerance_rad ||
          q > joint.upper_rad + kJointLimitTolerance_rad) {
        return fmt::format(
            "finger {} joint '{}' angle {:.6g} rad is outside its limits [{:.6g}, "
            "{:.6g}] rad",
            f + 1, joint.name, q, joint.lower_rad, joint.upper_rad);
      }
    }
    const Eigen::Vector3d p_HF = kinematics::fingertip_position(
        finger, std::span<const double>(result.q_rad).subspan(offset, finger.joints.size()));
    const double miss_m = (p_HF - request.p_HF_targets[f]).norm();
    if (!(miss_m <= fk_tolerance_m)) {
      return fmt::format(
          "finger {}: forward kinematics of the returned angles puts the fingertip "
          "at {}, {:.6g} mm from its target {} (more than {:g} mm)",
          f + 1, ik_check_mm(p_HF), miss_m * 1e3, ik_check_mm(request.p_HF_targets[f]),
          fk_tolerance_m * 1e3);
    }
    if (!(std::abs(miss_m - result.residual_m[f]) <= kFingertipTolerance_m)) {
      return fmt::format(
          "finger {}: claims residual {:.6g} mm, but forward kinematics of the "
          "returned angles is {:.6g} mm from the target",
          f + 1, result.residual_m[f] * 1e3, miss_m * 1e3);
    }
  }
  return "";
}

double stage_reach_tolerance(const StageInfo& stage) {
  const auto it = stage.params.values().find(kinematics::kReachToleranceParam.name);
  if (it == stage.params.values().end()) return 0.0;
  const double* value = std::get_if<double>(&it->second);
  return value ? *value : 0.0;
}

std::string check_execution_report(const ExecutionReport& report) {
  std::set<std::string> names;
  for (std::size_t k = 0; k < report.fields.size(); ++k) {
    const auto& [name, value] = report.fields[k];
    if (name.empty()) return fmt::format("report field {} has no name", k + 1);
    if (!names.insert(name).second) return fmt::format("report field '{}' appears twice", name);
    if (const double* number = std::get_if<double>(&value); number && !std::isfinite(*number)) {
      return fmt::format("report field '{}' = {} is not finite", name, *number);
    }
  }
  return "";
}

}  // namespace graspkit
