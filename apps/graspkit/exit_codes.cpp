#include "exit_codes.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "graspkit/config/config.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/params.hpp"

namespace graspkit::cli {

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const CLI::Error& e) {  // a check that needs several options together
    fmt::print(stderr, "graspkit: usage error: {}\n", e.what());
    return kUsageOrConfigError;
  } catch (const ConfigError& e) {
    fmt::print(stderr, "graspkit: config error: {}\n", e.what());
    return kUsageOrConfigError;
  } catch (const PluginError& e) {
    fmt::print(stderr, "graspkit: plugin error ({}): {}\n", to_string(e.kind()), e.what());
    return kPluginError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "graspkit: error: {}\n", e.what());
    return kRuntimeError;
  }
}

}  // namespace graspkit::cli
