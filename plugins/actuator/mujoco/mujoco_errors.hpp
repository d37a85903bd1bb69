#pragma once
// MuJoCo reports errors through process-wide hooks (mju_user_error, mju_user_warning) whose
// default waits for Enter and calls exit(1). install_mujoco_handlers() replaces them once per
// process: an error throws MujocoError on the thread that called into MuJoCo (the hooks keep no
// state, so instances on several threads do not see each other's errors), and a warning is kept
// in a thread-local buffer for check_mujoco_warnings() to turn into an error after a step.
// MuJoCo's C code is built with unwind tables (Debian's default on x86-64), so the exception
// passes through it; the mjData it was working on is not used again afterwards.
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace graspkit::mujoco_sim {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent and thread-safe.
void install_mujoco_handlers();

// Throws MujocoError naming the first warning MuJoCo counted in `data` (too many contacts or
// constraints, a NaN or huge value in qpos/qvel/qacc: MuJoCo then resets the state silently,
// which must not pass for a result), with the text of the last warning on this thread.
void check_mujoco_warnings(const mjData& data, double time_s);

}  // namespace graspkit::mujoco_sim
