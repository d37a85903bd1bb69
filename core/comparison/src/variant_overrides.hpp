#pragma once
// The runner's side of cell_overrides (comparison_run.hpp): each problem's stages are read once
// and shared by its variants' cells, instead of once per cell.
#include <map>
#include <string>
#include <vector>

#include "graspkit/comparison/comparison_run.hpp"

namespace graspkit {

struct StagePlugin {
  std::string plugin;
  std::vector<std::string> with_keys;
};
using ProblemStages = std::map<std::string, StagePlugin>;  // by stage name

// The plugin and with: keys of each stage of the problem's config, before any variant.
ProblemStages problem_stages(const ComparisonProblem& problem);

// Whether the variant sets some stage's plugin without its with: (so cell_overrides needs the
// problem's stages).
bool switches_a_stage(const ComparisonVariant& variant);

// cell_overrides with the problem's stages already read (`known`; null: read them here).
std::vector<std::string> cell_overrides(const ComparisonProblem& problem,
                                        const ComparisonVariant& variant,
                                        std::vector<DroppedWith>* dropped,
                                        const ProblemStages* known);

}  // namespace graspkit
