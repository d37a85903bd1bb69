#include "graspkit/comparison/comparison_run.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "graspkit/config/problem_config.hpp"
#include "graspkit/execution/execution.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "variant_overrides.hpp"

namespace graspkit {
namespace {

std::string cell_name(const ComparisonProblem& p, const ComparisonVariant& v) {
  return "variant '" + v.name + "' on problem '" + p.name + "'";
}

// Each problem's stages, read once by the first cell whose variant switches a stage's plugin.
class ProblemStagesCache {
 public:
  explicit ProblemStagesCache(std::size_t problems) : once_(problems), stages_(problems) {}
  const ProblemStages* get(const ComparisonProblem& p, std::size_t problem,
                           const ComparisonVariant& v) {
    if (!switches_a_stage(v)) return nullptr;
    std::call_once(once_[problem], [&] { stages_[problem] = problem_stages(p); });
    return &stages_[problem];
  }

 private:
  std::vector<std::once_flag> once_;
  std::vector<ProblemStages> stages_;
};

Config cell_config(const ComparisonProblem& p, const ComparisonVariant& v,
                   const ProblemStages* stages = nullptr) {
  try {
    return Config::load_file(p.config, cell_overrides(p, v, nullptr, stages));
  } catch (const ConfigError& e) {
    throw ConfigError(cell_name(p, v) + ": " + e.what());
  }
}

// A pipeline for one cell; errors name the cell.
std::unique_ptr<Pipeline> cell_pipeline(const Config& config, const PluginLoader& loader,
                                        const ComparisonProblem& p, const ComparisonVariant& v) {
  try {
    return std::make_unique<Pipeline>(config, loader);
  } catch (const ConfigError& e) {
    throw ConfigError(cell_name(p, v) + ": " + e.what());
  } catch (const PluginError& e) {
    throw PluginError(e.kind(), cell_name(p, v) + ": " + e.what());
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per stage, the median over the repeats of its time (stages summed within one plan).
std::vector<std::pair<std::string, double>> median_times(
    const std::vector<std::vector<StageTiming>>& repeats) {
  std::vector<std::string> order{"total"};
  std::map<std::string, std::vector<double>> samples;
  for (const auto& timing : repeats) {
    std::map<std::string, double> sum;
    double total = 0.0;
    for (const StageTiming& t : timing) {
      if (std::find(order.begin(), order.end(), t.stage) == order.end()) order.push_back(t.stage);
      sum[t.stage] += t.seconds;
      total += t.seconds;
    }
    samples["total"].push_back(total);
    for (const auto& [stage, s] : sum) samples[stage].push_back(s);
  }
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& stage : order) out.emplace_back(stage, median(samples[stage]));
  return out;
}

// The index plugins one worker evaluates with: its own instances, so no plugin object is shared
// between threads.
struct WorkerJudges {
  std::vector<std::shared_ptr<IndexEvaluator>> measures;
  std::vector<std::shared_ptr<IndexEvaluator>> sweep;
};

Params sweep_params(const PluginLoader& loader, const ErrorSweep& sweep, double translation_m) {
  YAML::Node with;
  with["samples"] = sweep.samples;
  with["max_translation"] = translation_m;
  with["phi"] = sweep.phi_rad;
  with["seed"] = sweep.seed;
  const Config where = Config::load_string("{}", "error_sweep", ".");
  return bind_params(loader.load_class("monte_carlo_contact").params, with, where, "error_sweep");
}

WorkerJudges make_judges(const ComparisonSpec& spec, const PluginLoader& loader) {
  WorkerJudges j;
  for (const ComparisonMeasure& m : spec.measures) {
    j.measures.push_back(loader.create<IndexEvaluator>(m.plugin, m.params));
  }
  for (double t : spec.sweep.translations_m) {
    j.sweep.push_back(
        loader.create<IndexEvaluator>("monte_carlo_contact", sweep_params(loader, spec.sweep, t)));
  }
  return j;
}

ReportValue field(const ExecutionReport& report, const std::string& key) {
  for (const auto& [k, v] : report.fields) {
    if (k == key) return v;
  }
  return std::monostate{};
}

// The Actuator that simulates (simulate.plugin: sim, mujoco, ...).
ClassInfo simulation_actuator(const SimulationTrials& trials, const PluginLoader& loader) {
  const ClassInfo info = loader.load_class(trials.plugin);
  if (info.interface_name != Actuator::kInterfaceName) {
    throw PluginError(PluginError::Kind::kInterfaceMismatch,
                      "simulate.plugin: '" + trials.plugin + "' is a " + info.interface_name +
                          ", not an " + Actuator::kInterfaceName);
  }
  return info;
}

void simulate(const ComparisonSpec& spec, const PluginLoader& loader, const Config& config,
              const PlanResult& plan, std::size_t problem, CellResult& cell,
              const std::atomic<bool>* stop) {
  const SimulationTrials& trials = spec.simulate;
  if (!plan.feasible || !plan.ik) {
    cell.sim_reason =
        plan.feasible ? "no joint targets (the config has no hand or ik stage)" : "plan infeasible";
    return;
  }
  const ClassInfo info = simulation_actuator(trials, loader);
  // The pipeline config's actuator parameters apply when it names the same plugin.
  YAML::Node base(YAML::NodeType::Map);
  // Lookups of missing keys in a const node give invalid nodes: test IsDefined first.
  const YAML::Node stages = config.root()["stages"];
  const YAML::Node stage = stages.IsDefined() && stages.IsMap() ? stages["actuator"] : YAML::Node();
  if (stage.IsDefined() && stage.IsMap() && stage["plugin"].IsDefined() &&
      stage["plugin"].IsScalar() && stage["plugin"].Scalar() == trials.plugin &&
      stage["with"].IsDefined() && stage["with"].IsMap()) {
    base = YAML::Clone(stage["with"]);
  }
  if (trials.with.IsMap()) {
    for (auto it = trials.with.begin(); it != trials.with.end(); ++it) {
      base[it->first.Scalar()] = YAML::Clone(it->second);
    }
  }
  const ExecutionOptions execution = execution_options(config);
  for (std::int64_t s = 0; s < trials.samples; ++s) {
    if (stop && stop->load()) return;
    const std::array<double, 3> e =
        simulated_pose_error(trials, problem, static_cast<std::size_t>(s));
    YAML::Node with = YAML::Clone(base);
    with["initial_offset"] = std::vector<double>{e[0], e[1], 0.0};
    with["initial_rotation"] = std::vector<double>{0.0, 0.0, e[2]};
    with["write_csv"] = false;
    const Params params = bind_params(info.params, with, config, "simulate.with");
    const std::shared_ptr<Actuator> actuator = loader.create<Actuator>(trials.plugin, params);
    const ExecutionResult run =
        execute_plan(plan, *actuator, trials.plugin, execution, {}, "compare", stop);
    if (run.interrupted) return;
    ++cell.sim_runs;
    const ReportValue lost = field(run.report, "lost");
    const ReportValue held = field(run.report, "held");
    const bool is_lost = std::holds_alternative<bool>(lost) && std::get<bool>(lost);
    // Without a lift `held` is null: holding means not losing the object.
    const bool is_held = std::holds_alternative<bool>(held) ? std::get<bool>(held) : !is_lost;
    cell.sim_lifted += std::holds_alternative<bool>(held) ? 1 : 0;
    cell.sim_lost += is_lost ? 1 : 0;
    cell.sim_held += is_held ? 1 : 0;
    if (!is_held && cell.sim_reason.empty()) {
      cell.sim_reason = run.reason.empty() ? run.report.reason : run.reason;
    }
  }
}

// With a hand: a palm pose reaches every contact, within the joint limits and without collision.
// A searched pose (hand.palm_pose: auto) is found or not; a fixed one must pass IK and the
// collision check. A selector that checks reachability returns no tuple when none is reachable,
// so then there is no plan and no pose.
bool cell_palm_found(const PlanResult& plan) {
  if (plan.palm_search) return plan.palm_search->found;
  return plan.ik && plan.ik->status == StageStatus::kOk &&
         (!plan.collision || plan.collision->collision_free);
}

CellResult run_cell(const ComparisonSpec& spec, const PluginLoader& loader, WorkerJudges& judges,
                    ProblemStagesCache& stages, std::size_t problem, std::size_t variant,
                    const std::atomic<bool>* stop, const Config* loaded) {
  const ComparisonProblem& p = spec.problems[problem];
  const ComparisonVariant& v = spec.variants[variant];
  CellResult cell;
  const Config config = loaded ? *loaded : cell_config(p, v, stages.get(p, problem, v));
  const std::unique_ptr<Pipeline> pipeline = cell_pipeline(config, loader, p, v);
  std::vector<std::vector<StageTiming>> timings;
  PlanResult plan;
  for (std::int64_t r = 0; r < spec.repeats; ++r) {
    PlanResult again = pipeline->plan();
    timings.push_back(again.timing);
    if (r == 0) plan = std::move(again);
  }
  cell.time_s = median_times(timings);
  cell.feasible = plan.feasible;
  const YAML::Node hand = config.root()["hand"];
  cell.has_hand = hand.IsDefined() && !hand.IsNull();
  if (cell.has_hand) cell.reachable = cell_palm_found(plan);
  cell.reason = plan.reason;
  cell.planned = plan.selection.status == StageStatus::kOk && !plan.contacts.contacts.empty() &&
                 plan.forces.status == StageStatus::kOk && !plan.forces.normal_n.empty();
  if (cell.planned) {
    cell.method_used = plan.forces.method_used;
    cell.normal_n = plan.forces.normal_n;
    cell.tangential_n = plan.forces.tangential_n;
    for (std::size_t m = 0; m < judges.measures.size(); ++m) {
      const auto start = std::chrono::steady_clock::now();
      const IndexReport report =
          judges.measures[m]->evaluate(plan.problem, plan.contacts, plan.forces);
      cell.time_s.emplace_back(
          "measure." + spec.measures[m].name,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      cell.measures.push_back(
          {report.status, report.reason, report.primary, report.scalars, report.per_contact});
      if (p.name == spec.curves_problem && !cell.curve &&
          spec.measures[m].plugin == "contact_margin" && !report.curves.empty()) {
        cell.curve = report.curves.front();
      }
    }
    const auto sweep_start = std::chrono::steady_clock::now();
    for (const auto& sweep : judges.sweep) {
      const IndexReport report = sweep->evaluate(plan.problem, plan.contacts, plan.forces);
      const auto it = report.scalars.find("kept_fraction");
      if (const auto phi = report.scalars.find("phi_rad"); phi != report.scalars.end()) {
        cell.sweep_phi_rad = phi->second;
      }
      cell.kept_sweep.push_back(report.status == StageStatus::kOk && it != report.scalars.end()
                                    ? it->second
                                    : std::numeric_limits<double>::quiet_NaN());
    }
    if (!judges.sweep.empty()) {
      cell.time_s.emplace_back(
          "error_sweep",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - sweep_start).count());
    }
  }
  if (spec.simulate.samples > 0) {
    const auto start = std::chrono::steady_clock::now();
    simulate(spec, loader, config, plan, problem, cell, stop);
    if (stop && stop->load() && cell.sim_runs < spec.simulate.samples && cell.sim_reason.empty()) {
      return cell;  // interrupted mid-simulation: the cell stays undone
    }
    cell.time_s.emplace_back(
        "simulate",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  cell.done = true;
  return cell;
}

std::string utc_now() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", now);
}

}  // namespace

std::size_t ComparisonResult::done() const {
  return static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [](const CellResult& c) { return c.done; }));
}

std::vector<std::string> ComparisonResult::timed_stages() const {
  std::vector<std::string> order;
  for (const CellResult& c : cells) {
    for (const auto& [stage, s] : c.time_s) {
      if (std::find(order.begin(), order.end(), stage) == order.end()) order.push_back(stage);
    }
  }
  return order;
}

std::array<double, 3> simulated_pose_error(const SimulationTrials& trials, std::size_t problem,
                                           std::size_t sample) {
  std::seed_seq seq{static_cast<std::uint64_t>(trials.seed), static_cast<std::uint64_t>(problem),
                    static_cast<std::uint64_t>(sample)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Uniform in the disc: radius sqrt(u) R.
  const double radius = trials.max_translation_m * std::sqrt(unit(rng));
  const double angle = 2.0 * std::numbers::pi * unit(rng);
  const double yaw = trials.max_rotation_rad * (2.0 * unit(rng) - 1.0);
  return {radius * std::cos(angle), radius * std::sin(angle), yaw};
}

void validate_comparison(const ComparisonSpec& spec, const PluginLoader& loader) {
  if (spec.variants.empty()) {
    throw ConfigError(spec.file.string() +
                      ": no variants: add variants: or --variant NAME:KEY=VALUE");
  }
  if (spec.problems.empty()) throw ConfigError(spec.file.string() + ": no problems");
  std::set<std::pair<std::string, std::string>> seen;  // (config, kind)
  for (const ComparisonProblem& p : spec.problems) {
    const bool generated = p.kind == "random_planar" || p.kind == "random_spatial";
    const bool first = seen.insert({p.config.string(), p.kind}).second;
    if (!first && generated) continue;
    // Every variant on the first mesh of a config; each further mesh is loaded once (with the
    // first variant), so a bad scan fails before work without loading every scan V times.
    const std::size_t variants = !first && p.kind == "mesh" ? 1 : spec.variants.size();
    for (std::size_t i = 0; i < variants; ++i) {
      const ComparisonVariant& v = spec.variants[i];
      const Config config = cell_config(p, v);
      (void)cell_pipeline(config, loader, p, v);
    }
  }
  (void)make_judges(spec, loader);
  // A misspelt or missing simulator (e.g. mujoco in a build without MuJoCo) fails before work.
  if (spec.simulate.samples > 0) (void)simulation_actuator(spec.simulate, loader);
}

ComparisonResult run_comparison(const ComparisonSpec& spec, const PluginLoader& loader,
                                const ComparisonOptions& options) {
  ComparisonResult result;
  result.spec = spec;
  for (std::size_t v = 0; v < spec.variants.size(); ++v)
    result.dropped_with.push_back(dropped_with(spec, v));
  result.started_utc = utc_now();
  const std::size_t total = spec.problems.size() * spec.variants.size();
  result.cells.resize(total);
  std::size_t threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  threads = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(total, 1));
  result.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t finished = 0;
  std::exception_ptr failure;
  std::atomic<bool> abort{false};  // a worker failed: the others stop too
  ProblemStagesCache stages(spec.problems.size());
  // Every cell's config and object are read here, on the calling thread, before any worker
  // starts: reading a mesh forks a child for assimp (geometry/child_process) without an exec,
  // and a child forked while another thread holds a lock (ASan's allocator) waits for it for
  // ever. The mesh reader keeps what it read, so the workers' pipelines get these reads back
  // without a child (geometry/mesh.hpp, MeshReader).
  std::vector<std::optional<Config>> configs(threads > 1 ? total : 0);
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (options.stop && options.stop->load()) break;
    const std::size_t problem = i / spec.variants.size(), variant = i % spec.variants.size();
    const ComparisonProblem& p = spec.problems[problem];
    const ComparisonVariant& v = spec.variants[variant];
    try {
      configs[i].emplace(cell_config(p, v, stages.get(p, problem, v)));
      // Each problem's object is built once (its first variant), and again only for a variant
      // that changes the object: a mesh file is read once, and the reader's cache answers after.
      if (variant == 0 || std::any_of(v.overrides.begin(), v.overrides.end(),
                                      [](const std::string& o) { return o.starts_with("object"); }))
        (void)problem_from_config(*configs[i]);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception&) {
      // Left empty: the worker reads it again and records the error in the cell, as without
      // the read-ahead.
    }
  }
  auto worker = [&] {
    try {
      WorkerJudges judges = make_judges(spec, loader);
      for (;;) {
        if ((options.stop && options.stop->load()) || abort.load()) return;
        const std::size_t i = next.fetch_add(1);
        if (i >= total) return;
        const std::size_t problem = i / spec.variants.size(), variant = i % spec.variants.size();
        CellResult cell;
        try {
          cell = run_cell(spec, loader, judges, stages, problem, variant, options.stop,
                          i < configs.size() && configs[i] ? &*configs[i] : nullptr);
        } catch (const ConfigError&) {
          throw;
        } catch (const std::exception& e) {
          cell = CellResult{};
          cell.done = true;
          cell.error = e.what();
          cell.reason = "error: " + cell.error;
        }
        if (!cell.done) return;
        result.cells[i] = std::move(cell);
        const std::lock_guard<std::mutex> lock(progress_mutex);
        ++finished;
        if (options.progress) options.progress(finished, total);
      }
    } catch (...) {
      abort.store(true);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  if (threads == 1) {
    worker();  // on the caller's thread: its CPU time is the comparison's (benchmarks)
  } else {
    std::vector<std::jthread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  if (failure) std::rethrow_exception(failure);
  result.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.interrupted = result.done() < total;
  return result;
}

}  // namespace graspkit
