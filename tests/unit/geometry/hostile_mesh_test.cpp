// Malformed meshes (issue 14): each is a clear load failure naming the file and the problem,
// never a quietly different object.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class HostileMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("graspkit_hostile_mesh_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

// A closed 40 x 40 x 80 mm box as ASCII PLY; `vertex3` and `last_face` may be replaced.
std::string box_ply(const std::string& vertex3 = "0 0.04 0",
                    const std::string& last_face = "3 3 4 7") {
  return "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n0.04 0 0\n0.04 0.04 0\n" +
         vertex3 +
         "\n0 0 0.08\n0.04 0 0.08\n0.04 0.04 0.08\n"
         "0 0.04 0.08\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n"
         "3 2 3 7\n3 2 7 6\n3 3 0 4\n" +
         last_face + "\n";
}

TEST_F(HostileMesh, TheBoxItselfLoads) {
  const MeshLoadResult r = load_mesh(write("box.ply", box_ply()));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
}

TEST_F(HostileMesh, NanVertexIsRefused) {
  const MeshLoadResult r = load_mesh(write("nan.ply", box_ply("nan 0.04 0")));
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("vertex 3 has a coordinate that is not finite"));
}

// Was: the face was dropped without a word and the box had a hole; assimp's own
// validation (run first now) names it.
TEST_F(HostileMesh, OutOfRangeFaceIndexIsRefused) {
  const MeshLoadResult r = load_mesh(write("index.ply", box_ply("0 0.04 0", "3 3 4 70")));
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("mFaces[11]::mIndices[2] is out of range"));
}

// assimp 5.2's PLY reader never returned on this header (found by tests/fuzz/fuzz_mesh).
TEST_F(HostileMesh, MalformedPlyHeaderIsRefusedBeforeAssimp) {
  const fs::path bad = write("hang.ply", "ply\nformat ascii 1.0\nelement 0 0.04 0\n0 0 0.08\n");
  EXPECT_THAT(load_mesh(bad).message,
              HasSubstr("PLY header line 3: expected 'element NAME COUNT'"));
  const fs::path unended = write("unended.ply", "ply\nformat ascii 1.0\nelement vertex 1\n");
  EXPECT_THAT(load_mesh(unended).message, HasSubstr("has no end_header line"));
  const fs::path odd = write("odd.ply", "ply\nformat ascii 1.0\n0 0 0\nend_header\n");
  EXPECT_THAT(load_mesh(odd).message, HasSubstr("PLY header line 3: unknown keyword '0'"));
}

// assimp's post-processing spun for minutes on this one (found by tests/fuzz/fuzz_mesh: a face
// list of 63616 indices, read from a broken line): the file is the fuzz reproducer without its
// first byte (which picks the extension).
std::string corpus_file(const std::string& name) {
  std::ifstream in(std::string(GEOMETRY_REPO_DIR) + "/tests/fuzz/corpus/mesh/" + name,
                   std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.size() > 1 ? bytes.substr(1) : "";
}

TEST_F(HostileMesh, FuzzReproducerWithOutOfRangeIndexReturns) {
  const MeshLoadResult r =
      load_mesh(write("hang.ply", corpus_file("assimp_postprocess_hang_index.bin")));
  EXPECT_FALSE(r.ok);
  // Refused before assimp now (was "assimp: Validation failed"): the broken line is short.
  EXPECT_THAT(r.message, HasSubstr("PLY line 24: element 'face' has a list of 3 values, but "
                                   "the line holds only 2 more"));
}

// assimp sized a face's index list by the count in the file, 1111111111111111111111111111110
// for a `uchar` count: 26 GB (an out-of-memory crash under the fuzzer's ASan, "assimp:
// std::bad_alloc" without it, found by a 10-minute `scripts/fuzz mesh` campaign).
TEST_F(HostileMesh, FuzzReproducerWithHugeListCountIsRefusedBeforeAssimp) {
  const MeshLoadResult r =
      load_mesh(write("huge.ply", corpus_file("assimp_ply_huge_list_count.bin")));
  EXPECT_FALSE(r.ok);
  // Its first broken face ("3(0 2 1": a count of 3, two values) comes before the huge one.
  EXPECT_THAT(r.message, HasSubstr("huge.ply': PLY line 18: element 'face' has a list of 3 "
                                   "values, but the line holds only 2 more"));
  // The huge count alone, in the box's last face (line 29).
  const MeshLoadResult huge =
      load_mesh(write("huge_only.ply", box_ply("0 0.04 0", " 1111111111111111111111111111110 4")));
  EXPECT_THAT(huge.message, HasSubstr("PLY line 29: element 'face' has a list of "
                                      "11111111111111111111 values, more than its count type "
                                      "holds (255)"));
  // A count that fits its type but not the line.
  const MeshLoadResult longer = load_mesh(write("long.ply", box_ply("0 0.04 0", "200 3 4 7")));
  EXPECT_THAT(longer.message, HasSubstr("PLY line 29: element 'face' has a list of 200 values, "
                                        "but the line holds only 3 more"));
}

// assimp's aiProcess_Triangulate aborted the process on this one (ai_assert numOut !=
// mNumFaces; found by tests/fuzz/fuzz_mesh): the loader triangulates itself now.
TEST_F(HostileMesh, FuzzReproducerThatAbortedAssimpReturns) {
  const std::string bytes = corpus_file("assimp_triangulate_abort.bin");
  ASSERT_FALSE(bytes.empty());
  const MeshLoadResult r = load_mesh(write("abort.ply", bytes));
  EXPECT_FALSE(r.ok);  // a NaN vertex and broken faces: refused, with a reason
  EXPECT_FALSE(r.message.empty());
}

// Loads `file` in a forked child with an alarm, so that a load that never returns (assimp
// 5.2.5's PLY reader on some headers) fails the test, killed by SIGALRM, instead of hanging the
// suite.
void expect_refused_promptly(const fs::path& file, const std::string& message_regex) {
  EXPECT_EXIT(
      {
        ::alarm(20);
        const MeshLoadResult r = load_mesh(file);
        std::fprintf(stderr, "%s\n", r.message.c_str());
        std::exit(r.ok ? 1 : 0);
      },
      ::testing::ExitedWithCode(0), message_regex);
}

// assimp never returned on this one (found by a `scripts/fuzz mesh` campaign): its header ends
// with "end_header\v0 0 0", which assimp reads as one unknown word, so it looks for the end of
// the header forever.
TEST_F(HostileMesh, FuzzReproducerWithVerticalTabInPlyHeaderIsRefused) {
  const std::string bytes = corpus_file("assimp_ply_vertical_tab_hang.bin");
  ASSERT_NE(bytes.find("end_header\v"), std::string::npos);
  expect_refused_promptly(
      write("vtab.ply", bytes),
      "cannot load mesh '.*vtab.ply': PLY header line 9: control character 0x0b");
  // The same header with a newline there is a well-formed PLY again (the box).
  std::string fixed = bytes;
  fixed[fixed.find("end_header\v") + 10] = '\n';
  EXPECT_THAT(load_mesh(write("vtab_fixed.ply", fixed)).message,
              ::testing::Not(HasSubstr("PLY header")));
}

// Nor on this one (the next campaign's find): the magic is "pLy", which assimp accepts in any
// case but the header check took for "not a PLY" and skipped. Its header is broken from line 6
// (a property type with two bytes flipped; then it runs into the face list, no end_header).
TEST_F(HostileMesh, FuzzReproducerWithMixedCaseMagicIsCheckedAsPly) {
  const std::string bytes = corpus_file("assimp_ply_uppercase_magic_hang.bin");
  ASSERT_EQ(bytes.substr(0, 4), "pLy\n");
  expect_refused_promptly(write("magic.ply", bytes),
                          "cannot load mesh '.*magic.ply': PLY header line 6: expected 'property "
                          "TYPE NAME'");
}

// A property of a type PLY does not have, or without a name: assimp read on (one such header
// preceded the heap corruption in tests/fuzz/unfixed/).
TEST_F(HostileMesh, PlyPropertyOfUnknownTypeIsRefused) {
  std::string text = box_ply();
  text.replace(text.find("property float y"), 16, "property floy");
  EXPECT_THAT(load_mesh(write("floy.ply", text)).message,
              HasSubstr("PLY header line 5: expected 'property TYPE NAME'"));
  text = box_ply();
  text.replace(text.find("property list uchar int"), 23, "property list uchar integer");
  EXPECT_THAT(load_mesh(write("integer.ply", text)).message,
              HasSubstr("PLY header line 8: expected 'property TYPE NAME' or 'property list"));
}

// Was "no edge is long enough" from the contact sampling, far from the cause.
TEST_F(HostileMesh, AbsurdScaleIsRefused) {
  const MeshLoadResult r = load_mesh(write("box.ply", box_ply()), 1e30);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("scaled by 1e+30 it reaches 8e+28 m from its origin"));
  EXPECT_TRUE(load_mesh(dir_ / "box.ply", 1000.0).ok) << "80 m is still an object";
}

// Opening a FIFO blocks until a writer comes: the loader must not open one.
TEST_F(HostileMesh, FifoAndDeviceAreRefusedWithoutOpening) {
  const fs::path fifo = dir_ / "fifo.stl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(load_mesh(fifo).message, HasSubstr("not a regular file"));
  EXPECT_THAT(load_mesh("/dev/zero").message, HasSubstr("not a regular file"));
}

}  // namespace
}  // namespace graspkit::geometry
