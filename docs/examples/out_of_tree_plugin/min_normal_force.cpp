// An IndexEvaluator that scores a grasp by its smallest normal force (N): the fingertip closest
// to letting go. A plain reading of the ForcePlan, no mechanics needed: an interface-only plugin
// (it links graspkit::interfaces alone).
#include <algorithm>
#include <cmath>

#include <graspkit/plugin.hpp>

namespace example {

class MinNormalForce final : public graspkit::IndexEvaluator {
 public:
  // What it reports, with units (IndexEvaluator 1.2): tables and comparisons print them, and a
  // ranking by min_normal_force takes the declared direction (larger is better) by default.
  static constexpr graspkit::OutputDecl kOutputs[] = {
      {.name = "min_normal_force",
       .unit = "N",
       .doc = "the smallest normal force of the plan",
       .primary = true,
       .better = graspkit::Better::kLarger},
      {.name = "weakest_finger", .unit = "1", .doc = "the finger with that force (1-based)"},
      {.name = "normal_force",
       .kind = graspkit::OutputKind::kPerContact,
       .unit = "N",
       .doc = "n_i, the plan's normal forces"},
  };

  explicit MinNormalForce(const graspkit::Params& /*params*/) {}

  graspkit::IndexReport evaluate(const graspkit::GraspProblem& /*problem*/,
                                 const graspkit::ContactSet& contacts,
                                 const graspkit::ForcePlan& forces) override {
    graspkit::IndexReport report;
    report.primary = "min_normal_force";
    if (forces.normal_n.empty() || forces.normal_n.size() != contacts.contacts.size()) {
      report.status = graspkit::StageStatus::kInfeasible;
      report.reason = "min_normal_force needs one normal force per contact";
      return report;
    }
    const auto weakest = std::min_element(forces.normal_n.begin(), forces.normal_n.end());
    report.scalars["min_normal_force"] = *weakest;
    report.scalars["weakest_finger"] =
        static_cast<double>(std::distance(forces.normal_n.begin(), weakest) + 1);
    report.per_contact["normal_force"] = forces.normal_n;
    return report;
  }
};

}  // namespace example

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(example::MinNormalForce, graspkit::IndexEvaluator,
                                       "min_normal_force",
                                       "Smallest normal force of the grasp, N (example plugin)"))
