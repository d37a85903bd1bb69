// Sixteen threads creating the same plugin at once: every creation succeeds and the library is
// opened once.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "fixture_plugins.hpp"
#include "graspkit/host/plugin_loader.hpp"

namespace graspkit {
namespace {

TEST(LoaderThreads, SixteenThreadsLoadTheSamePluginOnce) {
  test::TempDir dir;
  test::stage_plugin(dir, "good");
  LoaderOptions options;
  options.config_paths = {dir.path()};
  options.use_environment = false;
  options.use_default_paths = false;
  const PluginLoader loader(options);
  const std::size_t before = PluginLoader::loaded_library_count();

  constexpr int kThreads = 16;
  std::atomic<int> ready{0};
  std::vector<double> results(kThreads, -1.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();  // start together
      Params p;
      p.set("gain", 0.5 * i);
      auto forces = loader.create<ForceDistributor>("echo_forces", p);
      ContactSet set;
      set.contacts.resize(1);
      results[i] = forces->distribute({}, set).normal_n.at(0);
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) EXPECT_EQ(results[i], 0.5 * i) << "thread " << i;
  EXPECT_EQ(PluginLoader::loaded_library_count(), before + 1);
}

}  // namespace
}  // namespace graspkit
