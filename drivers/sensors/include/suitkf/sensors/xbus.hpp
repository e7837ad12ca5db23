// Streaming decoder (and a test encoder) for the Xsens MT binary protocol ("Xbus"), MTData2 only.
//
// Sources:
//  - Xsens, "MT Low Level Communication Protocol Documentation", MT0101P (rev. 2019.A, MTi
//    1/10/100/600-series), section "Message structure"; the same text is in the MTi User Manual
//    MT0605P section 5.3.1: PRE 0xFA, BID 0xFF (master), MID, LEN (0xFF reserved = extended
//    length follows as 2 bytes, big-endian), DATA, CS; "if all message bytes excluding the
//    preamble are summed and the lower byte value of the result equals zero, the message is
//    valid". Header offsets (BID 1, MID 2, LEN 3, LEN_EXT_HI 4, LEN_EXT_LO 5, payload 4 or 6)
//    agree with Xsens' own xbus.h (MT SDK, docs.ros.org/en/api/xsens_mti_driver).
//  - mtidocs.movella.com "MT low level communication protocol example": an MTData2 message
//    (MID 0x36) is a list of items {data id uint16 BE, size uint8, data}; the sample message
//    there (packet counter 0x1020, SampleTimeFine 0x1060, 0x4020, RateOfTurn 0x8020 as 3 BE
//    float32, 0xE020) is the golden vector in tests/drivers/sensors_test.cpp. It also shows the
//    low 2 bits of a data id select the number format (0x5042 fixed 16.32 vs 0x5041 fixed 12.20).
//  - Data ids: XDI_Quaternion 0x2010 (4 x float32), XDI_SampleTimeFine 0x1060 (uint32, 10 kHz
//    ticks per mtidocs "CAN messages": "XCID_SampleTime ... Xbus equivalent: XDI_SampleTimeFine
//    ... timestamp expressed in 10 kHz (100 us) clock ticks"), XDI_RateOfTurn 0x8020.
//    Bits 2..3 of the id select the coordinate system: 0x0 ENU, 0x4 NED, 0x8 NWU (NED 0x2034 is
//    seen in the xsens-mti crate's decoded example; NWU = 0x8 is from memory of MT0101P's data
//    identifier table, NOT confirmed from a source in this session).
//  - Quaternion order: q0 is the real part (Xsens' XsQuaternion stores w, x, y, z; MRPT's copy of
//    the Xsens SDK). The quaternion maps sensor to the chosen local earth frame (MT0101P says
//    "orientation of the sensor frame w.r.t. the local earth frame"; quoted from memory, NOT
//    re-read in this session), i.e. q_world_sensor.
//  - UNCONFIRMED: the maximum extended length (MT0101P says 2048 bytes, from memory); we cap at
//    the decoder's capacity anyway. Float64 format code 0x3 is from memory; only float32 (0x0)
//    is decoded, every other format of a field we need is kUnsupported.
//
// Design: bytes are written into a fixed linear buffer; poll() extracts at most one event per
// call (a sample, or one rejected frame), consuming bytes. On a bad checksum or impossible
// length it drops exactly one byte and rescans, so a valid frame that started inside a
// truncated or corrupt one is still found. Messages other than MTData2 are skipped silently
// (counted). No byte outside [0, size) of the buffer is ever read.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/sensors/sample.hpp"

namespace suitkf {
namespace sensors {
namespace xbus {

constexpr uint8_t kPreamble = 0xFA;
constexpr uint8_t kBusIdMaster = 0xFF;
constexpr uint8_t kExtendedLength = 0xFF;
constexpr uint8_t kMidMtData2 = 0x36;
constexpr uint16_t kXdiQuaternion = 0x2010;
constexpr uint16_t kXdiSampleTimeFine = 0x1060;
constexpr uint16_t kXdiRateOfTurn = 0x8020;
constexpr uint16_t kXdiTypeMask = 0xFFF0;    // group + type, without format/coordinates
constexpr uint16_t kXdiFormatMask = 0x0003;  // 0 float32, 1 fixed 12.20, 2 fixed 16.32, 3 double
constexpr uint16_t kXdiCoordinateMask = 0x000C;  // 0 ENU, 4 NED, 8 NWU
constexpr uint32_t kSampleTimeFineUs = 100;      // 10 kHz ticks

// Which bus identifiers a decoder accepts: a lone sensor talks as the master (BID 0xFF); on a
// multi-sensor bus each sensor has its own BID, 1..N, as the Xsens Xbus Master addressed the MTx
// on its strings (boards/ feed several sensors over one UART this way, docs/firmware.md).
struct BusIdRange {
  uint8_t first = kBusIdMaster;
  uint8_t last = kBusIdMaster;

  constexpr bool contains(uint8_t bid) const { return bid >= first && bid <= last; }
};

// OrientationSample::sensor_id for Xbus: the message's BID.
// OrientationSample::status for Xbus: bits 0..1 = coordinate system of the quaternion
// ((data id & 0xC) >> 2: 0 ENU, 1 NED, 2 NWU).

struct Counters {
  uint32_t samples = 0;        // MTData2 messages decoded into a sample
  uint32_t garbage_bytes = 0;  // bytes dropped while hunting for 0xFA
  uint32_t bad_header = 0;     // 0xFA not followed by an accepted bus id
  uint32_t bad_length = 0;     // frame longer than the buffer, or malformed MTData2 items
  uint32_t bad_checksum = 0;
  uint32_t ignored_messages = 0;  // valid messages that are not MTData2
  uint32_t unsupported = 0;       // quaternion/rate in a non-float32 format
  uint32_t missing_field = 0;     // MTData2 without a quaternion
  uint32_t not_unit = 0;
  uint32_t non_finite = 0;
};

// Parses the payload of one MTData2 message. Fills rate and timestamp even when it then returns
// kMissingField (no quaternion), so a caller may still use them.
inline DecodeStatus parse_mtdata2(const uint8_t* p, size_t len, OrientationSample* out) {
  if (out == nullptr || (p == nullptr && len > 0)) return DecodeStatus::kBufferTooSmall;
  OrientationSample s;
  bool has_q = false;
  size_t i = 0;
  while (i < len) {
    if (len - i < 3) return DecodeStatus::kBadLength;
    const uint16_t id = detail::load_be16(p + i);
    const size_t size = p[i + 2];
    i += 3;
    if (size > len - i) return DecodeStatus::kBadLength;
    const uint8_t* d = p + i;
    const uint16_t type = static_cast<uint16_t>(id & kXdiTypeMask);
    const uint16_t format = static_cast<uint16_t>(id & kXdiFormatMask);
    if (type == kXdiQuaternion) {
      if (format != 0) return DecodeStatus::kUnsupported;
      if (size != 16) return DecodeStatus::kBadLength;
      for (int k = 0; k < 4; ++k) s.q_wxyz[k] = detail::load_be_float(d + 4 * k);
      s.status = static_cast<uint8_t>((id & kXdiCoordinateMask) >> 2);
      has_q = true;
    } else if (type == kXdiRateOfTurn) {
      if (format != 0) return DecodeStatus::kUnsupported;
      if (size != 12) return DecodeStatus::kBadLength;
      for (int k = 0; k < 3; ++k) s.rate_rad_s[k] = detail::load_be_float(d + 4 * k);
      for (int k = 0; k < 3; ++k) {
        if (!detail::is_finite(s.rate_rad_s[k])) return DecodeStatus::kNonFinite;
      }
      s.has_rate = true;
    } else if (id == kXdiSampleTimeFine) {
      if (size != 4) return DecodeStatus::kBadLength;
      // 10 kHz ticks -> us, modulo 2^32 (unsigned arithmetic wraps by definition).
      s.timestamp_us = detail::load_be32(d) * kSampleTimeFineUs;
      s.counter = d[3];
      s.has_timestamp = true;
    }
    i += size;
  }
  *out = s;
  if (!has_q) return DecodeStatus::kMissingField;
  return detail::check_quaternion(s.q_wxyz);
}

// kCapacity: the largest whole message (header + payload + checksum) accepted. An MTData2 with
// quaternion, rate of turn and sample time is 4 + 41 + 1 = 46 bytes; the default leaves room for
// every output an MTi-6x0 streams at once.
template <size_t kCapacity = 512>
class Decoder {
 public:
  static_assert(kCapacity >= 7, "capacity must hold at least an extended header and checksum");

  Decoder() = default;
  explicit Decoder(BusIdRange ids) : ids_(ids) {}

  // Buffers up to room() bytes; returns how many were taken. Call poll() until kNeedMore, then
  // write the rest.
  size_t write(const uint8_t* data, size_t n) { return buf_.write(data, n); }
  size_t room() const { return buf_.room(); }

  // Extracts the next event: kOk with *out filled, an error for one rejected frame, or
  // kNeedMore when the buffered bytes hold no complete frame.
  DecodeStatus poll(OrientationSample* out) {
    if (out == nullptr) return DecodeStatus::kBufferTooSmall;
    for (;;) {
      const uint8_t* b = buf_.data();
      const size_t n = buf_.size();
      // Hunt for the preamble.
      size_t skip = 0;
      while (skip < n && b[skip] != kPreamble) ++skip;
      if (skip > 0) {
        counters_.garbage_bytes += static_cast<uint32_t>(skip);
        buf_.consume(skip);
        continue;
      }
      if (n < 2) return DecodeStatus::kNeedMore;
      if (!ids_.contains(b[1])) {
        buf_.consume(1);
        ++counters_.bad_header;
        return DecodeStatus::kBadHeader;
      }
      if (n < 4) return DecodeStatus::kNeedMore;
      size_t header = 4;
      size_t len = b[3];
      if (b[3] == kExtendedLength) {
        if (n < 6) return DecodeStatus::kNeedMore;
        header = 6;
        len = detail::load_be16(b + 4);
      }
      const size_t total = header + len + 1;
      if (total > kCapacity) {
        buf_.consume(1);
        ++counters_.bad_length;
        return DecodeStatus::kBadLength;
      }
      if (n < total) return DecodeStatus::kNeedMore;
      uint8_t sum = 0;
      for (size_t k = 1; k < total; ++k) sum = static_cast<uint8_t>(sum + b[k]);
      if (sum != 0) {
        buf_.consume(1);
        ++counters_.bad_checksum;
        return DecodeStatus::kBadChecksum;
      }
      if (b[2] != kMidMtData2) {
        ++counters_.ignored_messages;
        buf_.consume(total);
        continue;
      }
      OrientationSample s;
      const DecodeStatus st = parse_mtdata2(b + header, len, &s);
      s.sensor_id = b[1];
      buf_.consume(total);
      switch (st) {
        case DecodeStatus::kOk:
          ++counters_.samples;
          *out = s;
          break;
        case DecodeStatus::kBadLength:
          ++counters_.bad_length;
          break;
        case DecodeStatus::kUnsupported:
          ++counters_.unsupported;
          break;
        case DecodeStatus::kMissingField:
          ++counters_.missing_field;
          break;
        case DecodeStatus::kNotUnit:
          ++counters_.not_unit;
          break;
        case DecodeStatus::kNonFinite:
          ++counters_.non_finite;
          break;
        default:
          break;
      }
      return st;
    }
  }

  const Counters& counters() const { return counters_; }
  void reset() {
    buf_.clear();
    counters_ = Counters{};
  }

 private:
  BusIdRange ids_;
  detail::ByteBuffer<kCapacity> buf_;
  Counters counters_;
};

// ---- Encoders (tests and simulators).

struct EncodeResult {
  DecodeStatus status;
  size_t size;  // bytes written on kOk, 0 otherwise
};

// A complete Xbus message from bus id `bid` with the given MID and payload; uses the extended
// length form when len > 254 (or when force_extended).
inline EncodeResult encode_message(uint8_t mid, const uint8_t* payload, size_t len, uint8_t* out,
                                   size_t cap, bool force_extended = false,
                                   uint8_t bid = kBusIdMaster) {
  if (len > 0xFFFF || (payload == nullptr && len > 0)) return {DecodeStatus::kBadLength, 0};
  const bool ext = force_extended || len > 254;
  const size_t header = ext ? 6 : 4;
  const size_t total = header + len + 1;
  if (out == nullptr || cap < total) return {DecodeStatus::kBufferTooSmall, 0};
  out[0] = kPreamble;
  out[1] = bid;
  out[2] = mid;
  if (ext) {
    out[3] = kExtendedLength;
    detail::store_be16(out + 4, static_cast<uint16_t>(len));
  } else {
    out[3] = static_cast<uint8_t>(len);
  }
  for (size_t k = 0; k < len; ++k) out[header + k] = payload[k];
  uint8_t sum = 0;
  for (size_t k = 1; k < total - 1; ++k) sum = static_cast<uint8_t>(sum + out[k]);
  out[total - 1] = static_cast<uint8_t>(0x100 - sum);
  return {DecodeStatus::kOk, total};
}

// An MTData2 message: SampleTimeFine (if has_timestamp; ticks = timestamp_us / 100),
// Quaternion (ENU, float32), RateOfTurn (if has_rate).
inline EncodeResult encode_mtdata2(const OrientationSample& s, uint8_t* out, size_t cap,
                                   bool force_extended = false, uint8_t bid = kBusIdMaster) {
  uint8_t payload[3 + 4 + 3 + 16 + 3 + 12];
  size_t n = 0;
  if (s.has_timestamp) {
    detail::store_be16(payload + n, kXdiSampleTimeFine);
    payload[n + 2] = 4;
    detail::store_be32(payload + n + 3, s.timestamp_us / kSampleTimeFineUs);
    n += 7;
  }
  detail::store_be16(payload + n, kXdiQuaternion);
  payload[n + 2] = 16;
  for (int k = 0; k < 4; ++k) detail::store_be_float(payload + n + 3 + 4 * k, s.q_wxyz[k]);
  n += 19;
  if (s.has_rate) {
    detail::store_be16(payload + n, kXdiRateOfTurn);
    payload[n + 2] = 12;
    for (int k = 0; k < 3; ++k) detail::store_be_float(payload + n + 3 + 4 * k, s.rate_rad_s[k]);
    n += 15;
  }
  return encode_message(kMidMtData2, payload, n, out, cap, force_extended, bid);
}

}  // namespace xbus
}  // namespace sensors
}  // namespace suitkf
