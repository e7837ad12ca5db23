// A program run beside the simulator (the Linux board, the logger): started with posix_spawn,
// its stdout and stderr in a file, reaped with wait4 so that its CPU time (user + system) is
// known exactly, without sampling /proc.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace suitkf::simrun {

struct ExitInfo {
  int status = -1;  // exit status, 128 + signal if killed by one, -1 while still running
  double user_s = 0, system_s = 0;
  double cpu_s() const { return user_s + system_s; }
};

class Subprocess {
 public:
  Subprocess() = default;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess();  // a child still running is sent SIGKILL and reaped

  // false with *error if it could not be started (argv[0] is a path, not looked up on PATH).
  bool start(const std::vector<std::string>& argv, const std::string& output_path,
             std::string* error);
  // Waits up to timeout_ms for the exit; false if it is still running.
  bool wait(int timeout_ms);
  void signal(int sig);  // no-op once reaped
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  const ExitInfo& exit_info() const { return exit_; }
  std::string output() const;  // what it printed so far

 private:
  pid_t pid_ = -1;
  std::string output_path_;
  ExitInfo exit_;
};

// Where a sibling program of the running executable is (dirname(/proc/self/exe)/name), or ""
// if there is none.
std::string sibling_program(const std::string& name);

}  // namespace suitkf::simrun
