// The plugin manifest parser (what `graspkit plugins list` reads from every *.plugin.yaml).
#include <cstddef>
#include <cstdint>
#include <string>

#include "graspkit/host/manifest.hpp"
#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const graspkit::Manifest m = graspkit::parse_manifest(text, "/fuzz/x.plugin.yaml");
    // What `plugins show` does next with the declarations: parse every default.
    for (const auto& c : m.classes) {
      for (const auto& p : c.params) {
        try {
          if (p.default_yaml) (void)graspkit::parse_default(p);
        } catch (const std::invalid_argument&) {
        }
      }
    }
  } catch (const graspkit::PluginError&) {
  }
  return 0;
}
