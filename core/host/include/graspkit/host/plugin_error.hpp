#pragma once
// The one error type of the plugin loader. Its message is complete on its own (plugin, library,
// directories searched, the dynamic linker's text, close names), so the CLI prints what() as is.
#include <stdexcept>
#include <string>

namespace graspkit {

class PluginError : public std::runtime_error {
 public:
  enum class Kind {
    kNotFound,           // no manifest on the search path names the class
    kBadManifest,        // a manifest could not be read
    kLoadFailed,         // dlopen failed (missing file, unresolved symbol, ...)
    kNoEntryPoint,       // the library does not export graspkit_plugin_table
    kAbiMismatch,        // table layout version differs
    kBuildTagMismatch,   // compiler / standard library / build type differ
    kInterfaceMismatch,  // wrong interface, or incompatible interface version
    kManifestMismatch,   // the manifest and the library's table disagree
    kFactoryThrew,       // the plugin's constructor threw
    kPluginThrew,        // a stage call into the plugin threw
  };

  PluginError(Kind kind, const std::string& message);
  Kind kind() const noexcept { return kind_; }

 private:
  Kind kind_;
};

const char* to_string(PluginError::Kind kind);

}  // namespace graspkit
