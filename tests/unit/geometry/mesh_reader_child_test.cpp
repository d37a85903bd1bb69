// libassimp runs in a child process (issue 14: heap corruption inside libassimp on fuzzed files,
// tests/fuzz/unfixed/): what the child can do wrong becomes a message, and what it reads is
// what the in-process reader reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {
namespace {

using ::testing::HasSubstr;

TEST(ChildProcess, ItsBytesComeBackWhole) {
  // Larger than a pipe's 64 KiB buffer, so the parent must read while the child writes.
  std::string expected(3 << 20, '\0');
  for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<char>(i * 7919 % 251);
  const ChildResult r = run_in_child([&] { return expected; }, 60.0);
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_EQ(r.bytes.size(), expected.size());
  EXPECT_TRUE(r.bytes == expected);
}

TEST(ChildProcess, ACrashIsAProblemNamingTheSignal) {
  const ChildResult r = run_in_child([]() -> std::string { std::abort(); }, 60.0);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.problem, HasSubstr("crashed (signal 6"));
}

TEST(ChildProcess, AChildThatNeverEndsIsStoppedAtTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const ChildResult r = run_in_child(
      []() -> std::string {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      },
      0.3);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.problem, HasSubstr("did not finish in 0.3 s"));
  EXPECT_LT(took, 30.0);  // killed, not waited for
}

TEST(ChildProcess, AnExceptionComesBackWithItsMessage) {
  const ChildResult r =
      run_in_child([]() -> std::string { throw std::runtime_error("no such thing"); }, 60.0);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.problem, "failed: no such thing");
}

TEST(MeshReaderChild, ReadsWhatTheInProcessReaderReads) {
  const std::filesystem::path stl =
      std::filesystem::path(GEOMETRY_REPO_DIR) / "configs/objects/rounded_box.stl";
  const MeshLoadResult child = load_mesh(stl, 0.5);
  const MeshLoadResult here =
      load_mesh(stl, 0.5, Eigen::Isometry3d::Identity(), MeshReader::in_process);
  ASSERT_TRUE(child.ok) << child.message;
  ASSERT_TRUE(here.ok) << here.message;
  ASSERT_GT(here.mesh.triangles.size(), 100u);
  EXPECT_EQ(child.mesh.triangles, here.mesh.triangles);
  ASSERT_EQ(child.mesh.vertices_m.size(), here.mesh.vertices_m.size());
  for (std::size_t i = 0; i < here.mesh.vertices_m.size(); ++i)
    ASSERT_TRUE(child.mesh.vertices_m[i] == here.mesh.vertices_m[i]) << "vertex " << i;
  EXPECT_EQ(child.imported_vertices, here.imported_vertices);
  EXPECT_EQ(child.mesh_count, here.mesh_count);
}

TEST(MeshReaderChild, AssimpsOwnRefusalStillNamesTheFile) {
  const std::filesystem::path bad =
      std::filesystem::temp_directory_path() /
      ("graspkit_reader_child_" + std::to_string(::getpid()) + ".obj");
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("v 0 0 0\nv 1 0 0\nf 1 2 9\n", f);
    std::fclose(f);
  }
  const MeshLoadResult r = load_mesh(bad);
  std::filesystem::remove(bad);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr(bad.string()));
}

}  // namespace
}  // namespace graspkit::geometry
