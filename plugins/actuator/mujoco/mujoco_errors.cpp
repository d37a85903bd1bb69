#include "mujoco_errors.hpp"

#include <array>
#include <mutex>

namespace graspkit::mujoco_sim {
namespace {

thread_local std::string last_warning;

[[noreturn]] void throw_error(const char* message) {
  throw MujocoError(std::string("MuJoCo: ") + (message ? message : "unknown error"));
}

void keep_warning(const char* message) { last_warning = message ? message : ""; }

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = keep_warning;
  });
}

void check_mujoco_warnings(const mjData& data, double time_s) {
  struct Named {
    int index;
    const char* what;
  };
  static constexpr std::array<Named, 5> kFatal = {{
      {mjWARN_CONTACTFULL, "too many contacts (nconmax)"},
      {mjWARN_CNSTRFULL, "too many constraints (njmax)"},
      {mjWARN_BADQPOS, "a bad number in qpos"},
      {mjWARN_BADQVEL, "a bad number in qvel"},
      {mjWARN_BADQACC, "a bad number in qacc: the simulation is unstable, use a smaller step"},
  }};
  for (const Named& w : kFatal) {
    if (data.warning[w.index].number > 0) {
      throw MujocoError("MuJoCo at t = " + std::to_string(time_s) + " s: " + w.what +
                        (last_warning.empty() ? "" : " (" + last_warning + ")"));
    }
  }
}

}  // namespace graspkit::mujoco_sim
