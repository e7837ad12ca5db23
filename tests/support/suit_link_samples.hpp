// Suit-link messages shared by the protocol unit tests, the fuzz targets and their seed generator:
// equality over the member `type` names, and a set of valid messages (every type, every command
// code, pose frames of 0, 23 and the most segments, with extreme values and zero bytes for COBS).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::test_support {

inline bool same_message(const protocol::Message& a, const protocol::Message& b) {
  using protocol::MessageType;
  if (a.type != b.type) return false;
  switch (a.type) {
    case MessageType::kDeviceHello:
      return a.hello == b.hello;
    case MessageType::kPoseFrame:
      return a.pose == b.pose;
    case MessageType::kDiagnostics:
      return a.diagnostics == b.diagnostics;
    case MessageType::kCalibrationChunk:
      return a.calibration == b.calibration;
    case MessageType::kCommand:
      return a.command == b.command;
    case MessageType::kAck:
      return a.ack == b.ack;
  }
  return false;
}

inline protocol::Message pose_message(uint32_t sequence, uint8_t segments = 23) {
  using namespace protocol;
  Message m;
  m.type = MessageType::kPoseFrame;
  PoseFrame& p = m.pose;
  p.sequence = sequence;
  p.timestamp_us = 0x0123456789ABCDEFull + sequence;
  p.root_position_mm[0] = -1234567;
  p.root_position_mm[1] = 987;
  p.root_position_mm[2] = INT32_MIN;
  p.flags = kPoseRootPositionValid;
  p.segment_count = segments;
  for (uint8_t i = 0; i < segments; ++i) {
    p.segments[i].q_world_segment_q14[0] = static_cast<int16_t>(kQ14One - i);
    p.segments[i].q_world_segment_q14[1] = static_cast<int16_t>(-i * 100);
    p.segments[i].q_world_segment_q14[2] = (i == 0) ? INT16_MIN : 0;  // zeros exercise COBS
    p.segments[i].q_world_segment_q14[3] = static_cast<int16_t>(i * 7);
    p.segments[i].status = static_cast<SegmentStatus>(i % kSegmentStatusCount);
  }
  return m;
}

inline std::vector<protocol::Message> sample_messages() {
  using namespace protocol;
  std::vector<Message> all;
  Message hello;
  hello.type = MessageType::kDeviceHello;
  hello.hello = {1, 2, 300, 0x0405, {}, 0xDEADBEEF, 23, 240};
  std::memcpy(hello.hello.board_name, "stm32f405", 9);
  all.push_back(hello);
  all.push_back(pose_message(7));
  all.push_back(pose_message(8, 0));
  all.push_back(pose_message(9, kMaxSegments));
  Message diag;
  diag.type = MessageType::kDiagnostics;
  diag.diagnostics = {0xFFFFFFFFFFull, 23987, 12, 34, 410, 655, 3, 1};
  all.push_back(diag);
  // A calibration record's first and last chunks (the last shorter), zeros among the bytes.
  for (const uint16_t offset : {uint16_t{0}, uint16_t{896}}) {
    Message chunk;
    chunk.type = MessageType::kCalibrationChunk;
    chunk.calibration.offset = offset;
    chunk.calibration.total = 936;
    chunk.calibration.size = static_cast<uint8_t>(offset == 0 ? kCalibrationChunkCapacity : 40);
    for (size_t i = 0; i < chunk.calibration.size; ++i)
      chunk.calibration.bytes[i] = static_cast<uint8_t>(i % 3 == 0 ? 0 : 0xA0 + i);
    all.push_back(chunk);
  }
  const Command commands[] = {
      {1, CommandCode::kStart},
      {2, CommandCode::kStop},
      {3, CommandCode::kSetUncertainty, 5, 0.005f},
      {4, CommandCode::kSetConstraintWeight, kAllSegments, 2.5f},
      {5, CommandCode::kCalibrateMounting, 0, 0.0f, CalibrationPose::kTPose},
      {0xFFFF, CommandCode::kRebootToBootloader, 0, 0.0f, CalibrationPose::kNPose,
       kBootloaderMagic},
      {7, CommandCode::kSetFacing, 0, -2.25f},
  };
  for (const Command& c : commands) {
    Message m;
    m.type = MessageType::kCommand;
    m.command = c;
    all.push_back(m);
  }
  Message axis;
  axis.type = MessageType::kCommand;
  axis.command.token = 6;
  axis.command.code = CommandCode::kSetJointAxis;
  axis.command.segment = 16;
  axis.command.axis = 1;
  axis.command.vector[0] = 0.6f;
  axis.command.vector[2] = -0.8f;
  all.push_back(axis);
  Message mounting;
  mounting.type = MessageType::kCommand;
  mounting.command.token = 8;
  mounting.command.code = CommandCode::kSetMounting;
  mounting.command.segment = 22;
  mounting.command.quaternion[0] = 0.6f;
  mounting.command.quaternion[3] = -0.8f;
  all.push_back(mounting);
  Message ack;
  ack.type = MessageType::kAck;
  ack.ack = {0xBEEF, CommandCode::kCalibrateMounting, AckResult::kFailed};
  all.push_back(ack);
  return all;
}

}  // namespace suitkf::test_support
