// What the tests of the `tpn` command line share: running the built executable (TPN_EXECUTABLE),
// scratch folders, killing a command at a given moment, reading files back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tpn::test {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `tpn ARGS` in `cwd`, capturing stdout and stderr.
CommandResult Tpn(const std::string& args, const fs::path& cwd = fs::temp_directory_path());

// Runs the shell `command` in `cwd`, capturing stdout and stderr (e.g. `mpirun … tpn …`).
CommandResult Shell(const std::string& command, const fs::path& cwd = fs::temp_directory_path());

// An empty folder under the temporary directory, removed with the object.
class Scratch {
 public:
  explicit Scratch(const std::string& name);
  ~Scratch();
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  [[nodiscard]] const fs::path& dir() const { return dir_; }
  fs::path Write(const std::string& name, const std::string& text) const;

 private:
  fs::path dir_;
};

// A path in the source tree (TPN_SOURCE_DIR).
std::string Source(const std::string& relative);

// Runs the shell `command` and kills it (SIGKILL) as soon as `file` exists; returns its wait
// status (WIFSIGNALED if it was killed, WIFEXITED if it ended first).
int RunUntilFileAppears(const std::string& command, const fs::path& file);

// Runs the shell `command` and kills it (SIGKILL) after `seconds` unless it ends first; returns its
// wait status (WIFSIGNALED if it was killed).
int RunAndKillAfter(const std::string& command, double seconds);

// Moments to kill a command at: `count` delays drawn uniformly from [low_s, high_s] by a generator
// seeded with `seed`, so a failing sequence can be replayed.
std::vector<double> KillDelays(unsigned seed, int count, double low_s, double high_s);

std::string ReadFile(const fs::path& path);

// "" if the two files hold the same bytes; otherwise the first line where they differ, with both
// versions of it (a readable failure message for two large files expected to be equal).
std::string FirstDifference(const fs::path& a, const fs::path& b);

}  // namespace tpn::test
