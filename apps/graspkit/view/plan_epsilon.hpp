#pragma once
// The L1 epsilon of a plan's contacts for the panel. A plan's own index is usually
// contact_margin (Psi, Phi_i); epsilon is the other number grasps are compared by, so the view
// evaluates the ferrari_canny plugin (its declared defaults) on the plan's contacts and forces.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "graspkit/config/config.hpp"
#include "graspkit/types.hpp"

namespace graspkit::view {

// ferrari_canny's scalars (epsilon_l1, ...), or {} with `note` set when it cannot be evaluated
// (plugin not found, not planned, a spatial plan, the plugin's own failure).
[[nodiscard]] std::map<std::string, double> plan_epsilon(const GraspProblem& problem,
                                                         const ContactSet& contacts,
                                                         const ForcePlan& forces,
                                                         const Config& config, std::string& note);

// The same from a plan document: the problem is the config's (its cross-section must be the
// document's, else nothing is evaluated), contacts and forces are the document's.
[[nodiscard]] std::map<std::string, double> plan_epsilon(const nlohmann::json& plan,
                                                         const Config& config, std::string& note);

}  // namespace graspkit::view
