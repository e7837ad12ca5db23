// One controller's link on the host: reads its byte stream, logs every wire frame as received,
// decodes it, keeps the live figures (rate, missed frames, latency, stale segments), sends
// commands and matches their acknowledgements. Transport-agnostic: any hal::BytePort (USB bulk,
// HID, CDC-ACM, UART, TCP).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <utility>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/logger/wire_frame_splitter.hpp"
#include "suitkf/protocol/calibration_reassembly.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::logger {

struct SessionStats {
  uint64_t bytes = 0;
  uint64_t frames = 0;  // good wire frames of any type
  uint64_t poses = 0;
  uint64_t missed_poses = 0;    // from sequence gaps
  uint64_t bad_frames = 0;      // CRC, COBS, length errors (logged raw all the same)
  uint64_t restarts = 0;        // the pose sequence went backwards
  uint32_t first_sequence = 0;  // of this connection's first pose (valid once poses > 0)
  double rate_hz = 0;           // pose frames per second over the last second
  // Host receive time minus device timestamp, minus its smallest value so far: how much later
  // than the best case this frame arrived (a lower bound of the true latency's jitter part).
  double latency_excess_ms = 0;
  int stale_segments = 0;  // in the last pose: segments not fused fresh
  bool has_hello = false;
  protocol::DeviceHello hello;
  bool has_diagnostics = false;
  protocol::Diagnostics diagnostics;
};

class LinkSession {
 public:
  // `log` may be null (no logging); `source` tags this suit's records in a shared log.
  LinkSession(hal::BytePort& port, log::LogWriter* log, uint8_t source);

  // Reads what arrived within timeout_ms and processes it. kOk also when nothing arrived
  // (kTimeout is absorbed); kDisconnected and other transport errors are returned. A failed log
  // write returns kIoError with log_error() set: the caller must stop, loudly.
  hal::IoStatus poll(uint32_t timeout_ms);
  // Encodes and sends one command; its token is chosen here and returned in *token.
  hal::IoStatus send(protocol::Command command, uint16_t* token);
  // Polls until the Ack for `token` arrives (kOk with *result) or timeout_ms passes (kTimeout).
  hal::IoStatus await_ack(uint16_t token, uint32_t timeout_ms, protocol::AckResult* result);

  // Called with every pose frame as it is decoded (poll and await_ack alike), for a caller that
  // needs each one and not only the last.
  void set_pose_sink(std::function<void(const protocol::PoseFrame&)> sink) {
    pose_sink_ = std::move(sink);
  }
  // Called with every Ack as it is decoded, in stream order with the poses.
  void set_ack_sink(std::function<void(const protocol::Ack&)> sink) { ack_sink_ = std::move(sink); }

  const SessionStats& stats() const { return stats_; }
  const std::string& log_error() const { return log_error_; }
  // The last decoded pose (valid once stats().poses > 0).
  const protocol::PoseFrame& last_pose() const { return last_pose_; }
  // The device's calibration report: complete() once a whole record has arrived (since
  // firmware 0.4, after Start and after every calibration change).
  const protocol::CalibrationReassembly& calibration() const { return calibration_; }
  // One status line: "240.0 Hz  12345 frames  0 missed  latency +0.4 ms  0 stale".
  std::string status_line() const;

 private:
  void on_frame(const uint8_t* frame, size_t size, uint64_t now_us);
  void on_pose(const protocol::PoseFrame& pose, uint64_t now_us);

  hal::BytePort& port_;
  log::LogWriter* log_;
  uint8_t source_;
  WireFrameSplitter splitter_;
  SessionStats stats_;
  protocol::Message message_;
  protocol::PoseFrame last_pose_;
  bool have_offset_ = false;
  int64_t min_offset_us_ = 0;
  std::deque<uint64_t> recent_pose_times_us_;
  uint16_t next_token_ = 1;
  bool ack_seen_ = false;
  protocol::Ack last_ack_;
  protocol::CalibrationReassembly calibration_;
  std::function<void(const protocol::PoseFrame&)> pose_sink_;
  std::function<void(const protocol::Ack&)> ack_sink_;
  std::string log_error_;
};

}  // namespace suitkf::logger
