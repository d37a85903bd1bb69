// Hostile hand files (issue 14): the hand YAML and its URDF get the config loader's limits
// (graspkit/kinematics/bounded_yaml.hpp). Each case was loaded with YAML::LoadFile and an
// unbounded ifstream before, and failed this test: a FIFO blocked, /dev/zero as the URDF was
// read until memory ran out, a second document, an alias bomb and a 17 MiB file were accepted,
// and the rest gave errors that did not say what was wrong. Every error names the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "graspkit/kinematics/bounded_yaml.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit::kinematics {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kHandDir = fs::path(KINEMATICS_REPO_DIR) / "configs" / "hands";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// load_hand's message for `file` ("" if it loaded).
std::string error_of(const fs::path& file) {
  try {
    (void)load_hand(file);
  } catch (const HandLoadError& e) {
    return e.what();
  }
  return "";
}

// The reference hand copied into a fresh folder, its YAML replaceable.
class HostileHand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("graspkit_hostile_hand_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "reference_hand.urdf", std::ios::binary)
        << read(kHandDir / "reference_hand.urdf");
    yaml_ = read(kHandDir / "reference_hand.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path hand() const { return dir_ / "hand.yaml"; }
  // Writes `text` as hand.yaml and returns load_hand's message ("" if it loaded).
  std::string load_error(const std::string& text) {
    std::ofstream(hand(), std::ios::binary) << text;
    return error_of(hand());
  }
  std::string replaced(const std::string& from, const std::string& to) const {
    std::string text = yaml_;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << "fixture text not found: " << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    return text;
  }

  fs::path dir_;
  std::string yaml_;
};

// Loading that used to block or read forever runs in a forked child with an alarm, so that the
// old behaviour fails the test (killed by SIGALRM) instead of hanging the suite.
void expect_refused_promptly(const fs::path& file, const std::string& message_regex) {
  EXPECT_EXIT(
      {
        ::alarm(20);
        const std::string message = error_of(file);
        std::fprintf(stderr, "%s\n", message.c_str());
        std::exit(message.empty() ? 1 : 0);
      },
      ::testing::ExitedWithCode(0), message_regex);
}

TEST_F(HostileHand, TheCopyLoads) { EXPECT_EQ(load_error(yaml_), ""); }

TEST_F(HostileHand, FifoAsHandFileIsRefusedWithoutOpening) {
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused_promptly(fifo, fifo.string() + ": is not a regular file \\(a device, FIFO");
}

TEST_F(HostileHand, DeviceAsHandFileIsRefused) {
  expect_refused_promptly("/dev/zero", "/dev/zero: is not a regular file");
}

TEST_F(HostileHand, DeviceAsUrdfIsRefused) {
  const std::string text = replaced("urdf: reference_hand.urdf", "urdf: /dev/zero");
  std::ofstream(hand(), std::ios::binary) << text;
  expect_refused_promptly(
      hand(), "/dev/zero: is not a regular file .*named by key 'urdf' in " + hand().string());
}

TEST_F(HostileHand, FolderAsHandFileIsRefused) {
  EXPECT_EQ(error_of(dir_), dir_.string() + ": is a folder, not a hand file");
}

TEST_F(HostileHand, HandFileOverTheSizeCapIsRefused) {
  // Comments only past the hand itself: the file is a valid hand, just too large.
  std::string text = yaml_;
  const std::string line = "# " + std::string(1021, 'x') + "\n";  // 1 KiB
  while (text.size() <= (std::uintmax_t{16} << 20)) text += line;
  EXPECT_EQ(load_error(text),
            hand().string() + ": larger than 16 MiB, the largest hand file graspkit reads");
}

TEST_F(HostileHand, SecondDocumentIsRefused) {
  const long lines = std::count(yaml_.begin(), yaml_.end(), '\n');
  EXPECT_THAT(load_error(yaml_ + "---\nname: other_hand\n"),
              AllOf(StartsWith(hand().string() + ":" + std::to_string(lines + 1) + ":1:"),
                    HasSubstr("a second document starts here")));
}

TEST_F(HostileHand, SelfReferentialAliasIsRefused) {
  EXPECT_THAT(load_error(replaced("name: reference_hand", "name: &a [*a]")),
              AllOf(StartsWith(hand().string() + ":"),
                    HasSubstr("this alias refers to a node that contains it")));
}

TEST_F(HostileHand, AliasBombIsRefused) {
  // 6 levels of 10 aliases: 10^6 nodes to any walk of the tree, from about 200 bytes.
  std::string bomb = "bomb:\n  - &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 6; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    bomb += "  - &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) bomb += (i ? ", " : "") + below;
    bomb += "]\n";
  }
  EXPECT_THAT(load_error(bomb + yaml_),
              AllOf(StartsWith(hand().string() + ":"),
                    HasSubstr("aliases expand to more than " + std::to_string(kMaxAliasExpansion) +
                              " nodes")));
}

TEST_F(HostileHand, DeepNestingIsRefusedBeforeParsing) {
  // yaml-cpp parses nesting recursively and overflows the stack deep enough (a fuzz find in the
  // config loader); at this depth the hand loader used to say "bad file".
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  const std::string text =
      replaced("preferred_posture: [0.0, -0.2, 0.9]", "preferred_posture: " + deep);
  EXPECT_THAT(load_error(text), AllOf(StartsWith(hand().string() + ":"),
                                      HasSubstr("brackets nest deeper than 200 levels")));
}

}  // namespace
}  // namespace graspkit::kinematics
