#include "suitkf/logger/link_session.hpp"

#include <chrono>
#include <cstdio>

namespace suitkf::logger {
namespace {

uint64_t steady_us() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

LinkSession::LinkSession(hal::BytePort& port, log::LogWriter* log, uint8_t source)
    : port_(port), log_(log), source_(source) {}

hal::IoStatus LinkSession::poll(uint32_t timeout_ms) {
  uint8_t buf[4096];
  const hal::IoResult r = port_.read(buf, sizeof(buf), timeout_ms);
  if (r.status == hal::IoStatus::kTimeout) return hal::IoStatus::kOk;
  if (!r.ok()) return r.status;
  stats_.bytes += r.bytes;
  const uint64_t now = steady_us();
  splitter_.push(buf, r.bytes, [&](const uint8_t* f, size_t n) { on_frame(f, n, now); });
  return log_error_.empty() ? hal::IoStatus::kOk : hal::IoStatus::kIoError;
}

void LinkSession::on_frame(const uint8_t* frame, size_t size, uint64_t now_us) {
  if (log_ != nullptr && log_error_.empty()) {
    // Logged before decoding, as received: a frame that fails here is still evidence.
    log_->append_link_frame(source_, log::unix_time_us(), frame, size, &log_error_);
  }
  if (protocol::decode_cobs_frame(protocol::ConstByteSpan(frame, size), message_) !=
      protocol::Status::kOk) {
    ++stats_.bad_frames;
    return;
  }
  ++stats_.frames;
  switch (message_.type) {
    case protocol::MessageType::kDeviceHello:
      stats_.has_hello = true;
      stats_.hello = message_.hello;
      break;
    case protocol::MessageType::kPoseFrame:
      on_pose(message_.pose, now_us);
      break;
    case protocol::MessageType::kDiagnostics:
      stats_.has_diagnostics = true;
      stats_.diagnostics = message_.diagnostics;
      break;
    case protocol::MessageType::kCalibrationChunk:
      calibration_.add(message_.calibration);
      break;
    case protocol::MessageType::kAck:
      ack_seen_ = true;
      last_ack_ = message_.ack;
      if (ack_sink_) ack_sink_(message_.ack);
      break;
    case protocol::MessageType::kCommand:
      break;  // a controller does not send commands; counted as a frame, ignored
  }
}

void LinkSession::on_pose(const protocol::PoseFrame& pose, uint64_t now_us) {
  if (stats_.poses > 0) {
    const uint32_t step = pose.sequence - last_pose_.sequence;
    if (step >= 0x80000000u) {
      ++stats_.restarts;
      have_offset_ = false;  // a rebooted device has a new clock
    } else if (step > 1) {
      stats_.missed_poses += step - 1;
    }
  } else {
    stats_.first_sequence = pose.sequence;
  }
  ++stats_.poses;
  last_pose_ = pose;
  if (pose_sink_) pose_sink_(pose);
  const int64_t offset = static_cast<int64_t>(now_us) - static_cast<int64_t>(pose.timestamp_us);
  if (!have_offset_ || offset < min_offset_us_) {
    min_offset_us_ = offset;
    have_offset_ = true;
  }
  stats_.latency_excess_ms = (offset - min_offset_us_) / 1000.0;
  int stale = 0;
  for (int i = 0; i < pose.segment_count; ++i) {
    stale += pose.segments[i].status != protocol::SegmentStatus::kFresh ? 1 : 0;
  }
  stats_.stale_segments = stale;
  recent_pose_times_us_.push_back(now_us);
  while (!recent_pose_times_us_.empty() && now_us - recent_pose_times_us_.front() > 1000000) {
    recent_pose_times_us_.pop_front();
  }
  stats_.rate_hz = static_cast<double>(recent_pose_times_us_.size());
}

hal::IoStatus LinkSession::send(protocol::Command command, uint16_t* token) {
  command.token = next_token_++;
  if (next_token_ == 0) next_token_ = 1;
  uint8_t wire[protocol::kMaxWireFrameSize];
  const protocol::EncodeResult e = protocol::encode_payload(command, protocol::ByteSpan(wire));
  if (e.status != protocol::Status::kOk) return hal::IoStatus::kInvalidArgument;
  const hal::IoResult w = port_.write(wire, e.size, 200);
  if (token != nullptr) *token = command.token;
  return w.status;
}

hal::IoStatus LinkSession::await_ack(uint16_t token, uint32_t timeout_ms,
                                     protocol::AckResult* result) {
  const uint64_t deadline = steady_us() + static_cast<uint64_t>(timeout_ms) * 1000;
  for (;;) {
    if (ack_seen_ && last_ack_.token == token) {
      ack_seen_ = false;
      if (result != nullptr) *result = last_ack_.result;
      return hal::IoStatus::kOk;
    }
    const uint64_t now = steady_us();
    if (now >= deadline) return hal::IoStatus::kTimeout;
    const hal::IoStatus s = poll(static_cast<uint32_t>((deadline - now + 999) / 1000));
    if (s != hal::IoStatus::kOk) return s;
  }
}

std::string LinkSession::status_line() const {
  char line[160];
  std::snprintf(line, sizeof(line),
                "%6.1f Hz  %llu frames  %llu missed  %llu bad  latency +%.1f ms  %d stale",
                stats_.rate_hz, static_cast<unsigned long long>(stats_.poses),
                static_cast<unsigned long long>(stats_.missed_poses),
                static_cast<unsigned long long>(stats_.bad_frames), stats_.latency_excess_ms,
                stats_.stale_segments);
  return line;
}

}  // namespace suitkf::logger
