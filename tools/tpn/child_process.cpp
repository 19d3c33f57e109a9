#include "child_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>

extern char** environ;

namespace tpn::cli {
namespace {

std::string LastTpnLine(const std::filesystem::path& log_file) {
  std::ifstream in(log_file);
  std::string line;
  std::string last;
  while (std::getline(in, line))
    if (line.starts_with("tpn: ")) last = line.substr(5);
  return last;
}

}  // namespace

ChildOutcome RunSelf(const std::vector<std::string>& arguments,
                     const std::filesystem::path& log_file) {
  // The running program itself, even if its file was replaced since it started (a rebuild or an
  // upgrade during a study): its path could name another program by now.
  const std::string exe = "/proc/self/exe";
  // Everything the child needs is built before fork: after it only async-signal-safe calls.
  std::vector<std::string> args{exe};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view v(*e);
    if (v.starts_with("OMPI_") || v.starts_with("PMIX_") || v.starts_with("PMI_")) continue;
    env.emplace_back(v);
  }
  std::vector<char*> envp;
  envp.reserve(env.size() + 1);
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string log = log_file.string();
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error(fmt::format("cannot start a case: fork: {}", std::strerror(errno)));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execve(exe.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      throw std::runtime_error(fmt::format("waiting for a case: {}", std::strerror(errno)));
  ChildOutcome outcome;
  if (WIFEXITED(status)) {
    outcome.exit_status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    outcome.exit_status = 128 + WTERMSIG(status);
  }
  if (outcome.exit_status == 126)
    outcome.message = "cannot open the case's log " + log;
  else if (outcome.exit_status == 127)
    outcome.message = "cannot start tpn (/proc/self/exe) for the case";
  else if (outcome.exit_status != 0)
    outcome.message = LastTpnLine(log_file);
  return outcome;
}

}  // namespace tpn::cli
