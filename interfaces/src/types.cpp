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

const char* to_string(GraspModel model) {
  switch (model) {
    case GraspModel::kPlanar: return "planar";
    case GraspModel::kSpatial: return "spatial";
  }
  return "?";
}

const char* to_string(TorsionModel torsion) {
  switch (torsion) {
    case TorsionModel::kNone: return "none";
    case TorsionModel::kSoft: return "soft";
  }
  return "?";
}

}  // namespace graspkit
