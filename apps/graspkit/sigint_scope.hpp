#pragma once
// Ctrl-C for long commands (run, compare): the handler only sets a flag that the work polls, so
// the command stops at a safe point and still writes what it has.
#include <atomic>
#include <csignal>

namespace graspkit::cli {

inline std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" inline void on_sigint(int) { g_stop_requested.store(true); }

// Installs the handler and restores the previous one on every way out.
class SigintScope {
 public:
  SigintScope() : previous_(std::signal(SIGINT, on_sigint)) { g_stop_requested.store(false); }
  ~SigintScope() { std::signal(SIGINT, previous_); }
  SigintScope(const SigintScope&) = delete;
  SigintScope& operator=(const SigintScope&) = delete;
  const std::atomic<bool>* flag() const { return &g_stop_requested; }

 private:
  void (*previous_)(int);
};

}  // namespace graspkit::cli
