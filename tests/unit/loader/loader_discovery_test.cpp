// Finding plugins through manifests: search order, shadowing, malformed manifests, listing
// without loading, and suggestions for unknown names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include "fixture_plugins.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/host/plugin_loader.hpp"

namespace graspkit {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

LoaderOptions only(std::vector<std::filesystem::path> dirs) {
  LoaderOptions options;
  options.config_paths = std::move(dirs);
  options.use_environment = false;
  options.use_default_paths = false;
  return options;
}

const ClassListing* listed(const PluginLoader& loader, const std::string& name) {
  for (const ClassListing& c : loader.list()) {
    if (c.info.name == name) return &c;
  }
  return nullptr;
}

TEST(LoaderDiscovery, ListsEveryClassOfAManifestWithItsInterface) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only({dir.path()}));
  ASSERT_EQ(loader.list().size(), 6u);
  const ClassListing* echo = listed(loader, "echo_forces");
  ASSERT_NE(echo, nullptr);
  EXPECT_EQ(echo->info.interface_name, "graspkit.ForceDistributor");
  EXPECT_EQ(echo->info.description, "Equal normal forces (test fixture)");
  ASSERT_EQ(echo->info.params.size(), 5u);
  EXPECT_EQ(echo->info.params[0].name, "gain");
  EXPECT_EQ(echo->info.params[0].max, 10.0);
  EXPECT_EQ(echo->library_path, dir / "graspkit_fixture_good.so");
}

TEST(LoaderDiscovery, ListingLoadsNoCode) {
  // The manifest names a library that does not exist: listing still works, which proves it
  // never opens the library; creating then fails with the library's path.
  TempDir dir;
  test::write_manifest(dir, "ghost", "ghost_selector");
  const std::size_t libraries_before = PluginLoader::loaded_library_count();
  const PluginLoader loader(only({dir.path()}));
  ASSERT_NE(listed(loader, "ghost_selector"), nullptr);
  EXPECT_EQ(PluginLoader::loaded_library_count(), libraries_before);
  try {
    loader.create<ContactSelector>("ghost_selector", Params{});
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_EQ(e.kind(), PluginError::Kind::kLoadFailed);
    EXPECT_THAT(e.what(), HasSubstr("graspkit_fixture_ghost.so does not exist"));
  }
}

TEST(LoaderDiscovery, MalformedManifestIsSkippedWithAWarningWhileOthersLoad) {
  TempDir dir;
  dir.write("aaa_broken.plugin.yaml", "graspkit_manifest: 1\nlibrary: [unclosed\n");
  dir.write("bbb_wrong.plugin.yaml", "graspkit_manifest: 1\nlibrary: x.so\nabi: 1\n");
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only({dir.path()}));
  EXPECT_EQ(loader.list().size(), 6u);
  ASSERT_EQ(loader.warnings().size(), 2u);
  EXPECT_THAT(loader.warnings()[0], HasSubstr("aaa_broken.plugin.yaml:"));
  EXPECT_THAT(loader.warnings()[1], HasSubstr("bbb_wrong.plugin.yaml"));
  EXPECT_THAT(loader.warnings()[1], HasSubstr("has no 'build_tag'"));
  auto forces = loader.create<ForceDistributor>("echo_forces", [] {
    Params p;
    p.set("gain", 2.0);
    return p;
  }());
  EXPECT_EQ(forces->distribute({}, ContactSet{{Contact{}}, 0.0, {}, {}}).normal_n.at(0), 2.0);
}

// A folder (or a FIFO) named like a manifest made every command fail, even `plugins list`.
TEST(LoaderDiscovery, NonFileManifestIsSkippedWithAWarning) {
  TempDir dir;
  std::filesystem::create_directory(dir / "x.plugin.yaml");
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only({dir.path()}));
  EXPECT_EQ(loader.list().size(), 6u);
  ASSERT_EQ(loader.warnings().size(), 1u);
  EXPECT_THAT(loader.warnings()[0],
              HasSubstr("x.plugin.yaml: not a regular file, so not a manifest"));
}

TEST(LoaderDiscovery, SelfReferentialManifestIsSkippedNotACrash) {
  TempDir dir;
  dir.write("loop.plugin.yaml", "graspkit_manifest: 1\nclasses: &c [*c]\n");
  const PluginLoader loader(only({dir.path()}));
  ASSERT_EQ(loader.warnings().size(), 1u);
  EXPECT_THAT(loader.warnings()[0], HasSubstr("self-referential alias"));
}

TEST(LoaderDiscovery, FirstFolderWinsAndTheShadowedDuplicateIsAWarning) {
  TempDir first, second;
  test::stage_plugin(first, "good");
  test::stage_plugin(second, "good");
  const PluginLoader loader(only({first.path(), second.path()}));
  EXPECT_EQ(listed(loader, "echo_forces")->library_path, first / "graspkit_fixture_good.so");
  ASSERT_EQ(loader.warnings().size(), 6u);  // every class of the second copy
  EXPECT_THAT(loader.warnings()[0], HasSubstr("is shadowed by the one in " +
                                              (first / "graspkit_fixture_good.plugin.yaml").string()));
}

TEST(LoaderDiscovery, EnvironmentComesBeforeConfigPaths) {
  TempDir from_env, from_config;
  test::stage_plugin(from_env, "good");
  test::stage_plugin(from_config, "good");
  ASSERT_EQ(setenv("GRASPKIT_PLUGIN_PATH", ("/nonexistent:" + from_env.path().string()).c_str(), 1), 0);
  LoaderOptions options;
  options.config_paths = {from_config.path()};
  options.use_default_paths = false;
  const PluginLoader loader(options);
  unsetenv("GRASPKIT_PLUGIN_PATH");
  ASSERT_GE(loader.search_dirs().size(), 3u);
  EXPECT_EQ(loader.search_dirs()[0], "/nonexistent");
  EXPECT_EQ(loader.search_dirs()[1], from_env.path());
  EXPECT_EQ(loader.search_dirs()[2], from_config.path());
  EXPECT_EQ(listed(loader, "echo_forces")->library_path, from_env / "graspkit_fixture_good.so");
}

TEST(LoaderDiscovery, DefaultPathsIncludeTheBuildTreePluginFolder) {
  LoaderOptions options;
  options.use_environment = false;
  const PluginLoader loader(options);
  const std::filesystem::path build_plugins =
      std::filesystem::path(GRASPKIT_BINARY_DIR) / "lib" / "graspkit" / "plugins";
  EXPECT_NE(std::find(loader.search_dirs().begin(), loader.search_dirs().end(), build_plugins),
            loader.search_dirs().end());
  EXPECT_NE(listed(loader, "fixed"), nullptr);
}

TEST(LoaderDiscovery, UnknownNameSuggestsCloseNamesAndListsTheFolders) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only({dir.path()}));
  try {
    loader.find("echo_force");
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_EQ(e.kind(), PluginError::Kind::kNotFound);
    EXPECT_THAT(e.what(), HasSubstr("no plugin named 'echo_force' (did you mean 'echo_forces'?)"));
    EXPECT_THAT(e.what(), HasSubstr("searched: " + dir.path().string()));
  }
}

}  // namespace
}  // namespace graspkit
