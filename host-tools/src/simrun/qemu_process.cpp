#include "suitkf/simrun/qemu_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace suitkf::simrun {
namespace {

int listen_unix(const std::string& path, std::string* error) {
  ::unlink(path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (fd < 0 || path.size() >= sizeof addr.sun_path) {
    *error = "cannot create socket " + path;
    return -1;
  }
  std::strcpy(addr.sun_path, path.c_str());
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 1) != 0) {
    *error = "cannot listen on " + path + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  return fd;
}

int accept_within(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) != 1) return -1;
  return ::accept(fd, nullptr, nullptr);
}

bool write_all(int fd, const uint8_t* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

QemuResult run_qemu(const QemuRun& run) {
  QemuResult r;
  const std::string sensor_path = run.work_dir + "/sensors.sock";
  const std::string host_path = run.work_dir + "/host.sock";
  const int sensor_listen = listen_unix(sensor_path, &r.error);
  const int host_listen = listen_unix(host_path, &r.error);
  if (sensor_listen < 0 || host_listen < 0) return r;

  // UART0 is the first -serial, UART1 the second. -icount shift=0: one instruction per virtual
  // nanosecond, so the image's clock follows what it executes, not the host's load (its filter
  // times are then instruction counts); sleep=on (the default) keeps an idle image in step with
  // real time, which the paced sensor UART's give-up relies on (boards/common cmsdk_uart.hpp).
  std::vector<std::string> args = {run.qemu,
                                   "-M",
                                   run.machine,
                                   "-display",
                                   "none",
                                   "-monitor",
                                   "none",
                                   "-nodefaults",
                                   "-icount",
                                   "shift=0",
                                   "-semihosting-config",
                                   "enable=on,target=native",
                                   "-chardev",
                                   "socket,id=sensors,path=" + sensor_path,
                                   "-serial",
                                   "chardev:sensors",
                                   "-chardev",
                                   "socket,id=host,path=" + host_path,
                                   "-serial",
                                   "chardev:host",
                                   "-kernel",
                                   run.elf};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  if (!run.console_path.empty()) {
    ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, run.console_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  const int spawned =
      ::posix_spawnp(&pid, run.qemu.c_str(), &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    r.error = "cannot start " + run.qemu;
    ::close(sensor_listen);
    ::close(host_listen);
    return r;
  }
  r.started = true;
  const int sensor_fd = accept_within(sensor_listen, 10000);
  const int host_fd = accept_within(host_listen, 10000);
  if (sensor_fd < 0 || host_fd < 0) {
    r.error = "QEMU did not connect its UARTs";
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    for (int fd : {sensor_fd, host_fd, sensor_listen, host_listen})
      if (fd >= 0) ::close(fd);
    return r;
  }
  const auto deadline = t0 + std::chrono::seconds(run.timeout_s);
  uint8_t buf[4096];
  // Nothing is sent before the image's first bytes (its start delimiter and hello, sent once its
  // UARTs are up): QEMU's STM32F2xx USART drops what arrives before it is enabled, so a Start
  // sent at once was lost now and then under load (docs/firmware.md). The MPS2 UART holds it.
  while (r.host_output.empty() && std::chrono::steady_clock::now() < deadline) {
    pollfd p{host_fd, POLLIN, 0};
    if (::poll(&p, 1, 200) == 1) {
      const ssize_t n = ::recv(host_fd, buf, sizeof buf, 0);
      if (n <= 0) break;  // QEMU exited and closed the socket: the loop below reports it
      r.host_output.insert(r.host_output.end(), buf, buf + n);
    }
  }
  std::thread feeder(
      [&] { write_all(sensor_fd, run.sensor_bytes.data(), run.sensor_bytes.size()); });
  if (run.host_delay_ms > 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(run.host_delay_ms));
  write_all(host_fd, run.host_bytes.data(), run.host_bytes.size());
  for (;;) {
    pollfd p{host_fd, POLLIN, 0};
    const int left_ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                             deadline - std::chrono::steady_clock::now())
                                             .count());
    if (left_ms <= 0) {
      r.timed_out = true;
      break;
    }
    if (::poll(&p, 1, left_ms < 200 ? left_ms : 200) == 1) {
      const ssize_t n = ::recv(host_fd, buf, sizeof buf, 0);
      if (n <= 0) break;  // QEMU exited and closed the socket
      r.host_output.insert(r.host_output.end(), buf, buf + n);
    }
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {  // drain what is left, then stop
      for (ssize_t n; (n = ::recv(host_fd, buf, sizeof buf, MSG_DONTWAIT)) > 0;) {
        r.host_output.insert(r.host_output.end(), buf, buf + n);
      }
      r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      pid = 0;
      break;
    }
  }
  if (pid != 0) {
    if (r.timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  ::shutdown(sensor_fd, SHUT_RDWR);
  feeder.join();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int fd : {sensor_fd, host_fd, sensor_listen, host_listen}) ::close(fd);
  ::unlink(sensor_path.c_str());
  ::unlink(host_path.c_str());
  return r;
}

}  // namespace suitkf::simrun
