#include "suitkf/log/pose_stream.hpp"

#include "suitkf/protocol/calibration_reassembly.hpp"

namespace suitkf::log {
namespace {

// Sequence numbers wrap at 2^32; a step of more than half the range backwards is a restart.
void account_sequence(PoseStream& s, uint32_t seq) {
  if (s.poses.empty()) return;
  const uint32_t prev = s.poses.back().pose.sequence;
  const uint32_t step = seq - prev;
  if (step == 1) return;
  if (step == 0) {
    ++s.duplicate_frames;
  } else if (step < 0x80000000u) {
    s.gaps.push_back({prev + 1, step - 1});
    s.missed_frames += step - 1;
  } else {
    ++s.restarts;
  }
}

}  // namespace

PoseStream decode_pose_stream(const std::vector<Record>& records, uint8_t source) {
  PoseStream s;
  protocol::Message m;
  protocol::CalibrationReassembly calibration;
  for (const Record& r : records) {
    if (r.type != RecordType::kLinkFrame || r.source != source) continue;
    if (protocol::decode_cobs_frame(protocol::ConstByteSpan(r.payload.data(), r.payload.size()),
                                    m) != protocol::Status::kOk) {
      ++s.undecodable;
      continue;
    }
    switch (m.type) {
      case protocol::MessageType::kDeviceHello:
        s.has_hello = true;
        s.hello = m.hello;
        break;
      case protocol::MessageType::kPoseFrame: {
        const uint32_t seq = m.pose.sequence;
        const bool duplicate = !s.poses.empty() && s.poses.back().pose.sequence == seq;
        account_sequence(s, seq);
        if (!duplicate) s.poses.push_back({r.host_time_us, m.pose});
        break;
      }
      case protocol::MessageType::kDiagnostics:
        s.diagnostics.push_back(m.diagnostics);
        break;
      case protocol::MessageType::kCalibrationChunk:
        if (calibration.add(m.calibration))
          s.calibrations.emplace_back(calibration.record(),
                                      calibration.record() + calibration.record_size());
        break;
      case protocol::MessageType::kCommand:
      case protocol::MessageType::kAck:
        break;
    }
  }
  return s;
}

std::string describe(const PoseStream& s) {
  return std::to_string(s.poses.size()) + " frames, " + std::to_string(s.gaps.size()) + " gaps (" +
         std::to_string(s.missed_frames) + " missed), " + std::to_string(s.duplicate_frames) +
         " duplicates, " + std::to_string(s.restarts) + " restarts, " +
         std::to_string(s.undecodable) + " undecodable";
}

}  // namespace suitkf::log
