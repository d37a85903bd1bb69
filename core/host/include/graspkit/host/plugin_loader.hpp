#pragma once
// Finds plugin classes by name through manifests, opens their libraries on first use and
// creates instances.
//
// Search order (first match wins; a later class of the same name is reported as shadowed):
//   1. GRASPKIT_PLUGIN_PATH (colon-separated), unless disabled in LoaderOptions
//   2. the config's `plugin_paths`
//   3. <folder of libgraspkit>/graspkit/plugins: the build tree's plugin folder when run from
//      the build tree, the install prefix's when installed (the two trees have the same shape)
//   4. the configured install prefix's plugin folder
//
// Libraries are opened with RTLD_NOW | RTLD_LOCAL and never closed: code of a plugin may still
// be referenced by an instance, a vtable or an exception object, and dlclose has no way to know.
// Every instance also holds a reference to its library's record. The checks on opening: the ABI
// number, the build tag, the manifest against the table, and on creating: the interface name
// and version (same major, plugin minor <= host minor).
//
// A PluginLoader is immutable after construction (the manifest scan), so its methods may be
// called from any number of threads at once; opening a library is serialised process-wide.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspkit/host/manifest.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

struct LoaderOptions {
  std::vector<std::filesystem::path> config_paths;  // from the config's `plugin_paths`
  bool use_environment = true;                      // read GRASPKIT_PLUGIN_PATH
  bool use_default_paths = true;                    // build tree and install prefix
};

struct ClassListing {
  ClassInfo info;
  std::filesystem::path manifest_path;
  std::filesystem::path library_path;
};

class PluginLoader {
 public:
  explicit PluginLoader(LoaderOptions options = {});

  const std::vector<std::filesystem::path>& search_dirs() const { return search_dirs_; }
  // Every class found, in search order, without loading any library.
  const std::vector<ClassListing>& list() const { return classes_; }
  // Shadowed duplicates and skipped manifests, one line each (also logged as warnings).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // The listing for `name`; throws PluginError(kNotFound) with close names.
  const ClassListing& find(std::string_view name) const;

  // Opens the class's library (once per process) and returns the class as the library itself
  // declares it. Throws PluginError.
  ClassInfo load_class(std::string_view name) const;

  // Creates an instance. `params` should come from bind_params() so they match the declarations.
  template <class Interface>
  std::shared_ptr<Interface> create(std::string_view name, const Params& params) const {
    void (*before_destroy)(void*) = nullptr;
    if constexpr (std::is_same_v<Interface, Actuator>) {
      before_destroy = [](void* object) { static_cast<Actuator*>(object)->finalize(); };
    }
    std::shared_ptr<void> object =
        create_raw(name, Interface::kInterfaceName, Interface::kVersionMajor,
                   Interface::kVersionMinor, params, before_destroy);
    return std::shared_ptr<Interface>(object, static_cast<Interface*>(object.get()));
  }

  // The host's build tag, as the plugins' tags are compared with it.
  static const char* host_build_tag();
  // Libraries opened so far in this process (for tests and diagnostics).
  static std::size_t loaded_library_count();

 private:
  std::shared_ptr<void> create_raw(std::string_view name, const char* interface_name,
                                   unsigned major, unsigned minor, const Params& params,
                                   void (*before_destroy)(void*)) const;
  std::string searched_text() const;

  std::vector<std::filesystem::path> search_dirs_;
  std::vector<ClassListing> classes_;
  std::vector<std::string> warnings_;
  std::vector<std::string> skipped_manifests_;
};

// Writes `<library stem>.plugin.yaml` content for a library file: opens it and reads its
// table (used by the build to generate manifests). Throws PluginError.
std::string manifest_for_library(const std::filesystem::path& library);

}  // namespace graspkit
