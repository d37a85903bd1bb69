#include "graspkit/types.hpp"

namespace graspkit {

const char* to_string(StageStatus status) {
  switch (status) {
    case StageStatus::kOk: return "ok";
    case StageStatus::kInfeasible: return "infeasible";
    case StageStatus::kFailed: return "failed";
  }
  return "?";
}

}  // namespace graspkit
