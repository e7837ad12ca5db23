#include "suitkf/simrun/linux_board.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "suitkf/linux/tcp/tcp_listener.hpp"
#include "suitkf/linux/tcp/tcp_stream.hpp"
#include "suitkf/simrun/sensor_feed.hpp"
#include "suitkf/simrun/subprocess.hpp"

namespace suitkf::simrun {
namespace {

using Clock = std::chrono::steady_clock;

// 250 ms of samples ahead: the board reads none before Start, and then finds each instant's
// waiting even when this process is scheduled late (a stale sample would change the output).
constexpr int kLeadFrames = 25;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The sensor bytes cut at the frame ends (everything after the last end is one more chunk).
std::vector<std::vector<uint8_t>> split_frames(const std::vector<uint8_t>& bytes,
                                               const std::vector<size_t>& ends) {
  std::vector<std::vector<uint8_t>> out;
  size_t begin = 0;
  for (size_t end : ends) {
    if (end < begin || end > bytes.size()) break;
    out.emplace_back(bytes.begin() + long(begin), bytes.begin() + long(end));
    begin = end;
  }
  if (begin < bytes.size()) out.emplace_back(bytes.begin() + long(begin), bytes.end());
  return out;
}

// Connects to the board's host port while the board starts (it binds the port after its
// sensor stream is up).
bool connect_host(Subprocess& board, uint16_t port, linux_tcp::TcpStream* link) {
  const Clock::time_point t0 = Clock::now();
  while (seconds_since(t0) < 10 && board.running()) {
    if (link->connect("127.0.0.1", port, 100) == hal::IoStatus::kOk) return true;
    board.wait(50);
  }
  return false;
}

}  // namespace

uint16_t free_loopback_port() {
  linux_tcp::TcpListener probe;
  if (probe.listen("127.0.0.1", 0) != hal::IoStatus::kOk) return 0;
  return probe.port();
}

std::vector<std::string> linux_board_argv(const std::string& program, uint16_t sensors_port,
                                          uint16_t host_port, double rate_hz, uint32_t frames,
                                          int priority) {
  std::vector<std::string> argv = {program,
                                   "--sensors-tcp",
                                   "127.0.0.1:" + std::to_string(sensors_port),
                                   "--host-tcp",
                                   std::to_string(host_port),
                                   "--rate",
                                   std::to_string(static_cast<int>(std::lround(rate_hz)))};
  if (frames > 0) {
    argv.push_back("--frames");
    argv.push_back(std::to_string(frames));
  }
  if (priority > 0) {
    argv.push_back("--priority");
    argv.push_back(std::to_string(priority));
  }
  return argv;
}

BoardRun run_on_linux(const BoardInfo&, const BoardRunOptions& o,
                      const std::vector<uint8_t>& sensor_bytes,
                      const std::vector<uint8_t>& host_bytes) {
  BoardRun out;
  if (o.elf.empty() || ::access(o.elf.c_str(), X_OK) != 0) {
    out.error = "no suitkf-linux-board program '" + o.elf +
                "' (build the suitkf-linux-board target, or give --elf)";
    return out;
  }
  const Clock::time_point t0 = Clock::now();
  const std::vector<std::vector<uint8_t>> frames = split_frames(sensor_bytes, o.sensor_frame_ends);
  SensorFeed feed;
  if (!feed.listen(&out.error)) return out;
  FeedOptions feed_options;
  feed_options.rate_hz = o.rate_hz;
  feed_options.lead_frames = kLeadFrames;
  feed.start(
      [&frames](uint64_t k, std::vector<uint8_t>* bytes) {
        if (k >= frames.size()) return false;
        *bytes = frames[k];
        return true;
      },
      feed_options);

  const std::string dir = o.work_dir.empty() ? "/tmp" : o.work_dir;
  const std::string console = dir + "/linux-board-" + std::to_string(::getpid()) + ".txt";
  Subprocess board;
  linux_tcp::TcpStream link;
  // The host port is picked free and bound by the board a moment later: another process may
  // take it in between, so a board that fails at start is tried again on another port.
  for (int attempt = 0; attempt < 3 && !link.is_open(); ++attempt) {
    const uint16_t port = free_loopback_port();
    if (!board.start(linux_board_argv(o.elf, feed.port(), port, o.rate_hz, o.frames, o.priority),
                     console, &out.error)) {
      return out;
    }
    if (!connect_host(board, port, &link)) {
      board.signal(SIGKILL);
      board.wait(2000);
    }
  }
  if (!link.is_open()) {
    out.console = board.output();
    out.error = "cannot reach the board's host link: " + out.console;
    feed.stop();
    return out;
  }
  // Start only once the lead is in the board's socket: an instant before the first sample
  // would be predicted from nothing, and the output would no longer be the host board's.
  const uint64_t lead = std::min<uint64_t>(kLeadFrames, frames.size());
  while (feed.frames_sent() < lead && !feed.ended() && seconds_since(t0) < 10) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!host_bytes.empty() &&
      link.write(host_bytes.data(), host_bytes.size(), 1000).status != hal::IoStatus::kOk) {
    out.error = "cannot send the host's commands to the board";
  }
  // Everything the board sends until it has run its frames and closed the link.
  uint8_t chunk[4096];
  while (out.error.empty()) {
    const hal::IoResult r = link.read(chunk, sizeof chunk, 100);
    out.device_bytes.insert(out.device_bytes.end(), chunk, chunk + r.bytes);
    if (r.status == hal::IoStatus::kDisconnected) break;
    if (r.status == hal::IoStatus::kTimeout && board.wait(0)) break;
    if (r.status != hal::IoStatus::kOk && r.status != hal::IoStatus::kTimeout) {
      out.error = std::string("the board's host link: ") + hal::to_string(r.status);
    } else if (seconds_since(t0) > o.timeout_s) {
      out.error = "the board did not finish within " + std::to_string(o.timeout_s) + " s";
    }
  }
  link.close();
  if (!board.wait(5000)) {
    board.signal(SIGTERM);
    board.wait(3000);
  }
  feed.stop();
  out.console = board.output();
  out.exit_status = board.exit_info().status;
  out.wall_s = seconds_since(t0);
  if (out.error.empty() && out.exit_status != 0) {
    out.error = "suitkf-linux-board exited with status " + std::to_string(out.exit_status) + ": " +
                out.console;
  }
  // The board leaves when its frames are done: a feed cut short after that is no failure.
  if (!feed.stats().error.empty()) out.console += "sensor feed: " + feed.stats().error + "\n";
  ::unlink(console.c_str());
  return out;
}

}  // namespace suitkf::simrun
