#pragma once
// Every call into a plugin is guarded: an exception becomes a PluginError naming the plugin and
// its stage, so a user sees which plugin failed, not only what went wrong inside it.
#include <exception>
#include <string>

#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/host/plugin_error.hpp"

namespace graspkit {

template <class F>
auto guarded(const StageInfo& stage, F&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    throw PluginError(PluginError::Kind::kPluginThrew, "plugin '" + stage.plugin + "' (stage " +
                                                           stage.stage + ") threw: " + e.what());
  } catch (...) {
    throw PluginError(
        PluginError::Kind::kPluginThrew,
        "plugin '" + stage.plugin + "' (stage " + stage.stage + ") threw a non-standard exception");
  }
}

}  // namespace graspkit
