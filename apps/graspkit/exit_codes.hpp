#pragma once
// Exit codes of the graspkit command (docs/cli.md). An infeasible grasp is a result: exit 0.
#include <functional>

namespace graspkit::cli {

enum ExitCode : int {
  kOk = 0,
  kUsageOrConfigError = 1,
  kPluginError = 2,
  kRuntimeError = 3,
  kInterrupted = 130,  // Ctrl-C during `run` or `compare`: stopped cleanly, what is done is written
};

// Runs `body`, turning every exception into one line on stderr and the matching exit code.
int run_guarded(const std::function<int()>& body);

}  // namespace graspkit::cli
