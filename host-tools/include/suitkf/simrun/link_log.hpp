// The host side of a simulated run, through the same code as `suitkf log`: a LinkSession on a
// BytePort between the host and the board, logging every wire frame into a LogWriter, and the
// log read back (read_log, decode_pose_stream) as the record of what the device sent, so that
// the log accounts for every frame (sequence gaps are missed frames).
//
// The board runs to completion on prepared bytes (QEMU or the host build), so the port is a
// replay: the commands the session sends are kept for the board (commands_for_device), and the
// board's output is served to the session afterwards, in UART-sized reads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/logger/link_session.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::simrun {

class ReplayPort final : public hal::BytePort {
 public:
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;

  const std::vector<uint8_t>& written() const { return written_; }
  void serve(std::vector<uint8_t> bytes);
  bool drained() const { return pos_ >= served_.size(); }

 private:
  std::vector<uint8_t> written_, served_;
  size_t pos_ = 0;
};

struct LoggedRun {
  log::PoseStream stream;  // from the log, read back
  log::ReadReport read_report;
  logger::SessionStats session;     // the live session's figures
  std::vector<protocol::Ack> acks;  // every Ack in the log, in order
};

// The host's side before the run: opens the log, writes a host event naming the run, and sends
// the commands (Start first) through a session; their wire bytes are in port.written().
class SimLink {
 public:
  bool open(const std::string& log_path, const std::string& event, std::string* error);
  bool send(protocol::Command command, uint16_t* token, std::string* error);
  const std::vector<uint8_t>& commands_for_device() const { return port_.written(); }
  // Feeds the board's output through the session into the log, closes it and reads it back.
  bool finish(const std::vector<uint8_t>& device_bytes, LoggedRun* out, std::string* error);

 private:
  std::string path_;
  ReplayPort port_;
  log::LogWriter writer_;
  logger::LinkSession session_{port_, &writer_, 0};
};

}  // namespace suitkf::simrun
