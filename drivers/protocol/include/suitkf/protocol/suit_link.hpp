// The suit link: the messages between the suit controller and the host, one definition for both
// ends (docs/protocol.md describes the same bytes in tables).
//
// A frame on the wire is COBS(header | payload | CRC-32C) followed by one 0x00:
//   header  = protocol version (u8), message type (u8), payload length (u16)
//   CRC-32C = over header and payload, little-endian u32
// Every multi-byte field is little-endian; the structs below are the in-memory form and are
// serialised field by field (no memcpy of structs, so padding and host endianness do not matter).
//
// Decoding checks, in order, and reports the first failure with its own Status: COBS framing,
// frame too long or too short, CRC, version, type, payload length, field ranges. The envelope
// (COBS, the 4-byte header, CRC-32C) never changes between protocol versions, so a receiver can
// always tell "another version" from "corrupted".
//
// Freestanding C++17: no heap, no exceptions, no RTTI, no I/O. Every read is bounds-checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "suitkf/protocol/cobs.hpp"
#include "suitkf/protocol/crc.hpp"
#include "suitkf/protocol/span.hpp"

namespace suitkf::protocol {

// ---------------------------------------------------------------------------------------------
// Status

enum class Status : uint8_t {
  kOk = 0,
  kOutputTooSmall,      // the caller's output buffer cannot hold the frame
  kCobsZeroInFrame,     // a 0x00 byte inside a COBS frame (0x00 only delimits frames)
  kCobsTruncated,       // a COBS code byte announces more bytes than the frame holds
  kFrameTooLong,        // more bytes before the next 0x00 than the largest valid frame
  kFrameTooShort,       // fewer bytes than a header and a CRC
  kBadCrc,              // the CRC-32C does not match the header and payload
  kUnsupportedVersion,  // the header's protocol version is not kProtocolVersion
  kUnknownType,         // the header's message type is not one this version defines
  kBadLength,           // the payload length disagrees with the frame or with the message type
  kBadField,            // a field is out of range (segment count, enum value, flag, NaN, magic)
};

inline constexpr size_t kStatusCount = static_cast<size_t>(Status::kBadField) + 1;

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kOutputTooSmall:
      return "output buffer too small";
    case Status::kCobsZeroInFrame:
      return "zero byte inside a COBS frame";
    case Status::kCobsTruncated:
      return "COBS frame truncated";
    case Status::kFrameTooLong:
      return "frame longer than the largest message";
    case Status::kFrameTooShort:
      return "frame shorter than a header and a CRC";
    case Status::kBadCrc:
      return "CRC mismatch";
    case Status::kUnsupportedVersion:
      return "unsupported protocol version";
    case Status::kUnknownType:
      return "unknown message type";
    case Status::kBadLength:
      return "payload length does not match the frame or the message type";
    case Status::kBadField:
      return "a field is out of range";
  }
  return "unknown status";
}

// ---------------------------------------------------------------------------------------------
// Constants

inline constexpr uint8_t kProtocolVersion = 1;
inline constexpr uint8_t kFrameDelimiter = 0x00;
inline constexpr size_t kMaxSegments = 32;  // pose-frame capacity; a suit has up to 32 segments
inline constexpr size_t kBoardNameCapacity = 16;  // bytes, NUL-padded
inline constexpr uint8_t kAllSegments = 0xFF;     // Command::segment: apply to every segment
inline constexpr uint32_t kBootloaderMagic = 0x544F4F42u;  // "BOOT" as little-endian bytes

// Quaternion components are int16 in Q14: 1.0 = 16384, range [-2, 2), resolution 6.1e-5. Rounding
// each of the four components to nearest moves a unit quaternion by at most
// sqrt(4) * 2^-15 = 6.1e-5 in norm, i.e. a rotation of at most 2 * 6.1e-5 rad = 0.007 deg, far
// below the filter's own error (about a degree). Q15 would not hold +1.0 exactly.
inline constexpr int16_t kQ14One = 16384;

inline constexpr size_t kHeaderSize = 4;
inline constexpr size_t kCrcSize = 4;
inline constexpr size_t kHelloPayloadSize = 29;
inline constexpr size_t kPoseFixedSize = 26;   // everything before the per-segment records
inline constexpr size_t kPoseSegmentSize = 9;  // 4 x int16 quaternion + u8 status
inline constexpr size_t kDiagnosticsPayloadSize = 30;
inline constexpr size_t kCommandFixedSize = 3;  // token + code
inline constexpr size_t kAckPayloadSize = 4;
// A calibration report carries the device's stored record (firmware/calibration_record.hpp) in
// chunks of up to this many bytes, so that no frame outgrows a pose frame.
inline constexpr size_t kCalibrationChunkCapacity = 128;
inline constexpr size_t kCalibrationChunkFixedSize = 4;  // offset + total
inline constexpr size_t kMaxReportedRecordSize = 2048;   // a record's size is at most this

constexpr size_t pose_payload_size(size_t segments) {
  return kPoseFixedSize + kPoseSegmentSize * segments;
}
inline constexpr size_t kMaxPayloadSize = pose_payload_size(kMaxSegments);            // 314
inline constexpr size_t kMaxFrameSize = kHeaderSize + kMaxPayloadSize + kCrcSize;     // 322
inline constexpr size_t kMaxEncodedFrameSize = cobs_max_encoded_size(kMaxFrameSize);  // 324
inline constexpr size_t kMaxWireFrameSize = kMaxEncodedFrameSize + 1;  // with the 0x00: 325

// Bytes on the wire for a frame with a payload of n bytes (COBS overhead and delimiter included;
// an upper bound that is exact unless kHeaderSize + n + kCrcSize is a multiple of 254).
constexpr size_t wire_frame_size(size_t payload) {
  return cobs_max_encoded_size(kHeaderSize + payload + kCrcSize) + 1;
}

// ---------------------------------------------------------------------------------------------
// Messages

enum class MessageType : uint8_t {
  kDeviceHello = 0x01,       // controller -> host
  kPoseFrame = 0x02,         // controller -> host
  kDiagnostics = 0x03,       // controller -> host
  kCalibrationChunk = 0x04,  // controller -> host, since firmware 0.4
  kCommand = 0x10,           // host -> controller
  kAck = 0x11,               // controller -> host
};

// Sent by the controller on connection, after a reboot and in answer to nothing in particular
// (once a second until the host sends a command), so the host knows what it is talking to.
struct DeviceHello {
  uint8_t firmware_major = 0;
  uint8_t firmware_minor = 0;
  uint16_t firmware_patch = 0;
  uint16_t board_id = 0;                     // numbering owned by boards/
  char board_name[kBoardNameCapacity] = {};  // NUL-padded, not necessarily NUL-terminated
  uint32_t topology_hash = 0;  // hash of the suit's segment table (boards/): host checks its model
  uint8_t segment_count = 0;   // <= kMaxSegments
  uint16_t frame_rate_hz = 0;  // nominal pose-frame rate
};

enum class SegmentStatus : uint8_t {
  kFresh = 0,      // a new sample was fused this frame
  kPredicted = 1,  // no new sample (stale or late): the orientation is the filter's prediction
  kRejected = 2,   // a sample arrived but was rejected (non-finite, not unit); predicted
  kNoSensor = 3,   // the segment has no working sensor; orientation from constraints only
};
inline constexpr uint8_t kSegmentStatusCount = 4;

struct SegmentPose {
  int16_t q_world_segment_q14[4] = {kQ14One, 0, 0, 0};  // scalar first: w, x, y, z; Q14
  SegmentStatus status = SegmentStatus::kFresh;
};

inline constexpr uint8_t kPoseRootPositionValid = 0x01;  // PoseFrame::flags
inline constexpr uint8_t kPoseKnownFlags = kPoseRootPositionValid;

struct PoseFrame {
  uint32_t sequence = 0;      // +1 per frame, wraps; a gap means dropped frames
  uint64_t timestamp_us = 0;  // device clock at the frame's sample time, microseconds since boot
  // Root (pelvis) position in the world frame, x y z, millimetres. int32 mm spans +-2147 km; 1 mm
  // (quantisation +-0.5 mm) is well below the centimetres a foot-contact position estimate drifts.
  int32_t root_position_mm[3] = {0, 0, 0};
  uint8_t flags = 0;          // kPose* bits; others must be zero
  uint8_t segment_count = 0;  // <= kMaxSegments; segments[segment_count..] are not sent
  SegmentPose segments[kMaxSegments] = {};
};

// Counters since start (they wrap) and timings over the last report interval (about 1 s).
struct Diagnostics {
  uint64_t timestamp_us = 0;         // device clock, microseconds since boot
  uint16_t frame_rate_hz_x100 = 0;   // measured pose-frame rate, 0.01 Hz
  uint32_t dropped_samples = 0;      // sensor samples lost on the sensor bus
  uint32_t stale_samples = 0;        // segment-frames predicted because no fresh sample arrived
  uint16_t filter_time_mean_us = 0;  // filter time per frame, mean over the interval
  uint16_t filter_time_max_us = 0;   // filter time per frame, max over the interval
  uint32_t link_frames_dropped = 0;  // pose frames not sent because the link was busy
  uint32_t link_rx_errors = 0;       // bad frames received from the host (any decoder error)
};

// One part of the calibration record the device has stored (and applies): the record's bytes
// [offset, offset + size) of `total`. The device sends the whole record, chunk by chunk in order,
// one chunk per pose frame, after Start and after every change of its calibration, so that the
// host (and a log) holds what the suit runs; the record's own CRC and topology hash check it once
// it is whole (calibration_reassembly.hpp).
struct CalibrationChunk {
  uint16_t offset = 0;
  uint16_t total = 0;  // the record's size: 1..kMaxReportedRecordSize
  uint8_t size = 0;    // 1..kCalibrationChunkCapacity, offset + size <= total
  uint8_t bytes[kCalibrationChunkCapacity] = {};
};

enum class CommandCode : uint8_t {
  kStart = 1,                // start streaming pose frames
  kStop = 2,                 // stop streaming
  kSetUncertainty = 3,       // segment, value: measurement uncertainty (variance per component)
  kSetConstraintWeight = 4,  // segment, value: joint-constraint weight, unitless
  kCalibrateMounting = 5,    // pose: the subject stands in it now; solve sensor mountings
  kRebootToBootloader = 6,   // magic must be kBootloaderMagic
  // segment, axis, vector: the joint's allowed axis `axis` (0 or 1) in its parent's frame at rest,
  // a unit vector (the functional calibration's, suitkf sim --calibrate). Since firmware 0.2; an
  // older device counts it as a receive error and sends no Ack.
  kSetJointAxis = 7,
  // value: the wearer's facing in the calibration pose, radians about the vertical (+Y) from the
  // model's forward (+Z), |value| <= pi: the device turns the mountings of its last (or its
  // holding) CalibrateMounting to it. A still pose senses gravity only, never the facing; the
  // host finds it from the functional motion's hinges (calibration/wearer_facing.hpp). Absolute,
  // so sending it twice is sending it once. Since firmware 0.3; an older device counts it as a
  // receive error and sends no Ack.
  kSetFacing = 8,
  // segment, quaternion: the segment's mounting (q_sensor_segment, w x y z, unit), absolute: a
  // stored calibration restored (suitkf calibrate --device --upload). Since firmware 0.4.
  kSetMounting = 9,
};

enum class CalibrationPose : uint8_t {
  kNPose = 0,  // standing, arms down
  kTPose = 1,  // standing, arms out horizontally
};

// One struct for every command; only the fields its code names are sent, the rest decode to their
// defaults.
struct Command {
  uint16_t token = 0;  // chosen by the host, echoed in the Ack
  CommandCode code = CommandCode::kStart;
  uint8_t segment = 0;  // kSetUncertainty, kSetConstraintWeight: index or kAllSegments
  float value = 0.0f;   // kSetUncertainty, kSetConstraintWeight: finite, >= 0 (IEEE-754 binary32);
                        // kSetFacing: finite, |value| <= kMaxFacingRad
  CalibrationPose pose = CalibrationPose::kNPose;  // kCalibrateMounting
  uint32_t magic = 0;                              // kRebootToBootloader
  uint8_t axis = 0;                                // kSetJointAxis: 0 or 1
  float vector[3] = {0, 0, 0};                     // kSetJointAxis: unit, IEEE-754 binary32
  float quaternion[4] = {1, 0, 0, 0};              // kSetMounting: unit, w x y z
};

// A joint axis sent as a command is unit when its norm is within this of 1.
inline constexpr float kAxisUnitTolerance = 1e-3f;
// The largest facing angle (pi, with float's rounding of it allowed).
inline constexpr float kMaxFacingRad = 3.1416f;

constexpr size_t command_payload_size(CommandCode code) {
  switch (code) {
    case CommandCode::kStart:
    case CommandCode::kStop:
      return kCommandFixedSize;
    case CommandCode::kSetUncertainty:
    case CommandCode::kSetConstraintWeight:
      return kCommandFixedSize + 1 + 4;
    case CommandCode::kCalibrateMounting:
      return kCommandFixedSize + 1;
    case CommandCode::kRebootToBootloader:
      return kCommandFixedSize + 4;
    case CommandCode::kSetJointAxis:
      return kCommandFixedSize + 1 + 1 + 3 * 4;
    case CommandCode::kSetFacing:
      return kCommandFixedSize + 4;
    case CommandCode::kSetMounting:
      return kCommandFixedSize + 1 + 4 * 4;
  }
  return 0;  // not a command code
}

enum class AckResult : uint8_t {
  kOk = 0,
  kBadArgument = 1,  // e.g. a segment index the suit does not have
  kBusy = 2,         // e.g. calibrate while not streaming
  kUnsupported = 3,  // the board cannot do it (no bootloader)
  kFailed = 4,       // tried and failed (calibration did not converge)
};

struct Ack {
  uint16_t token = 0;
  CommandCode code = CommandCode::kStart;  // the acknowledged command's code
  AckResult result = AckResult::kOk;
};

// A decoded or to-be-encoded message: `type` says which member is meaningful. Not a union, so that
// every member keeps its defaults; about 590 bytes.
struct Message {
  MessageType type = MessageType::kDeviceHello;
  DeviceHello hello;
  PoseFrame pose;
  Diagnostics diagnostics;
  CalibrationChunk calibration;
  Command command;
  Ack ack;
};

// ---------------------------------------------------------------------------------------------
// Value conversions

// Rounds to nearest (ties away from zero) and saturates to [-2, 2); NaN gives 0.
constexpr int16_t to_q14(float v) {
  if (!(v == v)) return 0;
  const float scaled = v * 16384.0f;
  if (scaled >= 32767.0f) return 32767;
  if (scaled <= -32768.0f) return -32768;
  return static_cast<int16_t>(scaled >= 0.0f ? scaled + 0.5f : scaled - 0.5f);
}
constexpr float from_q14(int16_t v) { return static_cast<float>(v) * (1.0f / 16384.0f); }

// ---------------------------------------------------------------------------------------------
// Little-endian serialisation

namespace wire {

constexpr void store_u16_le(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
constexpr void store_u32_le(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
constexpr uint16_t load_u16_le(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (static_cast<uint16_t>(p[1]) << 8));
}
constexpr uint32_t load_u32_le(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

inline uint32_t float_bits(float v) {
  static_assert(sizeof(float) == 4, "binary32 float required");
  uint32_t bits = 0;
  std::memcpy(&bits, &v, 4);
  return bits;
}
inline float bits_float(uint32_t bits) {
  float v = 0.0f;
  std::memcpy(&v, &bits, 4);
  return v;
}
constexpr bool bits_finite(uint32_t bits) { return ((bits >> 23) & 0xFFu) != 0xFFu; }

// Appends to a span; once a write does not fit, ok() is false and nothing more is written.
class Writer {
 public:
  constexpr explicit Writer(ByteSpan out) : out_(out) {}
  constexpr bool ok() const { return ok_; }
  constexpr size_t size() const { return pos_; }

  constexpr void u8(uint8_t v) {
    if (!reserve(1)) return;
    out_[pos_++] = v;
  }
  constexpr void u16(uint16_t v) {
    if (!reserve(2)) return;
    store_u16_le(out_.data() + pos_, v);
    pos_ += 2;
  }
  constexpr void u32(uint32_t v) {
    if (!reserve(4)) return;
    store_u32_le(out_.data() + pos_, v);
    pos_ += 4;
  }
  constexpr void u64(uint64_t v) {
    u32(static_cast<uint32_t>(v));
    u32(static_cast<uint32_t>(v >> 32));
  }
  constexpr void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  constexpr void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f32(float v) { u32(float_bits(v)); }
  void bytes(const void* src, size_t n) {
    if (!reserve(n)) return;
    std::memcpy(out_.data() + pos_, src, n);
    pos_ += n;
  }

 private:
  constexpr bool reserve(size_t n) {
    if (!ok_ || n > out_.size() - pos_) ok_ = false;
    return ok_;
  }
  ByteSpan out_;
  size_t pos_ = 0;
  bool ok_ = true;
};

// Reads from a span; a read past the end returns 0 and makes ok() false, it never reads out of
// bounds.
class Reader {
 public:
  constexpr explicit Reader(ConstByteSpan in) : in_(in) {}
  constexpr bool ok() const { return ok_; }
  constexpr size_t remaining() const { return in_.size() - pos_; }

  constexpr uint8_t u8() { return take(1) ? in_[pos_ - 1] : 0; }
  constexpr uint16_t u16() { return take(2) ? load_u16_le(in_.data() + pos_ - 2) : 0; }
  constexpr uint32_t u32() { return take(4) ? load_u32_le(in_.data() + pos_ - 4) : 0; }
  constexpr uint64_t u64() {
    const uint64_t lo = u32();
    const uint64_t hi = u32();
    return lo | (hi << 32);
  }
  // Two's complement reinterpretation (modulo conversion: GCC/Clang define it, C++20 requires it).
  constexpr int16_t i16() { return static_cast<int16_t>(u16()); }
  constexpr int32_t i32() { return static_cast<int32_t>(u32()); }
  void bytes(void* dst, size_t n) {
    if (!take(n)) return;
    std::memcpy(dst, in_.data() + pos_ - n, n);
  }

 private:
  constexpr bool take(size_t n) {
    if (!ok_ || n > in_.size() - pos_) {
      ok_ = false;
      return false;
    }
    pos_ += n;
    return true;
  }
  ConstByteSpan in_;
  size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace wire

// ---------------------------------------------------------------------------------------------
// Payloads (internal: encode_message and decode_frame are the interface)

namespace link_detail {

constexpr bool valid_command_code(uint8_t c) { return c >= 1 && c <= 9; }
constexpr bool valid_ack_result(uint8_t r) { return r <= 4; }
constexpr bool valid_segment_index(uint8_t s) { return s < kMaxSegments || s == kAllSegments; }

inline Status write_payload(const DeviceHello& m, wire::Writer& w) {
  if (m.segment_count > kMaxSegments) return Status::kBadField;
  w.u8(m.firmware_major);
  w.u8(m.firmware_minor);
  w.u16(m.firmware_patch);
  w.u16(m.board_id);
  w.bytes(m.board_name, kBoardNameCapacity);
  w.u32(m.topology_hash);
  w.u8(m.segment_count);
  w.u16(m.frame_rate_hz);
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, DeviceHello& m) {
  if (r.remaining() != kHelloPayloadSize) return Status::kBadLength;
  m.firmware_major = r.u8();
  m.firmware_minor = r.u8();
  m.firmware_patch = r.u16();
  m.board_id = r.u16();
  r.bytes(m.board_name, kBoardNameCapacity);
  m.topology_hash = r.u32();
  m.segment_count = r.u8();
  m.frame_rate_hz = r.u16();
  if (m.segment_count > kMaxSegments) return Status::kBadField;
  return Status::kOk;
}

inline Status write_payload(const PoseFrame& m, wire::Writer& w) {
  if (m.segment_count > kMaxSegments || (m.flags & ~kPoseKnownFlags) != 0) return Status::kBadField;
  for (size_t i = 0; i < m.segment_count; ++i) {
    if (static_cast<uint8_t>(m.segments[i].status) >= kSegmentStatusCount) return Status::kBadField;
  }
  w.u32(m.sequence);
  w.u64(m.timestamp_us);
  for (int32_t p : m.root_position_mm) w.i32(p);
  w.u8(m.flags);
  w.u8(m.segment_count);
  for (size_t i = 0; i < m.segment_count; ++i) {
    for (int16_t q : m.segments[i].q_world_segment_q14) w.i16(q);
    w.u8(static_cast<uint8_t>(m.segments[i].status));
  }
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, PoseFrame& m) {
  const size_t length = r.remaining();
  if (length < kPoseFixedSize) return Status::kBadLength;
  m.sequence = r.u32();
  m.timestamp_us = r.u64();
  for (int32_t& p : m.root_position_mm) p = r.i32();
  m.flags = r.u8();
  m.segment_count = r.u8();
  if (m.segment_count > kMaxSegments) return Status::kBadField;
  if (length != pose_payload_size(m.segment_count)) return Status::kBadLength;
  if ((m.flags & ~kPoseKnownFlags) != 0) return Status::kBadField;
  for (size_t i = 0; i < m.segment_count; ++i) {
    for (int16_t& q : m.segments[i].q_world_segment_q14) q = r.i16();
    const uint8_t status = r.u8();
    if (status >= kSegmentStatusCount) return Status::kBadField;
    m.segments[i].status = static_cast<SegmentStatus>(status);
  }
  for (size_t i = m.segment_count; i < kMaxSegments; ++i) m.segments[i] = SegmentPose{};
  return Status::kOk;
}

inline Status write_payload(const Diagnostics& m, wire::Writer& w) {
  w.u64(m.timestamp_us);
  w.u16(m.frame_rate_hz_x100);
  w.u32(m.dropped_samples);
  w.u32(m.stale_samples);
  w.u16(m.filter_time_mean_us);
  w.u16(m.filter_time_max_us);
  w.u32(m.link_frames_dropped);
  w.u32(m.link_rx_errors);
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, Diagnostics& m) {
  if (r.remaining() != kDiagnosticsPayloadSize) return Status::kBadLength;
  m.timestamp_us = r.u64();
  m.frame_rate_hz_x100 = r.u16();
  m.dropped_samples = r.u32();
  m.stale_samples = r.u32();
  m.filter_time_mean_us = r.u16();
  m.filter_time_max_us = r.u16();
  m.link_frames_dropped = r.u32();
  m.link_rx_errors = r.u32();
  return Status::kOk;
}

constexpr bool valid_chunk(const CalibrationChunk& m) {
  return m.size >= 1 && m.size <= kCalibrationChunkCapacity && m.total >= 1 &&
         m.total <= kMaxReportedRecordSize && m.offset < m.total && m.size <= m.total - m.offset;
}

inline Status write_payload(const CalibrationChunk& m, wire::Writer& w) {
  if (!valid_chunk(m)) return Status::kBadField;
  w.u16(m.offset);
  w.u16(m.total);
  w.bytes(m.bytes, m.size);
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, CalibrationChunk& m) {
  const size_t length = r.remaining();
  if (length <= kCalibrationChunkFixedSize ||
      length > kCalibrationChunkFixedSize + kCalibrationChunkCapacity) {
    return Status::kBadLength;
  }
  m.offset = r.u16();
  m.total = r.u16();
  m.size = static_cast<uint8_t>(length - kCalibrationChunkFixedSize);
  r.bytes(m.bytes, m.size);
  return valid_chunk(m) ? Status::kOk : Status::kBadField;
}

inline Status check_command_fields(const Command& m) {
  switch (m.code) {
    case CommandCode::kStart:
    case CommandCode::kStop:
      return Status::kOk;
    case CommandCode::kSetUncertainty:
    case CommandCode::kSetConstraintWeight: {
      const uint32_t bits = wire::float_bits(m.value);
      const bool negative = (bits >> 31) != 0 && (bits & 0x7FFFFFFFu) != 0;  // -0 is allowed
      if (!valid_segment_index(m.segment) || !wire::bits_finite(bits) || negative) {
        return Status::kBadField;
      }
      return Status::kOk;
    }
    case CommandCode::kCalibrateMounting:
      return static_cast<uint8_t>(m.pose) <= 1 ? Status::kOk : Status::kBadField;
    case CommandCode::kRebootToBootloader:
      return m.magic == kBootloaderMagic ? Status::kOk : Status::kBadField;
    case CommandCode::kSetJointAxis: {
      if (m.segment >= kMaxSegments || m.axis > 1) return Status::kBadField;  // one joint, named
      float norm2 = 0.0f;
      for (const float v : m.vector) {
        if (!wire::bits_finite(wire::float_bits(v))) return Status::kBadField;
        norm2 += v * v;
      }
      const float tolerance = 2.0f * kAxisUnitTolerance;  // |n^2 - 1| ~ 2 |n - 1|
      return norm2 >= 1.0f - tolerance && norm2 <= 1.0f + tolerance ? Status::kOk
                                                                    : Status::kBadField;
    }
    case CommandCode::kSetFacing:
      return wire::bits_finite(wire::float_bits(m.value)) && m.value >= -kMaxFacingRad &&
                     m.value <= kMaxFacingRad
                 ? Status::kOk
                 : Status::kBadField;
    case CommandCode::kSetMounting: {
      if (m.segment >= kMaxSegments) return Status::kBadField;  // one segment, named
      float norm2 = 0.0f;
      for (const float v : m.quaternion) {
        if (!wire::bits_finite(wire::float_bits(v))) return Status::kBadField;
        norm2 += v * v;
      }
      const float tolerance = 2.0f * kAxisUnitTolerance;
      return norm2 >= 1.0f - tolerance && norm2 <= 1.0f + tolerance ? Status::kOk
                                                                    : Status::kBadField;
    }
  }
  return Status::kBadField;
}

inline Status write_payload(const Command& m, wire::Writer& w) {
  if (!valid_command_code(static_cast<uint8_t>(m.code))) return Status::kBadField;
  const Status s = check_command_fields(m);
  if (s != Status::kOk) return s;
  w.u16(m.token);
  w.u8(static_cast<uint8_t>(m.code));
  switch (m.code) {
    case CommandCode::kSetUncertainty:
    case CommandCode::kSetConstraintWeight:
      w.u8(m.segment);
      w.f32(m.value);
      break;
    case CommandCode::kCalibrateMounting:
      w.u8(static_cast<uint8_t>(m.pose));
      break;
    case CommandCode::kRebootToBootloader:
      w.u32(m.magic);
      break;
    case CommandCode::kSetJointAxis:
      w.u8(m.segment);
      w.u8(m.axis);
      for (const float v : m.vector) w.f32(v);
      break;
    case CommandCode::kSetFacing:
      w.f32(m.value);
      break;
    case CommandCode::kSetMounting:
      w.u8(m.segment);
      for (const float v : m.quaternion) w.f32(v);
      break;
    case CommandCode::kStart:
    case CommandCode::kStop:
      break;
  }
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, Command& m) {
  const size_t length = r.remaining();
  if (length < kCommandFixedSize) return Status::kBadLength;
  m = Command{};
  m.token = r.u16();
  const uint8_t code = r.u8();
  if (!valid_command_code(code)) return Status::kBadField;
  m.code = static_cast<CommandCode>(code);
  if (length != command_payload_size(m.code)) return Status::kBadLength;
  switch (m.code) {
    case CommandCode::kSetUncertainty:
    case CommandCode::kSetConstraintWeight:
      m.segment = r.u8();
      m.value = wire::bits_float(r.u32());
      break;
    case CommandCode::kCalibrateMounting:
      m.pose = static_cast<CalibrationPose>(r.u8());  // checked below
      break;
    case CommandCode::kRebootToBootloader:
      m.magic = r.u32();
      break;
    case CommandCode::kSetJointAxis:
      m.segment = r.u8();
      m.axis = r.u8();
      for (float& v : m.vector) v = wire::bits_float(r.u32());
      break;
    case CommandCode::kSetFacing:
      m.value = wire::bits_float(r.u32());
      break;
    case CommandCode::kSetMounting:
      m.segment = r.u8();
      for (float& v : m.quaternion) v = wire::bits_float(r.u32());
      break;
    case CommandCode::kStart:
    case CommandCode::kStop:
      break;
  }
  return check_command_fields(m);
}

inline Status write_payload(const Ack& m, wire::Writer& w) {
  if (!valid_command_code(static_cast<uint8_t>(m.code)) ||
      !valid_ack_result(static_cast<uint8_t>(m.result))) {
    return Status::kBadField;
  }
  w.u16(m.token);
  w.u8(static_cast<uint8_t>(m.code));
  w.u8(static_cast<uint8_t>(m.result));
  return Status::kOk;
}

inline Status read_payload(wire::Reader& r, Ack& m) {
  if (r.remaining() != kAckPayloadSize) return Status::kBadLength;
  m.token = r.u16();
  const uint8_t code = r.u8();
  const uint8_t result = r.u8();
  if (!valid_command_code(code) || !valid_ack_result(result)) return Status::kBadField;
  m.code = static_cast<CommandCode>(code);
  m.result = static_cast<AckResult>(result);
  return Status::kOk;
}

constexpr bool known_type(uint8_t t) {
  return t == static_cast<uint8_t>(MessageType::kDeviceHello) ||
         t == static_cast<uint8_t>(MessageType::kPoseFrame) ||
         t == static_cast<uint8_t>(MessageType::kDiagnostics) ||
         t == static_cast<uint8_t>(MessageType::kCalibrationChunk) ||
         t == static_cast<uint8_t>(MessageType::kCommand) ||
         t == static_cast<uint8_t>(MessageType::kAck);
}

template <typename Payload>
struct TypeOf;
template <>
struct TypeOf<DeviceHello> {
  static constexpr MessageType kType = MessageType::kDeviceHello;
};
template <>
struct TypeOf<PoseFrame> {
  static constexpr MessageType kType = MessageType::kPoseFrame;
};
template <>
struct TypeOf<Diagnostics> {
  static constexpr MessageType kType = MessageType::kDiagnostics;
};
template <>
struct TypeOf<CalibrationChunk> {
  static constexpr MessageType kType = MessageType::kCalibrationChunk;
};
template <>
struct TypeOf<Command> {
  static constexpr MessageType kType = MessageType::kCommand;
};
template <>
struct TypeOf<Ack> {
  static constexpr MessageType kType = MessageType::kAck;
};

inline Status map_cobs(CobsStatus s) {
  switch (s) {
    case CobsStatus::kOk:
      return Status::kOk;
    case CobsStatus::kZeroInFrame:
      return Status::kCobsZeroInFrame;
    case CobsStatus::kTruncated:
      return Status::kCobsTruncated;
    case CobsStatus::kOutputTooSmall:
      return Status::kFrameTooLong;  // decoding: the frame decodes to more than kMaxFrameSize
  }
  return Status::kCobsTruncated;
}

}  // namespace link_detail

// ---------------------------------------------------------------------------------------------
// Encoding

struct EncodeResult {
  Status status;
  size_t size;  // bytes written to `out`, the 0x00 delimiter included; 0 on error
};

// Writes one complete wire frame of `payload` into `out`: COBS(header | payload | CRC) and 0x00.
// kBadField if a field is out of range, kOutputTooSmall if `out` is too small (kMaxWireFrameSize
// always suffices). Uses kMaxFrameSize (322) bytes of stack.
template <typename Payload>
EncodeResult encode_payload(const Payload& payload, ByteSpan out) {
  uint8_t frame[kMaxFrameSize];
  wire::Writer w{ByteSpan(frame)};
  w.u8(kProtocolVersion);
  w.u8(static_cast<uint8_t>(link_detail::TypeOf<Payload>::kType));
  w.u16(0);  // payload length, filled in below
  const Status s = link_detail::write_payload(payload, w);
  if (s != Status::kOk) return {s, 0};
  if (!w.ok()) return {Status::kBadField, 0};  // cannot happen: kMaxFrameSize fits every message
  wire::store_u16_le(frame + 2, static_cast<uint16_t>(w.size() - kHeaderSize));
  w.u32(crc32c(ConstByteSpan(frame, w.size())));
  if (!w.ok()) return {Status::kBadField, 0};
  const CobsResult c = cobs_encode(ConstByteSpan(frame, w.size()), out);
  if (c.status != CobsStatus::kOk || c.size >= out.size()) return {Status::kOutputTooSmall, 0};
  out[c.size] = kFrameDelimiter;
  return {Status::kOk, c.size + 1};
}

inline EncodeResult encode_message(const Message& m, ByteSpan out) {
  switch (m.type) {
    case MessageType::kDeviceHello:
      return encode_payload(m.hello, out);
    case MessageType::kPoseFrame:
      return encode_payload(m.pose, out);
    case MessageType::kDiagnostics:
      return encode_payload(m.diagnostics, out);
    case MessageType::kCalibrationChunk:
      return encode_payload(m.calibration, out);
    case MessageType::kCommand:
      return encode_payload(m.command, out);
    case MessageType::kAck:
      return encode_payload(m.ack, out);
  }
  return {Status::kUnknownType, 0};
}

// ---------------------------------------------------------------------------------------------
// Decoding (pure functions over byte spans)

// Decodes one COBS-decoded frame (header | payload | CRC). On kOk, out.type names the member that
// holds the message; on an error, `out` may be partly overwritten and must not be used.
inline Status decode_frame(ConstByteSpan frame, Message& out) {
  if (frame.size() > kMaxFrameSize) return Status::kFrameTooLong;
  if (frame.size() < kHeaderSize + kCrcSize) return Status::kFrameTooShort;
  const size_t body = frame.size() - kCrcSize;
  if (crc32c(frame.first(body)) != wire::load_u32_le(frame.data() + body)) return Status::kBadCrc;
  if (frame[0] != kProtocolVersion) return Status::kUnsupportedVersion;
  if (!link_detail::known_type(frame[1])) return Status::kUnknownType;
  if (wire::load_u16_le(frame.data() + 2) != body - kHeaderSize) return Status::kBadLength;
  wire::Reader r{ConstByteSpan(frame.data() + kHeaderSize, body - kHeaderSize)};
  const auto type = static_cast<MessageType>(frame[1]);
  Status s = Status::kUnknownType;
  switch (type) {
    case MessageType::kDeviceHello:
      s = link_detail::read_payload(r, out.hello);
      break;
    case MessageType::kPoseFrame:
      s = link_detail::read_payload(r, out.pose);
      break;
    case MessageType::kDiagnostics:
      s = link_detail::read_payload(r, out.diagnostics);
      break;
    case MessageType::kCalibrationChunk:
      s = link_detail::read_payload(r, out.calibration);
      break;
    case MessageType::kCommand:
      s = link_detail::read_payload(r, out.command);
      break;
    case MessageType::kAck:
      s = link_detail::read_payload(r, out.ack);
      break;
  }
  if (s != Status::kOk) return s;
  if (!r.ok() || r.remaining() != 0) return Status::kBadLength;  // cannot happen: sizes checked
  out.type = type;
  return Status::kOk;
}

// Decodes one wire frame without its 0x00 delimiter (COBS, then decode_frame). Uses
// kMaxEncodedFrameSize bytes of stack: COBS output is shorter than its input, so the whole frame
// is COBS-checked before its size is, and a truncated frame is kCobsTruncated, as FrameDecoder
// (which decodes in place) reports it, even when it would also be too long.
inline Status decode_cobs_frame(ConstByteSpan encoded, Message& out) {
  if (encoded.size() > kMaxEncodedFrameSize) return Status::kFrameTooLong;
  uint8_t frame[kMaxEncodedFrameSize];
  const CobsResult c = cobs_decode(encoded, ByteSpan(frame));
  if (c.status != CobsStatus::kOk) return link_detail::map_cobs(c.status);
  return decode_frame(ConstByteSpan(frame, c.size), out);
}

// ---------------------------------------------------------------------------------------------
// Streaming decoder

struct DecoderStats {
  uint32_t bytes_received = 0;  // wraps
  uint32_t frames_ok = 0;
  uint32_t errors[kStatusCount] = {};  // frames rejected, by Status; errors[0] (kOk) stays 0

  constexpr uint32_t error_count(Status s) const { return errors[static_cast<size_t>(s)]; }
  constexpr uint32_t total_errors() const {
    uint32_t n = 0;
    for (size_t i = 1; i < kStatusCount; ++i) n += errors[i];
    return n;
  }
};

// Splits a byte stream at 0x00 and decodes each frame. Garbage costs at most the frame it runs
// into: the decoder is back in step at the next 0x00 (a transmitter therefore sends one lone 0x00
// when it starts, closing whatever partial frame the receiver holds). Runs of 0x00 are empty
// frames and ignored. Memory: kMaxEncodedFrameSize bytes of buffer plus one Message; COBS is
// decoded in place.
class FrameDecoder {
 public:
  // Feeds bytes; calls on_message(const Message&) for every good frame, in order (the reference is
  // valid during the call only; do not call push from inside it). Errors are counted in stats()
  // and remembered in last_error(). Returns the number of messages delivered.
  template <typename OnMessage>
  size_t push(ConstByteSpan bytes, OnMessage&& on_message) {
    size_t delivered = 0;
    stats_.bytes_received += static_cast<uint32_t>(bytes.size());
    for (size_t i = 0; i < bytes.size(); ++i) {
      const uint8_t b = bytes[i];
      if (b != kFrameDelimiter) {
        if (discarding_) continue;
        if (fill_ == kMaxEncodedFrameSize) {  // no valid frame is this long: drop to the next 0x00
          record(Status::kFrameTooLong);
          discarding_ = true;
          fill_ = 0;
          continue;
        }
        buffer_[fill_++] = b;
        continue;
      }
      if (discarding_) {
        discarding_ = false;
        continue;
      }
      if (fill_ == 0) continue;
      const Status s = finish_frame();
      fill_ = 0;
      if (s != Status::kOk) {
        record(s);
        continue;
      }
      ++stats_.frames_ok;
      ++delivered;
      on_message(static_cast<const Message&>(message_));
    }
    return delivered;
  }

  // Drops a partial frame (after a link reset); keeps the statistics.
  void reset() {
    fill_ = 0;
    discarding_ = false;
  }
  const DecoderStats& stats() const { return stats_; }
  Status last_error() const { return last_error_; }

 private:
  Status finish_frame() {
    const CobsResult c = cobs_decode(ConstByteSpan(buffer_, fill_), ByteSpan(buffer_, fill_));
    if (c.status != CobsStatus::kOk) return link_detail::map_cobs(c.status);
    return decode_frame(ConstByteSpan(buffer_, c.size), message_);
  }
  void record(Status s) {
    ++stats_.errors[static_cast<size_t>(s)];
    last_error_ = s;
  }

  uint8_t buffer_[kMaxEncodedFrameSize] = {};
  size_t fill_ = 0;
  bool discarding_ = false;
  Status last_error_ = Status::kOk;
  DecoderStats stats_;
  Message message_;
};

// ---------------------------------------------------------------------------------------------
// Equality (what round-trips: a pose frame's unsent segments are not compared)

inline bool operator==(const DeviceHello& a, const DeviceHello& b) {
  return a.firmware_major == b.firmware_major && a.firmware_minor == b.firmware_minor &&
         a.firmware_patch == b.firmware_patch && a.board_id == b.board_id &&
         std::memcmp(a.board_name, b.board_name, kBoardNameCapacity) == 0 &&
         a.topology_hash == b.topology_hash && a.segment_count == b.segment_count &&
         a.frame_rate_hz == b.frame_rate_hz;
}
inline bool operator==(const SegmentPose& a, const SegmentPose& b) {
  for (int i = 0; i < 4; ++i) {
    if (a.q_world_segment_q14[i] != b.q_world_segment_q14[i]) return false;
  }
  return a.status == b.status;
}
inline bool operator==(const PoseFrame& a, const PoseFrame& b) {
  if (a.sequence != b.sequence || a.timestamp_us != b.timestamp_us || a.flags != b.flags ||
      a.segment_count != b.segment_count) {
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (a.root_position_mm[i] != b.root_position_mm[i]) return false;
  }
  for (size_t i = 0; i < a.segment_count && i < kMaxSegments; ++i) {
    if (!(a.segments[i] == b.segments[i])) return false;
  }
  return true;
}
inline bool operator==(const Diagnostics& a, const Diagnostics& b) {
  return a.timestamp_us == b.timestamp_us && a.frame_rate_hz_x100 == b.frame_rate_hz_x100 &&
         a.dropped_samples == b.dropped_samples && a.stale_samples == b.stale_samples &&
         a.filter_time_mean_us == b.filter_time_mean_us &&
         a.filter_time_max_us == b.filter_time_max_us &&
         a.link_frames_dropped == b.link_frames_dropped && a.link_rx_errors == b.link_rx_errors;
}
inline bool operator==(const CalibrationChunk& a, const CalibrationChunk& b) {
  return a.offset == b.offset && a.total == b.total && a.size == b.size &&
         a.size <= kCalibrationChunkCapacity && std::memcmp(a.bytes, b.bytes, a.size) == 0;
}
inline bool operator==(const Command& a, const Command& b) {
  return a.token == b.token && a.code == b.code && a.segment == b.segment &&
         wire::float_bits(a.value) == wire::float_bits(b.value) && a.pose == b.pose &&
         a.magic == b.magic && a.axis == b.axis &&
         wire::float_bits(a.vector[0]) == wire::float_bits(b.vector[0]) &&
         wire::float_bits(a.vector[1]) == wire::float_bits(b.vector[1]) &&
         wire::float_bits(a.vector[2]) == wire::float_bits(b.vector[2]) &&
         std::memcmp(a.quaternion, b.quaternion, sizeof a.quaternion) == 0;
}
inline bool operator==(const Ack& a, const Ack& b) {
  return a.token == b.token && a.code == b.code && a.result == b.result;
}

}  // namespace suitkf::protocol
