#include "graspkit/host/plugin_error.hpp"

namespace graspkit {

PluginError::PluginError(Kind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind) {}

const char* to_string(PluginError::Kind kind) {
  using K = PluginError::Kind;
  switch (kind) {
    case K::kNotFound: return "not found";
    case K::kBadManifest: return "bad manifest";
    case K::kLoadFailed: return "load failed";
    case K::kNoEntryPoint: return "no entry point";
    case K::kAbiMismatch: return "ABI mismatch";
    case K::kBuildTagMismatch: return "build tag mismatch";
    case K::kInterfaceMismatch: return "interface mismatch";
    case K::kManifestMismatch: return "manifest mismatch";
    case K::kFactoryThrew: return "factory threw";
    case K::kPluginThrew: return "plugin threw";
  }
  return "?";
}

}  // namespace graspkit
