#pragma once
// What a comparison gives back: a table for the terminal (variants as columns, medians and
// ranges over the problems), a results folder (one CSV per measure, a JSON summary, an OMPL
// benchmark log) and the statistics behind both. Files: docs/comparison.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/comparison/comparison_run.hpp"

namespace graspkit {

struct Summary {
  std::size_t count = 0;  // finite values
  double median = 0, min = 0, max = 0, q1 = 0, q3 = 0;
};
Summary summarize(std::vector<double> values);  // NaNs are skipped

struct Correlation {
  std::size_t n = 0;
  double pearson = 0, spearman = 0;  // NaN when n < 3 or a side is constant
  // Within each problem, over pairs of variants whose x and y both differ: the share where the
  // higher x also has the higher y (1: always, 0.5: a coin).
  std::size_t pairs = 0;
  double concordance = 0;
};
Correlation correlate(const std::vector<std::vector<double>>& x,
                      const std::vector<std::vector<double>>& y);

// [problem][variant] of a measure's primary scalar (NaN where missing), of the simulated hold
// rate, and of a stage's median time.
std::vector<std::vector<double>> primary_values(const ComparisonResult& result,
                                                std::size_t measure);
std::vector<std::vector<double>> hold_rates(const ComparisonResult& result);
// [problem][variant] of an outcome, "planned", "reachable" or "feasible": 1 or 0, NaN where the
// cell is not done or (reachable) has no hand.
std::vector<std::vector<double>> success_values(const ComparisonResult& result,
                                                const std::string& outcome);
std::vector<std::vector<double>> stage_times(const ComparisonResult& result,
                                             const std::string& stage);

// `values` ([problem][variant]) with every problem where some variant has no finite value set to
// NaN: the problems every variant has a value for (for a measure: every variant planned there).
std::vector<std::vector<double>> common_subset(std::vector<std::vector<double>> values);
// The number of problems in common_subset(values).
std::size_t common_count(const std::vector<std::vector<double>>& values);

// The name of measure m's primary scalar as its plugin reports it ("" before any cell ran it).
std::string measure_primary(const ComparisonResult& result, std::size_t measure);

// The measure whose primary scalar is `primary` (e.g. "psi", "kept_fraction"), if any.
std::optional<std::size_t> measure_with_primary(const ComparisonResult& result,
                                                const std::string& primary);

std::string comparison_table(const ComparisonResult& result);
std::string comparison_json(const ComparisonResult& result);

// Throws std::runtime_error (naming --output) unless `dir` can take a results folder: it does not
// exist (its parent is created), is empty, or holds an older one and nothing else: every entry
// is listed in its marker file (.graspkit-compare) or is a plot in plots/.
void check_results_dir(const std::filesystem::path& dir);

// Writes every file (and the marker listing them, with the spec's hash) into a sibling staging
// folder, then renames it to `dir`, replacing an older results folder there by removing only the
// files its marker lists and its plots; returns the paths written (in `dir`).
std::vector<std::filesystem::path> write_comparison(const ComparisonResult& result,
                                                    const std::filesystem::path& dir);

}  // namespace graspkit
