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
#include <vector>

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

// The child's reads are kept (mesh.hpp, MeshReader): the same unchanged file again is the same
// mesh without a child; a rewritten file is read again, so the cache never answers for a file
// that is no longer what it read.
TEST(MeshReaderChild, AnUnchangedFileIsReadOnceAndAChangedOneAgain) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("graspkit_reader_cache_" + std::to_string(::getpid()) + ".stl");
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {0.02, 0}, {0.02, 0.02}, {0, 0.02}};
  const std::vector<Eigen::Vector2d> pentagon = {
      {0, 0}, {0.02, 0}, {0.03, 0.01}, {0.02, 0.02}, {0, 0.02}};
  ASSERT_TRUE(write_stl(prism_mesh(square, 0.01), file).ok);
  const MeshReaderStats start = mesh_reader_stats();
  const MeshLoadResult first = load_mesh(file);
  const MeshLoadResult again = load_mesh(file, 2.0);  // the raw read is kept, not the scaled mesh
  const MeshReaderStats read_twice = mesh_reader_stats();
  ASSERT_TRUE(first.ok) << first.message;
  ASSERT_TRUE(again.ok) << again.message;
  EXPECT_EQ(read_twice.children - start.children, 1u);
  EXPECT_EQ(read_twice.cache_hits - start.cache_hits, 1u);
  EXPECT_EQ(again.mesh.triangles, first.mesh.triangles);
  ASSERT_EQ(again.mesh.vertices_m.size(), first.mesh.vertices_m.size());
  for (std::size_t i = 0; i < first.mesh.vertices_m.size(); ++i)
    EXPECT_TRUE(again.mesh.vertices_m[i] == 2.0 * first.mesh.vertices_m[i]) << "vertex " << i;
  ASSERT_TRUE(write_stl(prism_mesh(pentagon, 0.01), file).ok);  // another size: 16 facets, not 12
  const MeshLoadResult changed = load_mesh(file);
  std::filesystem::remove(file);
  ASSERT_TRUE(changed.ok) << changed.message;
  EXPECT_EQ(mesh_reader_stats().children - read_twice.children, 1u);
  EXPECT_EQ(changed.mesh.triangles.size(), 16u);
  EXPECT_EQ(first.mesh.triangles.size(), 12u);
}

}  // namespace
}  // namespace graspkit::geometry
