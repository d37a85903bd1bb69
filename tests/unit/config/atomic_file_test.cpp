// write_file_atomically's errors (issue 14): the reason is the rename's, not the clean-up's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../../support/temp_dir.hpp"
#include "graspkit/util/atomic_file.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A folder in the way of the file: was "cannot replace: Success" (errno reused after the
// temporary file's removal succeeded).
TEST(AtomicFile, FolderInTheWayNamesTheRealReason) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "run.json" / "x");
  try {
    write_file_atomically(dir / "run.json", "{}");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run.json: cannot replace: "));
    EXPECT_THAT(e.what(), Not(HasSubstr("Success")));
  }
  // Nothing half-written is left behind.
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace graspkit
