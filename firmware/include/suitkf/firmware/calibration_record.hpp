// The wearer's calibration as the device keeps it across a reset (a configuration sector, a file
// on the Linux board): every segment's mounting and its joint's allowed axes, for one topology.
// Freestanding; little-endian, CRC-32C (the suit link's) over everything before it:
//   magic u32 "SKCL" (0x4C434B53), version u16 (1), segment count u8, reserved u8 (0),
//   topology hash u32 (estimator/topology_hash.hpp: a record for another suit is refused),
//   per segment: q_sensor_segment 4 x f32 (w x y z), axes 2 x 3 x f32 (the joint's first two
//   allowed axes; zero where it has fewer),
//   CRC-32C u32.
// decode_calibration never reads outside its input and accepts only finite, unit values (within
// kUnitTolerance, as BodyModel::validate does) and a zero reserved byte.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/protocol/crc.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::firmware {

inline constexpr uint32_t kCalibrationMagic = 0x4C434B53u;  // "SKCL"
inline constexpr uint16_t kCalibrationVersion = 1;
inline constexpr size_t kCalibrationHeaderSize = 12;
inline constexpr size_t kCalibrationSegmentSize = (4 + 6) * 4;
constexpr size_t calibration_record_size(int segments) {
  return kCalibrationHeaderSize + kCalibrationSegmentSize * static_cast<size_t>(segments) + 4;
}
inline constexpr size_t kMaxCalibrationRecordSize = calibration_record_size(kMaxSegments);
static_assert(kMaxCalibrationRecordSize <= protocol::kMaxReportedRecordSize,
              "the calibration report must carry the largest record");

struct CalibrationRecord {
  uint32_t topology_hash = 0;
  uint8_t count = 0;
  float mounting[kMaxSegments][4] = {};
  float axes[kMaxSegments][2][3] = {};
};

enum class RecordStatus : uint8_t {
  kOk,
  kEmpty,               // nothing stored
  kTooShort,            // shorter than its header, or than its segment count says
  kBadMagic,            // not a calibration record
  kUnsupportedVersion,  // a version this firmware does not read
  kBadCrc,              // corrupted
  kOtherTopology,       // recorded for another suit
  kBadValue,            // a mounting or axis that is not finite and unit (or zero, for an axis)
};

constexpr const char* to_string(RecordStatus s) {
  switch (s) {
    case RecordStatus::kOk:
      return "ok";
    case RecordStatus::kEmpty:
      return "no stored calibration";
    case RecordStatus::kTooShort:
      return "stored calibration truncated";
    case RecordStatus::kBadMagic:
      return "stored data is not a calibration";
    case RecordStatus::kUnsupportedVersion:
      return "stored calibration of another version";
    case RecordStatus::kBadCrc:
      return "stored calibration corrupt (CRC)";
    case RecordStatus::kOtherTopology:
      return "stored calibration is another suit's";
    case RecordStatus::kBadValue:
      return "stored calibration holds a bad value";
  }
  return "?";
}

// Bytes written into out (0 when it does not fit or count is out of range).
inline size_t encode_calibration(const CalibrationRecord& r, protocol::ByteSpan out) {
  if (r.count > kMaxSegments || out.size() < calibration_record_size(r.count)) return 0;
  protocol::wire::Writer w(out);
  w.u32(kCalibrationMagic);
  w.u16(kCalibrationVersion);
  w.u8(r.count);
  w.u8(0);
  w.u32(r.topology_hash);
  for (int i = 0; i < r.count; ++i) {
    for (const float v : r.mounting[i]) w.f32(v);
    for (const auto& axis : r.axes[i])
      for (const float v : axis) w.f32(v);
  }
  w.u32(protocol::crc32c(protocol::ConstByteSpan(out.data(), w.size())));
  return w.ok() ? w.size() : 0;
}

namespace detail {
// The body model's own test (body_model.hpp), with an all-zero axis allowed: "not recorded".
inline bool unit_or_zero(const float* v, int n, bool zero_allowed) {
  if (!suitkf::detail::all_finite(v, n)) return false;
  if (zero_allowed && v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f) return true;
  return suitkf::detail::is_unit(v, n);
}
}  // namespace detail

inline RecordStatus decode_calibration(protocol::ConstByteSpan in, uint32_t topology_hash,
                                       CalibrationRecord* out) {
  if (in.size() == 0) return RecordStatus::kEmpty;
  if (in.size() < kCalibrationHeaderSize + 4) return RecordStatus::kTooShort;
  protocol::wire::Reader r(in);
  if (r.u32() != kCalibrationMagic) return RecordStatus::kBadMagic;
  if (r.u16() != kCalibrationVersion) return RecordStatus::kUnsupportedVersion;
  const uint8_t count = r.u8();
  const uint8_t reserved = r.u8();
  const uint32_t hash = r.u32();
  if (count > kMaxSegments || in.size() < calibration_record_size(count))
    return RecordStatus::kTooShort;
  const size_t body = calibration_record_size(count) - 4;
  if (protocol::crc32c(in.first(body)) != protocol::wire::load_u32_le(in.data() + body))
    return RecordStatus::kBadCrc;
  if (hash != topology_hash) return RecordStatus::kOtherTopology;
  // Version 1 writes 0 there; anything else is not a record this decoder wrote (found by
  // fuzz_calibration_record: it was accepted and re-encoded differently).
  if (reserved != 0) return RecordStatus::kBadValue;
  CalibrationRecord rec;
  rec.topology_hash = hash;
  rec.count = count;
  for (int i = 0; i < count; ++i) {
    for (float& v : rec.mounting[i]) v = protocol::wire::bits_float(r.u32());
    for (auto& axis : rec.axes[i])
      for (float& v : axis) v = protocol::wire::bits_float(r.u32());
    if (!detail::unit_or_zero(rec.mounting[i], 4, false) ||
        !detail::unit_or_zero(rec.axes[i][0], 3, true) ||
        !detail::unit_or_zero(rec.axes[i][1], 3, true))
      return RecordStatus::kBadValue;
  }
  *out = rec;
  return RecordStatus::kOk;
}

// Where the record lives: a board's configuration sector or file. Both calls are rare (boot,
// the end of a calibration) and may block.
class ConfigStore {
 public:
  // The stored bytes (up to `capacity`) into `out`; false when the store cannot be read. An
  // empty store reads as 0 bytes.
  virtual bool load(uint8_t* out, size_t capacity, size_t* size) = 0;
  virtual bool save(const uint8_t* data, size_t size) = 0;

 protected:
  ~ConfigStore() = default;
};

}  // namespace suitkf::firmware
