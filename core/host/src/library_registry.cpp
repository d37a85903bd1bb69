#include "library_registry.hpp"

#include <cxxabi.h>
#include <dlfcn.h>

#include <cctype>
#include <cstdlib>
#include <map>
#include <mutex>

#include "graspkit/host/plugin_error.hpp"
#include "plugin_table_check.hpp"

namespace graspkit::detail {
namespace fs = std::filesystem;
using Kind = PluginError::Kind;

namespace {

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Intentionally leaked: libraries are never closed, and their records must outlive any static
// destructor that might still release a plugin instance at exit.
std::map<fs::path, std::shared_ptr<const LoadedLibrary>>& registry() {
  static auto* libraries = new std::map<fs::path, std::shared_ptr<const LoadedLibrary>>();
  return *libraries;
}

}  // namespace

std::string demangle_all(const std::string& text) {
  // Itanium-mangled names start with "_Z" at a word boundary and run over identifier characters.
  auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '$';
  };
  std::string result;
  std::size_t i = 0;
  while (i < text.size()) {
    const bool starts = text.compare(i, 2, "_Z") == 0 && (i == 0 || !is_name_char(text[i - 1]));
    if (!starts) {
      result += text[i++];
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && is_name_char(text[end])) ++end;
    const std::string mangled = text.substr(i, end - i);
    int status = 0;
    char* plain = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
    result += (status == 0 && plain) ? std::string(plain) + " [" + mangled + "]" : mangled;
    std::free(plain);
    i = end;
  }
  return result;
}

std::shared_ptr<const LoadedLibrary> open_library(const fs::path& library,
                                                  const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(library, ec)) {
    throw PluginError(Kind::kLoadFailed, what + ": library " + library.string() +
                                             " does not exist (named by its manifest)");
  }
  const fs::path key = fs::canonical(library, ec);
  std::lock_guard lock(registry_mutex());
  auto& libraries = registry();
  if (auto it = libraries.find(key); it != libraries.end()) return it->second;

  dlerror();
  void* handle = dlopen(key.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    throw PluginError(Kind::kLoadFailed, what + ": cannot load " + key.string() + ": " +
                                             demangle_all(error ? error : "unknown error"));
  }
  dlerror();
  void* symbol = dlsym(handle, kEntryPointSymbol);
  if (!symbol) {
    throw PluginError(Kind::kNoEntryPoint, what + ": " + key.string() + " does not export '" +
                                               kEntryPointSymbol +
                                               "' (declare it with GRASPKIT_PLUGIN_LIBRARY)");
  }
  using Entry = const PluginTable* (*)();
  const PluginTable* table = reinterpret_cast<Entry>(symbol)();
  // The abi field is first in every version of the table, so it is safe to read before the
  // rest of the layout is known to match.
  // ABI 2 only appended to the table, so ABI 1 tables are read as they are (plugin.hpp).
  if (!table || table->abi < kPluginAbiOldest || table->abi > kPluginAbi) {
    throw PluginError(Kind::kAbiMismatch,
                      what + ": " + key.string() + " has plugin ABI " +
                          (table ? std::to_string(table->abi) : std::string("(null table)")) +
                          ", this graspkit reads ABI " + std::to_string(kPluginAbiOldest) + " to " +
                          std::to_string(kPluginAbi) +
                          "; rebuild the plugin against this graspkit");
  }
  const std::string host_tag = GRASPKIT_BUILD_TAG_COMPUTED;
  if (!table->build_tag || host_tag != table->build_tag) {
    throw PluginError(Kind::kBuildTagMismatch,
                      what + ": " + key.string() + " was built as '" +
                          (table->build_tag ? table->build_tag : "(none)") +
                          "' but this graspkit is '" + host_tag +
                          "'; rebuild the plugin with the same compiler, standard library and "
                          "build type");
  }
  if (std::string why = plugin_table_problem(*table); !why.empty()) {
    throw PluginError(Kind::kLoadFailed, what + ": " + key.string() +
                                             " has a malformed plugin table: " + why +
                                             " (declare it with GRASPKIT_PLUGIN_LIBRARY)");
  }
  auto record = std::make_shared<LoadedLibrary>();
  record->path = key;
  record->handle = handle;
  record->table = table;
  libraries.emplace(key, record);
  return record;
}

std::size_t loaded_library_count() {
  std::lock_guard lock(registry_mutex());
  return registry().size();
}

}  // namespace graspkit::detail
