#pragma once
// The stage interfaces. Each is an abstract class with one virtual that does the work, a stable
// name and a major.minor version: a plugin built against version M.m loads into a host of M.n
// when n >= m (additions bump minor, anything else bumps major).
#include "graspkit/export.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

class GRASPKIT_EXPORT ContactSelector {
 public:
  static constexpr const char* kInterfaceName = "graspkit.ContactSelector";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 0;
  virtual ~ContactSelector();
  virtual ContactSelection select(const GraspProblem& problem) = 0;
};

class GRASPKIT_EXPORT ForceDistributor {
 public:
  static constexpr const char* kInterfaceName = "graspkit.ForceDistributor";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 0;
  virtual ~ForceDistributor();
  virtual ForcePlan distribute(const GraspProblem& problem, const ContactSet& contacts) = 0;
};

class GRASPKIT_EXPORT IndexEvaluator {
 public:
  static constexpr const char* kInterfaceName = "graspkit.IndexEvaluator";
  static constexpr unsigned kVersionMajor = 1;
  static constexpr unsigned kVersionMinor = 0;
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
