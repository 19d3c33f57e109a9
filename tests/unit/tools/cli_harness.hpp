// What the tests of the `tpn` command line share: running the built executable (TPN_EXECUTABLE),
// scratch folders, killing a command at a given moment, reading files back.
#pragma once

#include <filesystem>
#include <string>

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

std::string ReadFile(const fs::path& path);

}  // namespace tpn::test
