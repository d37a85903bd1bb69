#include "graspkit/host/plugin_loader.hpp"

#include <dlfcn.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "graspkit/host/plugin_error.hpp"
#include "graspkit/util/did_you_mean.hpp"
#include "library_registry.hpp"

namespace graspkit {
namespace fs = std::filesystem;
using Kind = PluginError::Kind;

namespace {

// The folder plugins sit in relative to libgraspkit_core: the build tree mirrors the install
// tree (lib/ and lib/graspkit/plugins/), so one rule finds both and the install is relocatable.
fs::path plugins_beside_core_library() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&plugins_beside_core_library), &info) == 0 ||
      !info.dli_fname) {
    return {};
  }
  std::error_code ec;
  const fs::path library = fs::canonical(info.dli_fname, ec);
  if (ec) return {};
  return library.parent_path() / "graspkit" / "plugins";
}

void add_unique(std::vector<fs::path>& dirs, const fs::path& dir) {
  if (dir.empty()) return;
  const fs::path normal = fs::absolute(dir).lexically_normal();
  if (std::find(dirs.begin(), dirs.end(), normal) == dirs.end()) dirs.push_back(normal);
}

std::vector<fs::path> manifests_in(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = kManifestSuffix;
    if (name.size() > suffix.size() && name.ends_with(suffix)) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

PluginLoader::PluginLoader(LoaderOptions options) {
  if (options.use_environment) {
    if (const char* env = std::getenv("GRASPKIT_PLUGIN_PATH"); env && *env) {
      std::stringstream paths(env);
      std::string dir;
      while (std::getline(paths, dir, ':')) add_unique(search_dirs_, dir);
    }
  }
  for (const fs::path& dir : options.config_paths) add_unique(search_dirs_, dir);
  if (options.use_default_paths) {
    // The build tree or the install prefix, whichever libgraspkit was loaded from; then the
    // configured install prefix, for a library that was copied elsewhere.
    add_unique(search_dirs_, plugins_beside_core_library());
    add_unique(search_dirs_, GRASPKIT_INSTALL_PLUGIN_DIR);
  }

  for (const fs::path& dir : search_dirs_) {
    for (const fs::path& manifest_path : manifests_in(dir)) {
      Manifest manifest;
      try {
        manifest = read_manifest(manifest_path);
      } catch (const PluginError& e) {
        skipped_manifests_.push_back(e.what());
        warnings_.push_back(std::string("skipped: ") + e.what());
        continue;
      }
      for (ClassInfo& info : manifest.classes) {
        auto existing = std::find_if(classes_.begin(), classes_.end(), [&](const ClassListing& c) {
          return c.info.name == info.name;
        });
        if (existing != classes_.end()) {
          warnings_.push_back("plugin '" + info.name + "' in " + manifest_path.string() +
                              " is shadowed by the one in " + existing->manifest_path.string());
          continue;
        }
        classes_.push_back({std::move(info), manifest_path, manifest.library_path});
      }
    }
  }
  for (const std::string& warning : warnings_) spdlog::warn("{}", warning);
}

std::string PluginLoader::searched_text() const {
  std::string text = "searched:";
  if (search_dirs_.empty()) text += " (no directories)";
  for (const fs::path& dir : search_dirs_) text += " " + dir.string();
  for (const std::string& skipped : skipped_manifests_) text += "; skipped " + skipped;
  return text;
}

const ClassListing& PluginLoader::find(std::string_view name) const {
  auto it = std::find_if(classes_.begin(), classes_.end(),
                         [&](const ClassListing& c) { return c.info.name == name; });
  if (it != classes_.end()) return *it;
  std::vector<std::string> names;
  for (const ClassListing& c : classes_) names.push_back(c.info.name);
  throw PluginError(Kind::kNotFound, "no plugin named '" + std::string(name) + "'" +
                                         did_you_mean(name, names) + "; " + searched_text() +
                                         " (add a folder with GRASPKIT_PLUGIN_PATH or the "
                                         "config's plugin_paths)");
}

namespace {

struct OpenedClass {
  std::shared_ptr<const detail::LoadedLibrary> library;
  const ClassRow* row = nullptr;
  std::size_t index = 0;  // of row in the table
};

OpenedClass open_class(const ClassListing& listing) {
  const std::string what = "plugin '" + listing.info.name + "'";
  OpenedClass opened;
  opened.library = detail::open_library(listing.library_path, what);
  // Re-read the manifest: the check is between the file as it is now and the code.
  const Manifest manifest = read_manifest(listing.manifest_path);
  if (std::string diff = manifest_disagreement(manifest, *opened.library->table); !diff.empty()) {
    throw PluginError(Kind::kManifestMismatch,
                      what + ": manifest " + listing.manifest_path.string() +
                          " does not match library " + opened.library->path.string() + ": " + diff +
                          " (regenerate it with `graspkit plugins manifest`)");
  }
  const PluginTable& table = *opened.library->table;
  for (std::size_t i = 0; i < table.class_count; ++i) {
    if (listing.info.name == table.classes[i].name) {
      opened.row = &table.classes[i];
      opened.index = i;
    }
  }
  return opened;  // row is non-null: the manifest agrees with the table and lists the class
}

}  // namespace

ClassInfo PluginLoader::load_class(std::string_view name) const {
  const OpenedClass opened = open_class(find(name));
  return ClassInfo::from_table(*opened.library->table, opened.index);
}

std::shared_ptr<void> PluginLoader::create_raw(std::string_view name, const char* interface_name,
                                               unsigned major, unsigned minor, const Params& params,
                                               void (*before_destroy)(void*)) const {
  const ClassListing& listing = find(name);
  const std::string what =
      "plugin '" + listing.info.name + "' (" + listing.library_path.string() + ")";
  OpenedClass opened = open_class(listing);
  const ClassRow& row = *opened.row;
  if (std::string_view(row.interface_name) != interface_name) {
    throw PluginError(Kind::kInterfaceMismatch, what + " implements " + row.interface_name +
                                                    ", but this stage needs " + interface_name);
  }
  if (row.version_major != major || row.version_minor > minor) {
    throw PluginError(Kind::kInterfaceMismatch,
                      what + " implements " + interface_name + " " +
                          std::to_string(row.version_major) + "." +
                          std::to_string(row.version_minor) + ", this graspkit provides " +
                          std::to_string(major) + "." + std::to_string(minor) +
                          " (needs the same major version and a minor version no newer)");
  }
  void* object = nullptr;
  try {
    object = row.create(params);
  } catch (const ParamError&) {
    throw;  // a configuration problem: the caller points at the key
  } catch (const std::exception& e) {
    throw PluginError(Kind::kFactoryThrew, what + ": constructor threw: " + e.what());
  } catch (...) {
    throw PluginError(Kind::kFactoryThrew, what + ": constructor threw a non-standard exception");
  }
  if (!object) throw PluginError(Kind::kFactoryThrew, what + ": factory returned null");
  auto library = opened.library;
  auto destroy = row.destroy;
  return std::shared_ptr<void>(object, [library, destroy, before_destroy](void* p) {
    if (before_destroy) before_destroy(p);
    destroy(p);
  });
}

const char* PluginLoader::host_build_tag() { return GRASPKIT_BUILD_TAG_COMPUTED; }

std::size_t PluginLoader::loaded_library_count() { return detail::loaded_library_count(); }

std::string manifest_for_library(const fs::path& library) {
  const auto opened = detail::open_library(fs::absolute(library), "library");
  return manifest_text(*opened->table, library.filename().string());
}

}  // namespace graspkit
