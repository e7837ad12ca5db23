#include "suitkf/simrun/link_log.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace suitkf::simrun {
namespace {

constexpr size_t kReadChunk = 512;  // what one read of a UART at speed returns, about

std::vector<protocol::Ack> acks_in(const std::vector<log::Record>& records) {
  std::vector<protocol::Ack> out;
  protocol::Message m;
  for (const log::Record& r : records) {
    if (r.type != log::RecordType::kLinkFrame) continue;
    if (protocol::decode_cobs_frame(protocol::ConstByteSpan(r.payload.data(), r.payload.size()),
                                    m) == protocol::Status::kOk &&
        m.type == protocol::MessageType::kAck) {
      out.push_back(m.ack);
    }
  }
  return out;
}

}  // namespace

hal::IoResult ReplayPort::read(uint8_t* dst, size_t capacity, uint32_t) {
  if (pos_ >= served_.size()) return {hal::IoStatus::kTimeout, 0};
  const size_t n = std::min({capacity, kReadChunk, served_.size() - pos_});
  std::memcpy(dst, served_.data() + pos_, n);
  pos_ += n;
  return {hal::IoStatus::kOk, n};
}

hal::IoResult ReplayPort::write(const uint8_t* src, size_t size, uint32_t) {
  written_.insert(written_.end(), src, src + size);
  return {hal::IoStatus::kOk, size};
}

void ReplayPort::serve(std::vector<uint8_t> bytes) {
  served_ = std::move(bytes);
  pos_ = 0;
}

bool SimLink::open(const std::string& log_path, const std::string& event, std::string* error) {
  path_ = log_path;
  // A fresh log: the writer appends to an existing one, and this run's figures come from it.
  std::remove(log_path.c_str());
  log::WriterOptions options;
  options.sync_interval_ms = 1000;
  if (!writer_.open(log_path, options, error)) return false;
  return writer_.append_event(0, log::unix_time_us(), event, error);
}

bool SimLink::send(protocol::Command command, uint16_t* token, std::string* error) {
  if (session_.send(command, token) != hal::IoStatus::kOk) {
    *error = "cannot encode a command";
    return false;
  }
  return true;
}

bool SimLink::finish(const std::vector<uint8_t>& device_bytes, LoggedRun* out, std::string* error) {
  port_.serve(device_bytes);
  while (!port_.drained()) {
    const hal::IoStatus s = session_.poll(0);
    if (s != hal::IoStatus::kOk) {
      *error = session_.log_error().empty() ? std::string("link: ") + hal::to_string(s)
                                            : "log: " + session_.log_error();
      return false;
    }
  }
  const std::string end_event = "suitkf sim: the board's run ended; " +
                                std::to_string(session_.stats().poses) + " pose frames";
  if (!writer_.append_event(0, log::unix_time_us(), end_event, error) || !writer_.close(error)) {
    return false;
  }
  const log::ReadResult read = log::read_log(path_);
  if (!read.ok()) {
    *error = read.error;
    return false;
  }
  out->stream = log::decode_pose_stream(read.records, 0);
  out->read_report = read.report;
  out->session = session_.stats();
  out->acks = acks_in(read.records);
  return true;
}

}  // namespace suitkf::simrun
