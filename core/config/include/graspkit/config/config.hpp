#pragma once
// Pipeline configuration: one YAML file, plus `--set key.path=VALUE` overrides (VALUE is parsed
// as YAML). Every error is a ConfigError whose message starts with the place it comes from:
// "configs/x.yaml:12:5: stages.forces.with.maximize_psi: ..." or
// "--set stages.forces.with.maximize_psi=maybe: ...".
//
// On top of what yaml-cpp checks, loading rejects duplicate keys (yaml-cpp keeps the first one
// silently), non-string keys, a second document, self-referential aliases and aliases that
// expand too far, an empty `--set` value, and a config file that is not a regular file or is
// larger than kMaxConfigBytes.
#include <yaml-cpp/yaml.h>

#include <cstdint>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace graspkit {

// The largest config file read (16 MiB): real configs are a few kB; this bounds the time and
// memory a mistaken path (a log, a mesh, /dev/zero) can cost.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{16} << 20;

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  static Config load_file(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});
  // For tests and embedded configs; `name` is used in messages, paths resolve against base_dir.
  static Config load_string(const std::string& yaml, const std::string& name,
                            const std::filesystem::path& base_dir,
                            const std::vector<std::string>& overrides = {});

  const YAML::Node& root() const { return root_; }
  const std::string& name() const { return name_; }

  // A path written in the config, made absolute relative to the config file's folder.
  std::filesystem::path resolve_path(const std::string& written) const;

  // "file:line:col" for a node, or "--set k=v" when the node came from an override.
  std::string where(const YAML::Node& node, std::string_view key_path) const;
  [[noreturn]] void fail(const YAML::Node& node, std::string_view key_path,
                         const std::string& message) const;

 private:
  Config() = default;
  void apply_override(const std::string& assignment);

  YAML::Node root_;
  std::string name_;
  std::filesystem::path base_dir_;
  std::map<std::string, std::string, std::less<>> overrides_;  // key path -> original text
};

}  // namespace graspkit
