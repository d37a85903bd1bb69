// The config loader with --set overrides, then the parameter binding of every section the way
// problem_from_config binds them. Input: the YAML text; lines after a line "%%set" are --set
// arguments (KEY=VALUE), one per line.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/host/param_binding.hpp"

namespace {

using graspkit::ParamDecl;
using graspkit::ParamType;

constexpr ParamDecl kDecls[] = {
    {.name = "radius", .type = ParamType::kDouble, .default_yaml = "0.012", .min = 1e-4, .max = 1},
    {.name = "stiffness", .type = ParamType::kDouble, .default_yaml = "4.2e5", .min = 1e-9},
    {.name = "count", .type = ParamType::kInt, .default_yaml = "1", .min = 0, .max = 100},
    {.name = "flag", .type = ParamType::kBool, .default_yaml = "false"},
    {.name = "mode", .type = ParamType::kString, .default_yaml = "a", .choices = "a|b"},
    {.name = "xyz", .type = ParamType::kVector, .default_yaml = "[0, 0, 0]"},
    {.name = "polygon", .type = ParamType::kMatrix, .default_yaml = "[]"},
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (const auto at = text.find("\n%%set\n"); at != std::string::npos) {
    std::string rest = text.substr(at + 7);
    text.resize(at + 1);
    for (std::size_t start = 0; start < rest.size();) {
      const std::size_t end = rest.find('\n', start);
      overrides.push_back(rest.substr(start, end == std::string::npos ? end : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  try {
    const graspkit::Config config =
        graspkit::Config::load_string(text, "fuzz.yaml", "/", overrides);
    const auto infos = graspkit::param_infos(kDecls);
    for (auto it = config.root().begin(); it != config.root().end(); ++it) {
      try {
        graspkit::bind_params(infos, it->second, config, it->first.Scalar());
      } catch (const graspkit::ConfigError&) {
      }
    }
  } catch (const graspkit::ConfigError&) {
  }
  return 0;
}
