// Exits with plugin instances still alive: one in a static, one leaked on purpose through
// std::exit. Under the asan preset this must exit cleanly (no use-after-unload, no crash in
// static destructors), which is why libraries are never closed.
#include <cstdlib>
#include <iostream>

#include "graspkit/host/plugin_loader.hpp"

namespace {
std::shared_ptr<graspkit::ForceDistributor> kept_until_exit;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: exit_with_live_plugin FIXTURE_DIR\n";
    return 2;
  }
  graspkit::LoaderOptions options;
  options.config_paths = {argv[1]};
  options.use_environment = false;
  options.use_default_paths = false;
  graspkit::PluginLoader loader(options);
  graspkit::Params params;
  params.set("gain", 1.0);
  kept_until_exit = loader.create<graspkit::ForceDistributor>("echo_forces", params);
  std::cout << "live instance: " << (kept_until_exit ? "yes" : "no") << "\n";
  std::exit(0);  // static destructors run after main's locals are abandoned
}
