// A program the end-to-end tests run beside themselves (the board, the logger): started with
// posix_spawn, its stdout and stderr in a file, waited for with a deadline.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace suitkf::hil {

class ChildProcess {
 public:
  ~ChildProcess();  // a child still running is sent SIGKILL and reaped
  // false if it could not be started.
  bool start(const std::vector<std::string>& argv, const std::string& output_path);
  // The exit status (128 + signal if killed by one), or -1 if it was still running at timeout.
  int wait(int timeout_ms);
  void terminate();  // SIGTERM
  std::string output() const;

 private:
  pid_t pid_ = -1;
  std::string output_path_;
};

}  // namespace suitkf::hil
