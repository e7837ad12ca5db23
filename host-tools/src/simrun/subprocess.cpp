#include "suitkf/simrun/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace suitkf::simrun {

Subprocess::~Subprocess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait(5000);
  }
}

bool Subprocess::start(const std::vector<std::string>& argv, const std::string& output_path,
                       std::string* error) {
  output_path_ = output_path;
  exit_ = ExitInfo{};
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const int r = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (r != 0) {
    pid_ = -1;
    *error = "cannot start " + argv[0] + ": " + std::strerror(r);
    return false;
  }
  return true;
}

bool Subprocess::wait(int timeout_ms) {
  if (pid_ <= 0) return true;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    int status = 0;
    rusage u{};
    const pid_t r = ::wait4(pid_, &status, WNOHANG, &u);
    if (r == pid_) {
      pid_ = -1;
      exit_.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      exit_.user_s = u.ru_utime.tv_sec + u.ru_utime.tv_usec * 1e-6;
      exit_.system_s = u.ru_stime.tv_sec + u.ru_stime.tv_usec * 1e-6;
      return true;
    }
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void Subprocess::signal(int sig) {
  if (pid_ > 0) ::kill(pid_, sig);
}

std::string Subprocess::output() const {
  std::ifstream f(output_path_);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string sibling_program(const std::string& name) {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  std::string dir(self, static_cast<size_t>(n));
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string path = dir + "/" + name;
  return ::access(path.c_str(), X_OK) == 0 ? path : "";
}

}  // namespace suitkf::simrun
