#include "results_dir.hpp"

#include <fcntl.h>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>

#include "graspkit/util/atomic_file.hpp"

namespace graspkit::cli {
namespace fs = std::filesystem;

fs::path results_dir(const std::string& chosen, const std::string& command, const std::string& stem,
                     bool create) {
  if (!chosen.empty()) return chosen;
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  const fs::path base =
      fs::path("results") / fmt::format("{}-{}-{:%Y%m%dT%H%M%SZ}", command, stem, now);
  std::error_code ec;
  if (create) fs::create_directories(base.parent_path(), ec);
  for (int n = 1; n < 1000; ++n) {
    const fs::path candidate = n == 1 ? base : fs::path(base.string() + "-" + std::to_string(n));
    if (create) {
      if (fs::create_directory(candidate, ec)) return candidate;
      if (ec) {
        throw std::runtime_error(candidate.string() +
                                 ": cannot create the results folder: " + ec.message());
      }
    } else if (!fs::exists(candidate, ec)) {
      return candidate;
    }
  }
  throw std::runtime_error(base.string() + ": 999 results folders of this name already exist");
}

namespace {

std::set<std::string> recorded_files(const fs::path& dir) {
  std::set<std::string> names;
  std::ifstream in(dir / RunOutput::kMarker);
  std::string line;
  std::getline(in, line);  // the header line
  while (std::getline(in, line)) {
    if (!line.empty() && line.find('/') == std::string::npos && line != "." && line != "..") {
      names.insert(line);
    }
  }
  return names;
}

// Checks that `dir` can take files now, not after the run: one file created and removed.
void probe_writable(const fs::path& dir) {
  const fs::path probe = dir / (".graspkit-write-test." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw std::runtime_error("--output " + dir.string() +
                             ": cannot write into it: " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

RunOutput::RunOutput(const std::string& chosen, const std::string& stem) {
  dir_ = results_dir(chosen, "run", stem, true);
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec)
      throw std::runtime_error("--output " + dir_.string() + ": cannot create: " + ec.message());
  } else if (!fs::is_directory(dir_, ec)) {
    throw std::runtime_error("--output " + dir_.string() + ": exists and is not a folder");
  }
  probe_writable(dir_);
  lock_fd_ = ::open((dir_ / kLock).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    throw std::runtime_error("--output " + dir_.string() +
                             ": another graspkit run is writing into this folder");
  }
  // Everything here must be an earlier run's (or the lock and marker).
  const std::set<std::string> earlier = recorded_files(dir_);
  std::vector<std::string> foreign;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (name == kLock || name == kMarker) continue;
    if (!earlier.count(name) || !entry.is_regular_file()) foreign.push_back(name);
  }
  if (!foreign.empty()) {
    std::string list;
    for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 5) list += fmt::format(" and {} more", foreign.size() - 5);
    throw std::runtime_error("--output " + dir_.string() +
                             ": holds files graspkit did not write "
                             "for a run (" +
                             list + "); give a new or empty folder");
  }
  for (const std::string& name : earlier) fs::remove(dir_ / name, ec);
  record({});
}

RunOutput::~RunOutput() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the file stays, it is ours
}

void RunOutput::record(const std::vector<fs::path>& files) const {
  std::string text = "graspkit run output: the files below are this folder's run's own\n";
  for (const fs::path& f : files) text += f.filename().string() + "\n";
  write_file_atomically(dir_ / kMarker, text);
}

}  // namespace graspkit::cli
