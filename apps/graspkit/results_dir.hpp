#pragma once
// Where `run` and `compare` put their files.
#include <filesystem>
#include <string>
#include <vector>

namespace graspkit::cli {

// `chosen` when the user gave --output; else results/<command>-<stem>-<UTC time>/ (e.g.
// results/run-paper_pentagon-20261213T062700Z), with -2, -3, ... appended when that exists.
// With `create`, the default folder is created here (create_directory is atomic, so two
// commands started in the same second get different folders).
std::filesystem::path results_dir(const std::string& chosen, const std::string& command,
                                  const std::string& stem, bool create = false);

// The folder of one `run`, held for the run's duration. Before anything runs it checks that the
// folder can be written and holds nothing but an earlier run's files (listed in its marker
// file, .graspkit-run), removes those (a new run never sits beside stale files of an older
// one), and locks the folder so that two runs cannot mix their files in it. Throws
// std::runtime_error naming the folder and what is in the way.
class RunOutput {
 public:
  RunOutput(const std::string& chosen, const std::string& stem);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // Writes the marker listing the files this run wrote (file names inside dir()).
  void record(const std::vector<std::filesystem::path>& files) const;

  static constexpr const char* kMarker = ".graspkit-run";
  static constexpr const char* kLock = ".graspkit-run.lock";

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

}  // namespace graspkit::cli
