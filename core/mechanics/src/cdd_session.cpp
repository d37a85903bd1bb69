// clang-format off
#include <cstdio>
#include <cdd/setoper.h>
#include <cdd/cdd.h>
// clang-format on

#include "cdd_session.hpp"

namespace graspkit::mechanics {
namespace {

std::mutex& cdd_mutex() {
  static std::once_flag once;
  std::call_once(once, [] { dd_set_global_constants(); });
  static std::mutex m;
  return m;
}

}  // namespace

CddSession::CddSession() : lock_(cdd_mutex()) {}

}  // namespace graspkit::mechanics
