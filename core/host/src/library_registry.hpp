#pragma once
// Process-wide record of opened plugin libraries. Internal to the loader.
#include <filesystem>
#include <memory>

#include "graspkit/host/manifest.hpp"
#include "graspkit/plugin.hpp"

namespace graspkit::detail {

struct LoadedLibrary {
  std::filesystem::path path;
  void* handle = nullptr;
  const PluginTable* table = nullptr;
};

// Opens `library` (once per canonical path; later calls return the same record), checks the
// entry point, ABI and build tag; throws PluginError naming `what` (e.g. "plugin 'x'").
std::shared_ptr<const LoadedLibrary> open_library(const std::filesystem::path& library,
                                                  const std::string& what);

std::size_t loaded_library_count();

// dlerror() text with every mangled C++ name demangled in place.
std::string demangle_all(const std::string& text);

}  // namespace graspkit::detail
