// A simulated sensor bus served over TCP, as suitkf-linux-board --sensors-tcp HOST:PORT reads
// it: the feed listens on a free loopback port, takes the board's connection, and writes one
// frame's bytes (every sensor's message of one sampling instant) per period of the sensors' rate,
// on absolute deadlines of the monotonic clock, so that a late write does not shift the later
// ones. `lead_frames` are written at once on connection: a board that starts reading a little late
// then still finds every instant's samples waiting (the boards wait for Start before sampling).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "suitkf/linux/tcp/tcp_listener.hpp"

namespace suitkf::simrun {

// Frame k's bytes into *out; false when there are no more frames.
using FrameSource = std::function<bool(uint64_t frame, std::vector<uint8_t>* out)>;

struct FeedOptions {
  double rate_hz = 100;
  int lead_frames = 0;
  int accept_timeout_ms = 10000;
  bool hold_open = true;  // after the last frame, keep the socket until the board leaves
};

struct FeedStats {
  uint64_t frames = 0, bytes = 0;
  uint64_t late_frames = 0;  // written more than one period after their deadline
  double max_late_ms = 0;
  std::string error;  // empty unless the board never came or the stream broke
};

class SensorFeed {
 public:
  SensorFeed() = default;
  SensorFeed(const SensorFeed&) = delete;
  SensorFeed& operator=(const SensorFeed&) = delete;
  ~SensorFeed() { stop(); }

  bool listen(std::string* error);  // on 127.0.0.1, a port the kernel picks
  uint16_t port() const { return listener_.port(); }
  void start(FrameSource source, const FeedOptions& options);
  // Ends the stream (if still running) and joins the thread; the stats are final after it.
  void stop();
  // Blocks until the source has run out (or the stream broke), then the same as stop().
  void finish();
  const FeedStats& stats() const { return stats_; }
  uint64_t frames_sent() const { return frames_sent_; }
  bool ended() const { return ended_; }  // the source ran out, or the stream broke or never began

 private:
  void run(FrameSource source, FeedOptions options);

  linux_tcp::TcpListener listener_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, ended_{false};
  std::atomic<uint64_t> frames_sent_{0};
  FeedStats stats_;
};

}  // namespace suitkf::simrun
