// A signal during motion turns torque off: a forked child runs the driver (plugin loaded as
// usual) through configure, activate and a 1 s motion, reading in a loop; the parent, which
// runs the emulator, sends the signal mid-motion and checks the emulator's registers.
//
// The child is forked before the emulator's thread starts, so it is a copy of a single-threaded
// process (no lock can be held by a thread that does not exist in the child).
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "actuator_fixture.hpp"

namespace graspkit::test {
namespace {

namespace hx = herkulex;

[[noreturn]] void child(const std::string& port, int ready_fd) {
  try {
    auto a = make_herkulex({{"port", port}});
    a->configure(reference_setup());
    a->activate();
    a->command({paper_grasp_q(), 1.0});
    const char m = 'm';
    if (::write(ready_fd, &m, 1) != 1) _exit(11);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < until) {
      a->wait(0.01);
      a->read();
    }
    _exit(12);  // the signal never came
  } catch (...) {
    _exit(13);
  }
}

class HerkulexSignalTest : public ::testing::TestWithParam<int> {};

TEST_P(HerkulexSignalTest, TorqueOffAndTheProcessEndsByTheSignal) {
  const int sig = GetParam();
  hx::Emulator emulator{hx::EmulatorOptions{}};
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    child(emulator.port_path(), fds[1]);
  }
  ::close(fds[1]);
  emulator.start();
  pollfd pfd{fds[0], POLLIN, 0};
  ASSERT_EQ(::poll(&pfd, 1, 5000), 1) << "the child never started moving";
  char m = 0;
  ASSERT_EQ(::read(fds[0], &m, 1), 1);
  ::close(fds[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  for (int id = 1; id <= 9; ++id) ASSERT_TRUE(emulator.torque_on(id)) << id;
  const int goal9 = emulator.goal(9);
  EXPECT_NE(goal9, 512) << "the motion had started";
  const std::size_t before = emulator.stats().broadcast_torque_off;
  ASSERT_EQ(::kill(pid, sig), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status))
      << "exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  EXPECT_EQ(WTERMSIG(status), sig) << "re-raised, so the process ends as the signal says";
  EXPECT_TRUE(eventually([&] { return all_torque_off(emulator); }));
  EXPECT_GT(emulator.stats().broadcast_torque_off, before);
  // Stopped where it was: mid-way, not at the commanded goal.
  EXPECT_NE(emulator.position(9), goal9);
  EXPECT_EQ(emulator.goal(9), emulator.position(9));
}

INSTANTIATE_TEST_SUITE_P(Signals, HerkulexSignalTest, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) {
                           return std::string(info.param == SIGTERM ? "SIGTERM" : "SIGINT");
                         });

}  // namespace
}  // namespace graspkit::test
