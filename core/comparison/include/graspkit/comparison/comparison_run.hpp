#pragma once
// Running a comparison: every (problem, variant) cell plans with the variant's pipeline, is judged
// by the measures, swept over pose errors and optionally simulated. Cells run on a pool of threads;
// each result depends only on its cell, so the values are the same for any thread count (times
// are not). A stop request finishes the cells in flight and leaves the rest undone.
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/comparison/comparison_spec.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/types.hpp"

namespace graspkit {

struct MeasureValue {
  StageStatus status = StageStatus::kOk;
  std::string reason;
  std::string primary;
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> per_contact;  // e.g. contact_margin's phi per finger
};

struct CellResult {
  bool done = false;
  std::string error;      // the cell's pipeline could not be built or a plugin threw
  bool planned = false;   // contacts and forces succeeded: the measures apply
  bool feasible = false;  // the whole pipeline succeeded (IK and collision too, with a hand)
  bool has_hand = false;  // the cell's config has a hand: feasible includes IK and collision
  // With a hand: a palm pose was found that reaches every contact without collision (empty
  // without a hand). A selector that filters by reachability plans only reachable tuples.
  std::optional<bool> reachable;
  std::string reason;  // why not feasible
  std::string method_used;
  std::vector<double> normal_n, tangential_n;
  std::vector<MeasureValue> measures;  // per spec measure (empty when not planned)
  std::vector<double> kept_sweep;      // per sweep level (empty when not planned)
  double sweep_phi_rad = 0.0;          // the sweep's rotation bound for this problem
  // Median over the repeats of each stage's time in s, in the pipeline's order; "total" is the
  // whole plan; "measure.<name>" each measure (timed once).
  std::vector<std::pair<std::string, double>> time_s;
  std::optional<Curve> curve;  // contact_margin's dr_i(theta), for the curves problem
  // Simulation (spec.simulate.samples > 0 and a plan with joint targets).
  std::int64_t sim_runs = 0, sim_held = 0, sim_lost = 0;
  // Trials whose actuator reported `held` (it lifted the object); in the others, held means the
  // object was not lost (no lift: e.g. a spatial plan in a sim actuator that does not lift one).
  std::int64_t sim_lifted = 0;
  std::string sim_reason;  // why not simulated, or the first failure's reason
};

// A with: block a variant drops: it sets stages.<stage>.plugin to another plugin than the
// problem's and does not set stages.<stage>.with itself, so the problem's parameters (those of
// `from_plugin`) would be rejected by, or silently carried over to, `to_plugin`.
struct DroppedWith {
  std::string stage;  // e.g. "forces"
  std::string from_plugin, to_plugin;
  std::vector<std::string> keys;  // the dropped parameters
};

// The overrides a cell loads its problem's config with: the problem's, then `stages.S.with={}`
// for each with: block the variant drops (appended to `dropped`), then the variant's.
std::vector<std::string> cell_overrides(const ComparisonProblem& problem,
                                        const ComparisonVariant& variant,
                                        std::vector<DroppedWith>* dropped = nullptr);

// The with: blocks variant `variant` drops on any problem of the spec, without repeats.
std::vector<DroppedWith> dropped_with(const ComparisonSpec& spec, std::size_t variant);

// One line saying what was dropped and how to keep parameters, for stderr.
std::string dropped_with_text(const std::string& variant, const DroppedWith& dropped);

struct ComparisonResult {
  ComparisonSpec spec;
  std::vector<std::vector<DroppedWith>> dropped_with;  // per variant
  std::vector<CellResult> cells;                       // problem-major: cells[p * variants + v]
  bool interrupted = false;
  std::size_t threads = 1;
  double elapsed_s = 0.0;
  std::string started_utc;

  const CellResult& cell(std::size_t problem, std::size_t variant) const {
    return cells[problem * spec.variants.size() + variant];
  }
  std::size_t done() const;
  // Stage names in the order first seen over all cells ("total" first).
  std::vector<std::string> timed_stages() const;
};

struct ComparisonOptions {
  std::size_t threads = 0;  // 0: every core
  const std::atomic<bool>* stop = nullptr;
  // Called after each cell with (cells done, cells total), from the worker that finished it,
  // one call at a time.
  std::function<void(std::size_t, std::size_t)> progress;
};

// Checks every variant against every distinct pipeline config (and the first generated problem)
// by building its pipeline, so a bad override fails before any work: a ConfigError or PluginError
// naming the variant and the problem.
void validate_comparison(const ComparisonSpec& spec, const PluginLoader& loader);

ComparisonResult run_comparison(const ComparisonSpec& spec, const PluginLoader& loader,
                                const ComparisonOptions& options = {});

// The pose error of simulated trial `sample` of problem `problem`: [x, y] m and yaw rad.
std::array<double, 3> simulated_pose_error(const SimulationTrials& trials, std::size_t problem,
                                           std::size_t sample);

}  // namespace graspkit
