#include "graspkit/config/yaml_structure.hpp"

#include "graspkit/kinematics/bounded_yaml.hpp"

#include "graspkit/config/config.hpp"

namespace graspkit {

void check_yaml_structure(const std::string& text, const std::string& name) {
  try {
    check_yaml_limits(text, name);
  } catch (const InputLimitError& e) {
    throw ConfigError(e.what());
  }
}

std::string read_yaml_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           std::string_view kind) {
  try {
    return read_bounded_file(file, max_bytes, kind);
  } catch (const InputLimitError& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace graspkit
