#pragma once
// The stage interfaces. Each is an abstract class with one virtual that does the work, a stable
// name and a major.minor version: a plugin built against version M.m loads into a host of M.n
// when n >= m (additions bump minor, anything else bumps major).
#include <functional>
#include <string>
#include <vector>

#include "graspkit/export.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

// What the host offers a selector: the stages that rank and filter candidates live in other
// plugins (scoring) or need the hand, the IK solver and the palm pose (reachability), which only
// the host has. Both calls may be made many times and must not be stored beyond select().
struct SelectionContext {
  // Score of a candidate (larger better) from the host's ranking stages
  // (stages.contacts.rank: a ForceDistributor then an IndexEvaluator's scalar); NaN, with the
  // reason in *why_not (when non-null), when the ranking distributor or index finds it infeasible.
  // Empty function: the selector uses its own geometric score.
  std::function<double(const ContactSet&, std::string* why_not)> score;
  // Reachability of a candidate in the given finger order (contact i for finger i): IK within the
  // joint limits (a collision check joins later). Empty: everything is reachable (no hand).
  std::function<bool(const ContactSet&, std::string* why_not)> reachable;
  // Direction (atan2 in the object's x-y plane, rad) of each finger's base seen from O_obj, for
  // assigning fingers to contacts; empty without a hand.
  std::vector<double> finger_bearing_rad;
  // What `score` returns, for reports, e.g. "psi (pinv_polygon + contact_margin)".
  std::string score_name;
};

// 2.0: select() takes the SelectionContext; ContactSelection gained `dropped`, ContactSet gained
// `scores` (both appended, so 1.x distributors and evaluators still read ContactSet correctly).
// 2.1: GraspProblem gained the spatial fields (appended; plugins only read the problem).
class GRASPKIT_EXPORT ContactSelector {
 public:
  static constexpr const char* kInterfaceName = "graspkit.ContactSelector";
  static constexpr unsigned kVersionMajor = 2;
  static constexpr unsigned kVersionMinor = 1;
  virtual ~ContactSelector();
  virtual ContactSelection select(const GraspProblem& problem, const SelectionContext& context) = 0;
};

// 2.0: ForcePlan gained the spatial fields. Appending to a struct the plugin *returns by value*
// changes what the plugin must construct (an older plugin would leave the new members
// unconstructed), so it is a major version, unlike appending to a struct it only reads.
class GRASPKIT_EXPORT ForceDistributor {
 public:
  static constexpr const char* kInterfaceName = "graspkit.ForceDistributor";
  static constexpr unsigned kVersionMajor = 2;
  static constexpr unsigned kVersionMinor = 0;
  virtual ~ForceDistributor();
  virtual ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) = 0;
};

// 1.1: GraspProblem and ForcePlan gained the spatial fields (read-only here).
// 1.2: a class may declare its outputs (static kOutputs, graspkit/plugin.hpp: units, meaning,
// the primary scalar's direction), and the host checks reports against them. Nothing a 1.1
// plugin sees changed, so 1.1 plugins load (outputs undeclared, units printed "?").
class GRASPKIT_EXPORT IndexEvaluator {
 public:
  static constexpr const char* kInterfaceName = "graspkit.IndexEvaluator";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 2;
  virtual ~IndexEvaluator();
  virtual IndexReport evaluate(const GraspProblem& problem, const ContactSet& contacts,
                               const ForcePlan& forces) = 0;
};

class GRASPKIT_EXPORT IkSolver {
 public:
  static constexpr const char* kInterfaceName = "graspkit.IkSolver";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 1;
  virtual ~IkSolver();
  virtual IkResult solve(const IkRequest& request) = 0;
};

}  // namespace graspkit

#include "graspkit/actuator.hpp"
