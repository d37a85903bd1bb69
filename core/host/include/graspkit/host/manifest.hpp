#pragma once
// Plugin manifests: a YAML file beside each plugin library (`<stem>.plugin.yaml`) that describes
// its classes and parameters, so plugins can be listed and documented without loading code.
// Manifests are written by `graspkit plugins manifest LIB` from the library's own table.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graspkit/params.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit {

struct ParamInfo {
  std::string name;
  ParamType type = ParamType::kDouble;
  std::optional<std::string> default_yaml;  // empty optional: required
  std::string unit;
  double min = -kNoLimit;
  double max = kNoLimit;
  std::string choices;
  std::string doc;

  static ParamInfo from_decl(const ParamDecl& decl);
  bool operator==(const ParamInfo&) const = default;
};

// An IndexEvaluator's declared output (OutputDecl, graspkit/plugin.hpp), owned.
struct OutputInfo {
  std::string name;
  OutputKind kind = OutputKind::kScalar;
  std::string unit;
  std::string doc;
  bool primary = false;
  Better better = Better::kNone;

  static OutputInfo from_decl(const OutputDecl& decl);
  bool operator==(const OutputInfo&) const = default;
};

struct ClassInfo {
  std::string name;
  std::string interface_name;
  unsigned version_major = 0;
  unsigned version_minor = 0;
  std::string description;
  std::vector<ParamInfo> params;
  std::vector<OutputInfo> outputs;  // empty: the class declares none

  // A row alone has no outputs; from_table adds them (ABI >= 2 tables).
  static ClassInfo from_row(const ClassRow& row);
  static ClassInfo from_table(const PluginTable& table, std::size_t row);
  bool operator==(const ClassInfo&) const = default;
};

struct Manifest {
  std::filesystem::path path;          // the manifest file
  std::filesystem::path library_path;  // absolute, resolved against the manifest's folder
  std::uint32_t abi = 0;
  std::string build_tag;
  std::vector<ClassInfo> classes;
};

inline constexpr const char* kManifestSuffix = ".plugin.yaml";
inline constexpr int kManifestFormat = 1;

// Throws PluginError(kBadManifest) naming the file, line and key; also for a path that is not
// a regular file or is larger than kMaxManifestBytes.
Manifest read_manifest(const std::filesystem::path& path);
inline constexpr std::uintmax_t kMaxManifestBytes = std::uintmax_t{1} << 20;
// The same from text already read; `path` names it in messages and anchors the library path.
Manifest parse_manifest(const std::string& text, const std::filesystem::path& path);

// The manifest text for a loaded table; `library_file` is stored relative (file name only).
std::string manifest_text(const PluginTable& table, const std::string& library_file);

// An empty string if they agree, else a description of the first differences.
std::string manifest_disagreement(const Manifest& manifest, const PluginTable& table);

// The table's outputs of class `row`: null for ABI 1 tables and classes without outputs.
const ClassOutputs* table_outputs(const PluginTable& table, std::size_t row);

// The declared output `name` of `kind`, or null.
const OutputInfo* find_output(const std::vector<OutputInfo>& outputs, const std::string& name,
                              OutputKind kind);
// The unit of a declared output, "?" when it is not declared (never a guess).
std::string output_unit(const std::vector<OutputInfo>& outputs, const std::string& name,
                        OutputKind kind);
// The declared primary, or null.
const OutputInfo* primary_output(const std::vector<OutputInfo>& outputs);

const char* to_string(OutputKind kind);  // "scalar", "per_contact"
const char* to_string(Better better);    // "none", "larger", "smaller"
std::optional<OutputKind> output_kind_from_string(const std::string& text);
std::optional<Better> better_from_string(const std::string& text);

// Parses a ParamType name ("bool", "double", ...); nullopt if unknown.
std::optional<ParamType> param_type_from_string(const std::string& text);

}  // namespace graspkit
