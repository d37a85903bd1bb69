#include "child_process.hpp"

#include <dirent.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace graspkit::geometry {
namespace {

// The child's first byte says which of the two the rest is.
constexpr char kChildOk = 'R';
constexpr char kChildThrew = 'E';

std::atomic<std::size_t> children_started{0};
std::atomic<std::size_t> children_while_multithreaded{0};

// The threads of this process (the entries of /proc/self/task); 0 where that cannot be read.
std::size_t thread_count() {
  DIR* dir = ::opendir("/proc/self/task");
  if (dir == nullptr) return 0;
  std::size_t n = 0;
  while (const dirent* e = ::readdir(dir)) {
    if (e->d_name[0] != '.') ++n;
  }
  ::closedir(dir);
  return n;
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void child_main(int fd, const std::function<std::string()>& work) {
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, SIG_DFL);
  std::string message;
  try {
    message = kChildOk + work();
  } catch (const std::exception& e) {
    message = kChildThrew + std::string(e.what());
  } catch (...) {
    message = kChildThrew + std::string("an exception that is not a std::exception");
  }
  ::_exit(write_all(fd, message.data(), message.size()) ? 0 : 3);
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* name = ::strsignal(s);
    return "crashed (signal " + std::to_string(s) + ", " + (name ? name : "?") + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

}  // namespace

ChildResult run_in_child(const std::function<std::string()>& work, double timeout_s) {
  ChildResult r;
  int fds[2];
  if (::pipe(fds) != 0) {
    r.problem = std::string("cannot create a pipe: ") + std::strerror(errno);
    return r;
  }
  const bool multithreaded = thread_count() > 1;
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.problem = std::string("cannot fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return r;
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], work);
  }
  ::close(fds[1]);
  children_started.fetch_add(1);
  if (multithreaded) children_while_multithreaded.fetch_add(1);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::string received;
  bool timed_out = false, read_failed = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      read_failed = true;
      break;
    }
    if (ready == 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      read_failed = true;
      break;
    }
    if (n == 0) break;  // the child closed its end: done, or dead
    received.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out || read_failed) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout_s);
    r.problem = std::string("did not finish in ") + seconds + " s (stopped)";
    return r;
  }
  if (read_failed) {
    r.problem = "its result could not be read back";
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.empty()) {
    r.problem = describe_status(status);
    return r;
  }
  if (received[0] == kChildThrew) {
    r.problem = "failed: " + received.substr(1);
    return r;
  }
  r.ok = received[0] == kChildOk;
  if (!r.ok) r.problem = "sent a result that is not one";
  r.bytes = received.substr(1);
  return r;
}

ChildCounts child_counts() {
  return {children_started.load(), children_while_multithreaded.load()};
}

}  // namespace graspkit::geometry
