#pragma once
// A plugin instance with its declared defaults, for tests and benchmarks that build a stage by
// hand instead of from a config: the loader opens the class, every declared parameter is bound
// to its default (parse_default, as bind_params does for a key missing from `with:`; a required
// parameter without a default throws std::invalid_argument), then `overrides` are set on top,
// unchecked (tests may go past a declared range on purpose).
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"

namespace graspkit::test {

using ParamOverrides = std::map<std::string, ParamValue>;

inline Params default_params(const PluginLoader& loader, std::string_view name,
                             const ParamOverrides& overrides = {}) {
  Params params;
  for (const ParamInfo& p : loader.load_class(name).params) params.set(p.name, parse_default(p));
  for (const auto& [key, value] : overrides) params.set(key, value);
  return params;
}

template <class Interface>
std::shared_ptr<Interface> make_plugin(const PluginLoader& loader, std::string_view name,
                                       const ParamOverrides& overrides = {}) {
  return loader.create<Interface>(name, default_params(loader, name, overrides));
}

}  // namespace graspkit::test
