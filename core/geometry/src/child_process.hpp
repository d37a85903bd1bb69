#pragma once
// Runs a piece of work in a forked child and takes back the bytes it returns, so that a library
// that corrupts its heap, crashes or hangs on hostile input (libassimp, tests/fuzz/unfixed/) can
// do no worse than fail this call.
#include <cstddef>
#include <functional>
#include <string>

namespace graspkit::geometry {

struct ChildResult {
  bool ok = false;
  std::string bytes;    // what `work` returned, when ok
  std::string problem;  // why not: "crashed (signal 11, Segmentation fault)", "did not finish..."
};

// Forks; the child runs `work` (SIGINT, SIGTERM, SIGHUP and SIGQUIT back to their defaults, so
// a Ctrl-C ends it with the parent) and writes its result to a pipe, then _exit()s without
// running atexit handlers or flushing the parent's stdio buffers. The parent reads until the
// child closes the pipe, killing it with SIGKILL once `timeout_s` has passed. An exception in
// `work` comes back as a problem with its what(). Never throws; a failed fork or pipe is a
// problem too.
[[nodiscard]] ChildResult run_in_child(const std::function<std::string()>& work, double timeout_s);

// Children run_in_child has started in this process, and how many of them while the process had
// other threads: a fork there can leave the child waiting for ever on a lock another thread held
// (mesh.hpp, MeshReader).
struct ChildCounts {
  std::size_t started = 0;
  std::size_t while_multithreaded = 0;
};
[[nodiscard]] ChildCounts child_counts();

}  // namespace graspkit::geometry
