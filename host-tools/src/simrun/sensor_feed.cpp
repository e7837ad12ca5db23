#include "suitkf/simrun/sensor_feed.hpp"

#include <chrono>

namespace suitkf::simrun {
namespace {

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC, the board's clock

}  // namespace

bool SensorFeed::listen(std::string* error) {
  if (listener_.listen("127.0.0.1", 0) != hal::IoStatus::kOk) {
    *error = "cannot listen on a loopback port for the sensor stream";
    return false;
  }
  return true;
}

void SensorFeed::start(FrameSource source, const FeedOptions& options) {
  stop_ = false;
  ended_ = false;
  thread_ = std::thread([this, source = std::move(source), options] { run(source, options); });
}

void SensorFeed::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void SensorFeed::finish() {
  while (!ended_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  stop();
}

void SensorFeed::run(FrameSource source, FeedOptions o) {
  linux_tcp::TcpStream board;
  const auto accept_end = Clock::now() + std::chrono::milliseconds(o.accept_timeout_ms);
  while (!stop_ && Clock::now() < accept_end &&
         listener_.accept(&board, 50) != hal::IoStatus::kOk) {
  }
  if (!board.is_open()) {
    if (!stop_) stats_.error = "the board never connected to the sensor stream";
    ended_ = true;
    return;
  }
  const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
  const Clock::time_point t0 = Clock::now();
  std::vector<uint8_t> bytes;
  for (uint64_t k = 0; !stop_; ++k) {
    bytes.clear();
    if (!source(k, &bytes)) break;
    if (k >= static_cast<uint64_t>(o.lead_frames)) {
      const Clock::time_point due =
          t0 + std::chrono::duration_cast<Clock::duration>(period * double(k - o.lead_frames));
      std::this_thread::sleep_until(due);
      const double late_ms = std::chrono::duration<double, std::milli>(Clock::now() - due).count();
      if (late_ms > period.count() * 1e3) ++stats_.late_frames;
      if (late_ms > stats_.max_late_ms) stats_.max_late_ms = late_ms;
    }
    // A board that is not reading yet (waiting for Start) fills the socket: wait for it.
    hal::IoResult w{hal::IoStatus::kOk, 0};
    for (size_t done = 0; !stop_ && done < bytes.size();) {
      w = board.write(bytes.data() + done, bytes.size() - done, 200);
      done += w.bytes;
      if (w.status != hal::IoStatus::kOk && w.status != hal::IoStatus::kTimeout) break;
    }
    if (w.status != hal::IoStatus::kOk) {
      if (!stop_) {
        stats_.error = std::string("the sensor stream broke at frame ") + std::to_string(k) + ": " +
                       hal::to_string(w.status);
      }
      break;
    }
    stats_.bytes += bytes.size();
    stats_.frames = k + 1;
    frames_sent_ = k + 1;
  }
  ended_ = true;
  uint8_t sink[256];  // hold the stream open until the board has gone
  while (o.hold_open && !stop_ &&
         board.read(sink, sizeof sink, 50).status != hal::IoStatus::kDisconnected) {
  }
}

}  // namespace suitkf::simrun
