// Placeholder until the OMPL log writer lands (ompl_log.hpp).
#include "graspkit/core/comparison_report.hpp"

namespace graspkit {
std::string comparison_ompl_log(const ComparisonResult&) { return ""; }
}  // namespace graspkit
