// Running `tpn` itself as a child process, its output in a log file: how `tpn study` runs each
// case, so that a case's crash, abort or memory is its own and its log stays whole.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tpn::cli {

struct ChildOutcome {
  int exit_status = 0;  // the child's exit status; 128 + N when signal N ended it
  std::string message;  // the last "tpn: …" line of its log (its error), without "tpn: "
};

// Runs this program (/proc/self/exe) with `arguments`, stdout and stderr appended to `log_file`,
// and waits for it. The child dies with the parent (PR_SET_PDEATHSIG), so a killed study leaves
// no orphan writing into a case folder, and it gets no MPI launcher variables (it is one case,
// not a rank). Throws std::runtime_error if the child cannot be started.
ChildOutcome RunSelf(const std::vector<std::string>& arguments,
                     const std::filesystem::path& log_file);

}  // namespace tpn::cli
