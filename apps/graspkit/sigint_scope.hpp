#pragma once
// Stop signals for long commands (run, compare): the handler only records the signal in flags
// that the work polls, so the command stops at a safe point and still writes what it has.
// `run` takes SIGINT, SIGTERM, SIGHUP and SIGQUIT this way (a killed run leaves its record and
// exits 128 + the signal); `compare` takes SIGINT.
#include <signal.h>

#include <atomic>
#include <initializer_list>
#include <string>
#include <vector>

namespace graspkit::cli {

inline std::atomic<bool> g_stop_requested{false};
inline std::atomic<int> g_stop_signal{0};  // the first stop signal received, 0 for none
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" inline void on_stop_signal(int sig) {
  int none = 0;
  g_stop_signal.compare_exchange_strong(none, sig);
  g_stop_requested.store(true);
}

// Installs the handler for `signals` and restores the previous dispositions on every way out.
class StopSignalScope {
 public:
  explicit StopSignalScope(std::initializer_list<int> signals = {SIGINT}) {
    g_stop_requested.store(false);
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    for (int sig : signals) {
      Saved saved{sig, {}};
      if (sigaction(sig, &sa, &saved.previous) == 0) saved_.push_back(saved);
    }
  }
  ~StopSignalScope() {
    for (const Saved& s : saved_) sigaction(s.sig, &s.previous, nullptr);
  }
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;
  const std::atomic<bool>* flag() const { return &g_stop_requested; }
  const std::atomic<int>* signal() const { return &g_stop_signal; }

 private:
  struct Saved {
    int sig;
    struct sigaction previous;
  };
  std::vector<Saved> saved_;
};

using SigintScope = StopSignalScope;  // compare: SIGINT only (the default)

// 128 + the signal: the shell's convention for "ended by this signal" (130 for SIGINT).
inline int exit_code_for_signal(int sig) { return 128 + sig; }

}  // namespace graspkit::cli
