// Opening libraries and creating instances: the happy path and every way a plugin is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixture_plugins.hpp"
#include "graspkit/host/plugin_error.hpp"
#include "graspkit/host/plugin_loader.hpp"

namespace graspkit {
namespace {

using test::TempDir;
using ::testing::HasSubstr;
using Kind = PluginError::Kind;

LoaderOptions only(const TempDir& dir) {
  LoaderOptions options;
  options.config_paths = {dir.path()};
  options.use_environment = false;
  options.use_default_paths = false;
  return options;
}

Params echo_params(double gain) {
  Params p;
  p.set("gain", gain);
  return p;
}

// Runs `call`, expects a PluginError of `kind`, and returns its message.
template <class F>
std::string error_of(Kind kind, F&& call) {
  try {
    call();
  } catch (const PluginError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a PluginError of kind " << to_string(kind);
  return "";
}

TEST(LoaderLoad, CreatesUsesAndDestroysAnInstance) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only(dir));
  std::shared_ptr<ForceDistributor> forces =
      loader.create<ForceDistributor>("echo_forces", echo_params(3.5));
  ContactSet set;
  set.contacts.resize(3);
  const ForcePlan plan = forces->distribute({}, set);
  ASSERT_EQ(plan.normal_n.size(), 3u);
  EXPECT_EQ(plan.normal_n[2], 3.5);
  EXPECT_EQ(plan.method_used, "echo");
  EXPECT_EQ(forces.use_count(), 1);
  forces.reset();  // runs the library's destroy function; ASan checks the pairing
}

TEST(LoaderLoad, InstanceOutlivesTheLoader) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  std::shared_ptr<ForceDistributor> forces;
  {
    const PluginLoader loader(only(dir));
    forces = loader.create<ForceDistributor>("echo_forces", echo_params(1.25));
  }
  ContactSet set;
  set.contacts.resize(1);
  EXPECT_EQ(forces->distribute({}, set).normal_n.at(0), 1.25);
}

TEST(LoaderLoad, ActuatorHandleFinalizesBeforeDestroying) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only(dir));
  auto actuator = loader.create<Actuator>("counted_actuator", Params{});
  actuator->configure(ActuatorSetup{});
  actuator->activate();
  EXPECT_EQ(actuator->state(), Actuator::State::kActive);
  EXPECT_THROW(actuator->configure(ActuatorSetup{}), std::logic_error);  // lifecycle enforced
  actuator.reset();  // finalize() then destroy: no crash, no leak under ASan
}

TEST(LoaderLoad, FactoryThatThrowsIsReportedWithThePluginName) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only(dir));
  const std::string message = error_of(
      Kind::kFactoryThrew, [&] { loader.create<ContactSelector>("throwing_factory", {}); });
  EXPECT_THAT(message, HasSubstr("plugin 'throwing_factory'"));
  EXPECT_THAT(message, HasSubstr("constructor threw: boom from the constructor"));
}

TEST(LoaderLoad, ParamErrorFromAConstructorPassesThroughForTheConfigToLocate) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only(dir));
  Params p;
  p.set("corner", std::vector<double>{1, 2, 3});
  try {
    loader.create<ContactSelector>("shape_checked", p);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "corner");
  }
}

TEST(LoaderLoad, WrongInterfaceIsRefused) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const PluginLoader loader(only(dir));
  const std::string message = error_of(Kind::kInterfaceMismatch, [&] {
    loader.create<ContactSelector>("echo_forces", echo_params(1));
  });
  EXPECT_THAT(message, HasSubstr("implements graspkit.ForceDistributor, but this stage needs "
                                 "graspkit.ContactSelector"));
}

TEST(LoaderLoad, NewerMajorOrMinorInterfaceVersionIsRefused) {
  TempDir dir;
  test::stage_plugin(dir, "bad_major");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(error_of(Kind::kInterfaceMismatch,
                       [&] { loader.create<ForceDistributor>("future_major", {}); }),
              HasSubstr("implements graspkit.ForceDistributor 3.0, this graspkit provides 2.0"));
  EXPECT_THAT(error_of(Kind::kInterfaceMismatch,
                       [&] { loader.create<ContactSelector>("newer_minor", {}); }),
              HasSubstr("implements graspkit.ContactSelector 2.7, this graspkit provides 2.1"));
}

TEST(LoaderLoad, MissingLibraryFile) {
  TempDir dir;
  test::write_manifest(dir, "gone", "gone_selector", "graspkit.ContactSelector", "sub/gone.so");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(
      error_of(Kind::kLoadFailed, [&] { loader.create<ContactSelector>("gone_selector", {}); }),
      HasSubstr((dir / "sub/gone.so").string() + " does not exist"));
}

TEST(LoaderLoad, NotALibrary) {
  TempDir dir;
  dir.write("graspkit_fixture_text.so", "this is not an ELF file\n");
  test::write_manifest(dir, "text", "text_selector");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(
      error_of(Kind::kLoadFailed, [&] { loader.create<ContactSelector>("text_selector", {}); }),
      HasSubstr("cannot load"));
}

TEST(LoaderLoad, UnresolvedSymbolIsNamedDemangled) {
  TempDir dir;
  test::stage_plugin(dir, "unresolved", false);
  test::write_manifest(dir, "unresolved", "unresolved");
  const PluginLoader loader(only(dir));
  const std::string message =
      error_of(Kind::kLoadFailed, [&] { loader.create<ContactSelector>("unresolved", {}); });
  EXPECT_THAT(message, HasSubstr("undefined symbol"));
  EXPECT_THAT(message, HasSubstr("fixture::missing_function(int)"));
  EXPECT_THAT(message, HasSubstr("graspkit_fixture_unresolved.so"));
}

TEST(LoaderLoad, LibraryWithoutEntryPoint) {
  TempDir dir;
  test::stage_plugin(dir, "no_entry", false);
  test::write_manifest(dir, "no_entry", "no_entry");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(
      error_of(Kind::kNoEntryPoint, [&] { loader.create<ContactSelector>("no_entry", {}); }),
      HasSubstr("does not export 'graspkit_plugin_table'"));
}

TEST(LoaderLoad, AbiMismatch) {
  TempDir dir;
  test::stage_plugin(dir, "bad_abi", false);
  test::write_manifest(dir, "bad_abi", "bad_abi");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(error_of(Kind::kAbiMismatch, [&] { loader.create<ContactSelector>("bad_abi", {}); }),
              HasSubstr("has plugin ABI 999, this graspkit reads ABI 1 to 2"));
}

// Right ABI and build tag, `classes = NULL` and a count of 3: was a segfault.
TEST(LoaderLoad, TableWithNullClassesIsALoadError) {
  TempDir dir;
  test::stage_plugin(dir, "null_classes", false);
  test::write_manifest(dir, "null_classes", "ghost");
  const PluginLoader loader(only(dir));
  EXPECT_THAT(error_of(Kind::kLoadFailed, [&] { loader.create<ContactSelector>("ghost", {}); }),
              HasSubstr("has a malformed plugin table: classes is null but class_count is 3"));
}

TEST(LoaderLoad, BuildTagMismatch) {
  TempDir dir;
  test::stage_plugin(dir, "bad_tag", false);
  test::write_manifest(dir, "bad_tag", "alien");
  const PluginLoader loader(only(dir));
  const std::string message =
      error_of(Kind::kBuildTagMismatch, [&] { loader.create<ContactSelector>("alien", {}); });
  EXPECT_THAT(message, HasSubstr("was built as 'alien-9.9,other-stdlib,cxx1,debug'"));
  EXPECT_THAT(message, HasSubstr(PluginLoader::host_build_tag()));
}

TEST(LoaderLoad, ManifestThatDisagreesWithTheTableIsRefused) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  // Edit the generated manifest as a stale one would look: another default for `gain`.
  const auto manifest = dir / "graspkit_fixture_good.plugin.yaml";
  std::ifstream in(manifest);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("default: \"1.0\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "default: \"2.0\"");
  dir.write("graspkit_fixture_good.plugin.yaml", text);
  const PluginLoader loader(only(dir));
  const std::string message = error_of(Kind::kManifestMismatch,
                                       [&] { loader.create<ForceDistributor>("echo_forces", {}); });
  EXPECT_THAT(message, HasSubstr("class 'echo_forces' differs"));
  EXPECT_THAT(message, HasSubstr("regenerate it"));
}

TEST(LoaderLoad, ManifestListingAClassTheLibraryLacksIsRefused) {
  TempDir dir;
  test::stage_plugin(dir, "good");
  const auto manifest = dir / "graspkit_fixture_good.plugin.yaml";
  std::ifstream in(manifest);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("name: needs_label");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 17, "name: renamed_cls");
  dir.write("graspkit_fixture_good.plugin.yaml", text);
  const PluginLoader loader(only(dir));
  const std::string message = error_of(Kind::kManifestMismatch,
                                       [&] { loader.create<ForceDistributor>("echo_forces", {}); });
  EXPECT_THAT(message, HasSubstr("class 'renamed_cls' is in the manifest but not in the library"));
  EXPECT_THAT(message, HasSubstr("class 'needs_label' is in the library but not in the manifest"));
}

}  // namespace
}  // namespace graspkit
