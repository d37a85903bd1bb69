#pragma once
// Where the fixture plugins are, and helpers to stage them in temporary search folders.
#include <filesystem>
#include <string>

#include "../../support/temp_dir.hpp"

namespace graspkit::test {

inline std::filesystem::path fixture_dir() { return GRASPKIT_FIXTURE_PLUGIN_DIR; }

// Copies graspkit_fixture_<stem>.so (and its manifest, if the build wrote one) into `dir`.
inline void stage_plugin(const TempDir& dir, const std::string& stem, bool with_manifest = true) {
  const std::string name = "graspkit_fixture_" + stem;
  std::filesystem::copy_file(fixture_dir() / (name + ".so"), dir / (name + ".so"),
                             std::filesystem::copy_options::overwrite_existing);
  if (with_manifest) {
    std::filesystem::copy_file(fixture_dir() / (name + ".plugin.yaml"), dir / (name + ".plugin.yaml"),
                               std::filesystem::copy_options::overwrite_existing);
  }
}

// A hand-written one-class manifest for a broken fixture whose table cannot be read.
inline void write_manifest(const TempDir& dir, const std::string& stem, const std::string& class_name,
                           const std::string& interface_name = "graspkit.ContactSelector",
                           const std::string& library = "") {
  const std::string lib = library.empty() ? "graspkit_fixture_" + stem + ".so" : library;
  dir.write("graspkit_fixture_" + stem + ".plugin.yaml",
            "graspkit_manifest: 1\n"
            "library: " + lib + "\n"
            "abi: 1\n"
            "build_tag: \"hand-written\"\n"
            "classes:\n"
            "  - name: " + class_name + "\n"
            "    interface: " + interface_name + "\n"
            "    version_major: 1\n"
            "    version_minor: 0\n"
            "    description: \"hand-written manifest\"\n");
}

}  // namespace graspkit::test
