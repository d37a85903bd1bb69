// graspkit compare: planners side by side on the same problems (docs/comparison.md).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/comparison/comparison_report.hpp"
#include "graspkit/comparison/comparison_run.hpp"
#include "graspkit/config/config.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "results_dir.hpp"
#include "sigint_scope.hpp"

namespace graspkit::cli {
namespace {

// On a terminal one line redrawn in place; otherwise a line every tenth of the work, so logs stay
// short. Called after each cell, one call at a time.
class ProgressBar {
 public:
  ProgressBar(std::size_t variants, bool enabled)
      : variants_(variants),
        enabled_(enabled),
        tty_(isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}

  void update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return;
    const std::size_t tenth = done * 10 / total;
    if (!tty_ && tenth == last_tenth_ && done != total) return;
    last_tenth_ = tenth;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // A terminal is redrawn at most ten times a second.
    if (tty_ && done != total && elapsed - last_draw_s_ < 0.1) return;
    last_draw_s_ = elapsed;
    const double eta =
        done ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = done * kWidth / total;
    const std::string line =
        fmt::format("compare [{}{}] {}/{} cells ({} of {} problems) {:.1f} s, ETA {:.0f} s",
                    std::string(filled, '#'), std::string(kWidth - filled, '.'), done, total,
                    done / variants_, total / variants_, elapsed, eta);
    std::fputs(tty_ ? ("\r" + line + "\033[K").c_str() : (line + "\n").c_str(), stderr);
    if (tty_ && done == total) std::fputs("\n", stderr);
  }

  void finish() {
    if (enabled_ && tty_) std::fputs("\n", stderr);
  }

 private:
  std::size_t variants_;
  bool enabled_, tty_;
  std::size_t last_tenth_ = 0;
  double last_draw_s_ = -1.0;
  std::chrono::steady_clock::time_point start_;
};

// "COUNT[:SEED]"
std::pair<std::size_t, unsigned> random_flag(const std::string& text) {
  const std::size_t colon = text.find(':');
  try {
    std::size_t used = 0;
    const long count = std::stol(text.substr(0, colon), &used);
    if (used != text.substr(0, colon).size() || count < 1) throw std::invalid_argument(text);
    long seed = 1;
    if (colon != std::string::npos) {
      seed = std::stol(text.substr(colon + 1), &used);
      if (used != text.size() - colon - 1 || seed < 0) throw std::invalid_argument(text);
    }
    return {static_cast<std::size_t>(count), static_cast<unsigned>(seed)};
  } catch (const std::logic_error&) {
    throw ConfigError("--random-planar " + text + ": expected COUNT[:SEED], COUNT >= 1, SEED >= 0");
  }
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string config;
    std::vector<std::string> variants;
    std::vector<std::string> overrides;
    std::string random_planar;
    std::size_t threads = 0;
    std::string statistics;
    std::string output;
    bool json = false;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("compare", "Run planner variants side by side on the same problems");
  cmd->add_option("CONFIG", options->config,
                  "comparison config (base, variants, problems, measures; docs/comparison.md) or a "
                  "pipeline config compared under --variant flags")
      ->required();
  cmd->add_option(
         "--variant", options->variants,
         "a variant NAME:KEY=VALUE[,KEY=VALUE...] (pipeline config overrides), repeatable; "
         "added after the config's own")
      ->type_name("SPEC");
  cmd->add_option("--set", options->overrides,
                  "override a key of CONFIG: KEY.PATH=VALUE (VALUE is YAML), repeatable")
      ->type_name("K=V");
  cmd->add_option("--random-planar", options->random_planar,
                  "add COUNT generated force-closure problems (seed SEED, default 1) made from the "
                  "base pipeline config, without the hand")
      ->type_name("COUNT[:SEED]");
  cmd->add_option("--threads", options->threads, "worker threads (default: every core)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--statistics", options->statistics,
                  "what medians and ranges are over: common (the problems every variant has a "
                  "value for; the default) or per_variant (each variant's own)")
      ->check(CLI::IsMember({"common", "per_variant"}));
  cmd->add_option("--output", options->output,
                  "results folder (default results/compare-<config>-<UTC time>/)")
      ->type_name("DIR");
  cmd->add_flag("--json", options->json, "print summary.json instead of the table");
  cmd->add_flag("--quiet", options->quiet, "no progress bar on stderr");
  cmd->footer(
      "Values do not depend on --threads (times do). Ctrl-C finishes the cells in flight, writes "
      "the finished ones and exits 130.");
  cmd->callback([options, &exit_code] {
    exit_code = run_guarded([&] {
      // A pipeline config has stages:; a comparison config has none.
      const Config probe = Config::load_file(options->config);
      const bool pipeline_config = probe.root()["stages"].IsDefined();
      const Config config = Config::load_file(options->config, options->overrides);
      const PluginLoader loader(comparison_loader_options(config));
      ComparisonSpec spec = pipeline_config ? comparison_from_pipeline(config, loader)
                                            : load_comparison(config, loader);
      if (pipeline_config && !options->overrides.empty()) {
        // The overrides are part of the base config every variant starts from.
        for (ComparisonProblem& p : spec.problems) p.overrides = options->overrides;
      }
      for (const std::string& flag : options->variants)
        spec.variants.push_back(parse_variant_flag(flag));
      if (!options->random_planar.empty()) {
        const auto [count, seed] = random_flag(options->random_planar);
        const ComparisonProblem first = spec.problems.front();
        for (ComparisonProblem& p :
             random_planar_problems(first.config, first.overrides, count, seed, false)) {
          spec.problems.push_back(std::move(p));
        }
      }
      if (!options->statistics.empty()) spec.statistics = options->statistics;
      validate_comparison(spec, loader);
      for (std::size_t v = 0; v < spec.variants.size(); ++v) {
        for (const DroppedWith& d : dropped_with(spec, v)) {
          std::fputs(("compare: " + dropped_with_text(spec.variants[v].name, d) + "\n").c_str(),
                     stderr);
        }
      }
      const std::filesystem::path dir = results_dir(options->output, "compare", spec.name, true);
      check_results_dir(dir);  // before the work, not after it
      ProgressBar bar(spec.variants.size(), !options->quiet);
      ComparisonResult result;
      {
        SigintScope sigint;
        ComparisonOptions run;
        run.threads = options->threads;
        run.stop = sigint.flag();
        run.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
        result = run_comparison(spec, loader, run);
      }
      if (result.interrupted) bar.finish();
      const auto files = write_comparison(result, dir);
      const std::string text = options->json ? comparison_json(result) : comparison_table(result);
      std::fwrite(text.data(), 1, text.size(), stdout);
      if (!options->json) {
        std::fputs(fmt::format("results: {}/ ({} files; plots: scripts/plot compare {})\n",
                               dir.string(), files.size(), dir.string())
                       .c_str(),
                   stdout);
      }
      return result.interrupted ? kInterrupted : kOk;
    });
  });
}

}  // namespace graspkit::cli
