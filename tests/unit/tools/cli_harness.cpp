#include "cli_harness.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace tpn::test {

CommandResult Shell(const std::string& command, const fs::path& cwd) {
  // One stderr file per process and call: ctest runs tests in parallel processes.
  static int calls = 0;
  const fs::path err_file =
      fs::temp_directory_path() /
      ("tpn_cli_test_stderr_" + std::to_string(getpid()) + "_" + std::to_string(++calls));
  const std::string line =
      "cd '" + cwd.string() + "' && " + command + " 2>'" + err_file.string() + "'";
  CommandResult run;
  FILE* pipe = popen(line.c_str(), "r");
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.err = ReadFile(err_file);
  fs::remove(err_file);
  return run;
}

CommandResult Tpn(const std::string& args, const fs::path& cwd) {
  return Shell("'" + std::string(TPN_EXECUTABLE) + "' " + args, cwd);
}

Scratch::Scratch(const std::string& name) : dir_(fs::temp_directory_path() / ("tpn_cli_" + name)) {
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

Scratch::~Scratch() {
  fs::remove_all(dir_);
}

fs::path Scratch::Write(const std::string& name, const std::string& text) const {
  std::ofstream(dir_ / name) << text;
  return dir_ / name;
}

std::string Source(const std::string& relative) {
  return (fs::path(TPN_SOURCE_DIR) / relative).string();
}

namespace {

// Runs the shell `command`, polling `stop` every 2 ms; kills it (SIGKILL) once `stop` holds.
template <class Stop>
int RunUntil(const std::string& command, const Stop& stop) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int raw = 0;
  if (pid < 0) return raw;
  while (!stop()) {
    if (waitpid(pid, &raw, WNOHANG) == pid) return raw;
    usleep(2000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &raw, 0);
  return raw;
}

}  // namespace

int RunUntilFileAppears(const std::string& command, const fs::path& file) {
  return RunUntil(command, [&] { return fs::exists(file); });
}

int RunAndKillAfter(const std::string& command, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  return RunUntil(command, [&] { return std::chrono::steady_clock::now() >= end; });
}

std::vector<double> KillDelays(unsigned seed, int count, double low_s, double high_s) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> delay(low_s, high_s);
  std::vector<double> out(static_cast<std::size_t>(count));
  for (double& d : out) d = delay(generator);
  return out;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string FirstDifference(const fs::path& a, const fs::path& b) {
  const std::string x = ReadFile(a);
  const std::string y = ReadFile(b);
  if (x == y) return "";
  std::istringstream xs(x);
  std::istringstream ys(y);
  std::string lx;
  std::string ly;
  for (int line = 1;; ++line) {
    const bool more_x = static_cast<bool>(std::getline(xs, lx));
    const bool more_y = static_cast<bool>(std::getline(ys, ly));
    if (!more_x || !more_y || lx != ly)
      return a.string() + " and " + b.string() + " differ at line " + std::to_string(line) + ": '" +
             (more_x ? lx : "(end)") + "' against '" + (more_y ? ly : "(end)") + "'";
  }
}

}  // namespace tpn::test
