// The suit-link messages of one suit in a log, decoded, with the accounting of which pose frames
// the device sent and the host never received (from the frames' sequence numbers).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/log/log_format.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::log {

struct TimedPose {
  uint64_t host_time_us = 0;
  protocol::PoseFrame pose;
};

// Frames [first, first + count) were sent by the device (their neighbours' numbers say so) but
// are not in the log.
struct SequenceGap {
  uint32_t first = 0;
  uint32_t count = 0;
};

struct PoseStream {
  bool has_hello = false;
  protocol::DeviceHello hello;  // the last one seen
  std::vector<TimedPose> poses;
  std::vector<protocol::Diagnostics> diagnostics;
  // Every calibration record the device reported whole (its bytes, not yet checked: the record's
  // own decoder checks its CRC and topology), in order; the last is the one the stream ended on.
  std::vector<std::vector<uint8_t>> calibrations;
  std::vector<SequenceGap> gaps;
  uint64_t missed_frames = 0;     // sum of the gaps' counts
  uint64_t duplicate_frames = 0;  // a sequence number seen twice in a row (dropped from poses)
  uint64_t restarts = 0;          // the sequence went backwards: the device rebooted
  uint64_t undecodable = 0;       // link-frame records that did not decode (a CRC-good log record
                                  // holding a bad frame: logged raw, as received)
};

// The messages of records from `source`, in file order.
PoseStream decode_pose_stream(const std::vector<Record>& records, uint8_t source);

// "1234 frames, 2 gaps (3 missed), 0 duplicates, 0 restarts"
std::string describe(const PoseStream& stream);

}  // namespace suitkf::log
