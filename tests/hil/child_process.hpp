// A program the end-to-end tests run beside themselves (the board, the logger): simrun's
// Subprocess (posix_spawn, output in a file), with the exit status as a test compares it.
#pragma once

#include <csignal>
#include <string>
#include <vector>

#include "suitkf/simrun/subprocess.hpp"

namespace suitkf::hil {

class ChildProcess {
 public:
  // false if it could not be started (output() then says why).
  bool start(const std::vector<std::string>& argv, const std::string& output_path) {
    return process_.start(argv, output_path, &error_);
  }
  // The exit status (128 + signal if killed by one), or -1 if it was still running at timeout.
  int wait(int timeout_ms) { return process_.wait(timeout_ms) ? process_.exit_info().status : -1; }
  void terminate() { process_.signal(SIGTERM); }
  std::string output() const { return error_.empty() ? process_.output() : error_; }

 private:
  simrun::Subprocess process_;  // a child still running at destruction is killed and reaped
  std::string error_;
};

}  // namespace suitkf::hil
