// libFuzzer target: the Xsens MTi CAN decoders and their Assembler
// (drivers/sensors/include/suitkf/sensors/xsens_can.hpp), on CAN frames built from the input
// (can_records.hpp) and pushed through one Assembler as the controller's CAN loop does.
//
// Input: byte 0 bit 0 selects identifiers from the next 8 bytes (4 x u16, 11-bit) instead of the
// defaults, as SetCanOutputConfig can change them; then 14-byte frame records.
// Properties:
// - a decoded quaternion is unit to 4e-4 (one Newton step at the 1 % tolerance) and re-encodes
//   to a frame that decodes within 3e-4 per component (2^-15 quantisation and a renormalisation);
// - a decoded rate is finite and within the int16 * 2^-9 range;
// - the Assembler keeps its documented contract against a model built from the per-frame
//   decoders: kOk exactly when a SampleTime frame closes a group holding a quaternion, and then
//   the group's last good quaternion, rate and the opening SampleTime; otherwise kNeedMore or the
//   frame's own decode error, with *out untouched;
// - resynchronisation: after any frames, SampleTime, quaternion, SampleTime yields that
//   quaternion with the first SampleTime's timestamp (when the quaternion and SampleTime ids
//   differ; a configuration that maps both to one id cannot tell them apart).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "can_records.hpp"
#include "fuzz_check.hpp"
#include "suitkf/sensors/xsens_can.hpp"

namespace {

using namespace suitkf::sensors;
using xsens_can::Ids;

constexpr double kUnitBound = 4e-4;
constexpr float kRoundTripBound = 3e-4f;
constexpr float kMaxRate = 32768.0f * xsens_can::kRateScale;

// What the Assembler should hold, from the per-frame decoders alone.
struct GroupModel {
  bool have_q = false;
  float q[4] = {1, 0, 0, 0};
  bool has_rate = false;
  float rate[3] = {0, 0, 0};
  bool has_timestamp = false;
  uint32_t timestamp_us = 0;
};

bool bits_equal(const float* a, const float* b, int n) {
  return std::memcmp(a, b, sizeof(float) * n) == 0;
}

void check_decoders(const CanFrame& f, const Ids& ids) {
  float q[4];
  if (xsens_can::decode_quaternion(f, q, ids) == DecodeStatus::kOk) {
    double n2 = 0;
    for (float c : q) n2 += static_cast<double>(c) * c;
    FUZZ_CHECK(std::fabs(std::sqrt(n2) - 1.0) <= kUnitBound);
    CanFrame re;
    FUZZ_CHECK(xsens_can::encode_quaternion(q, &re, ids) == DecodeStatus::kOk);
    float again[4];
    FUZZ_CHECK(xsens_can::decode_quaternion(re, again, ids) == DecodeStatus::kOk);
    for (int i = 0; i < 4; ++i) FUZZ_CHECK(std::fabs(again[i] - q[i]) <= kRoundTripBound);
  }
  float rate[3];
  if (xsens_can::decode_rate_of_turn(f, rate, ids) == DecodeStatus::kOk) {
    for (float r : rate) FUZZ_CHECK(std::fabs(r) <= kMaxRate);
  }
}

// Pushes one frame and checks the result against the model, then advances the model.
DecodeStatus push_checked(xsens_can::Assembler& a, GroupModel& g, const CanFrame& f, const Ids& ids,
                          OrientationSample* emitted) {
  OrientationSample out;
  std::memset(&out, 0x5A, sizeof out);
  unsigned char before[sizeof out];
  std::memcpy(before, &out, sizeof out);
  const DecodeStatus r = a.push(f, &out);
  DecodeStatus expected = DecodeStatus::kNeedMore;
  if (!f.extended && f.id == ids.sample_time) {
    uint32_t t = 0;
    const DecodeStatus s = xsens_can::decode_sample_time(f, &t, ids);
    if (s != DecodeStatus::kOk) {
      expected = s;
    } else {
      if (g.have_q) {
        expected = DecodeStatus::kOk;
        FUZZ_CHECK(r == DecodeStatus::kOk);
        FUZZ_CHECK(bits_equal(out.q_wxyz, g.q, 4));
        FUZZ_CHECK(out.has_rate == g.has_rate);
        if (g.has_rate) FUZZ_CHECK(bits_equal(out.rate_rad_s, g.rate, 3));
        FUZZ_CHECK(out.has_timestamp == g.has_timestamp);
        if (g.has_timestamp) FUZZ_CHECK(out.timestamp_us == g.timestamp_us);
      }
      g = GroupModel{};
      g.has_timestamp = true;
      g.timestamp_us = t;
    }
  } else if (!f.extended && f.id == ids.quaternion) {
    float q[4];
    expected = xsens_can::decode_quaternion(f, q, ids);
    if (expected == DecodeStatus::kOk) {
      expected = DecodeStatus::kNeedMore;
      std::memcpy(g.q, q, sizeof q);
      g.have_q = true;
    }
  } else if (!f.extended && f.id == ids.rate_of_turn) {
    float rate[3];
    expected = xsens_can::decode_rate_of_turn(f, rate, ids);
    if (expected == DecodeStatus::kOk) {
      expected = DecodeStatus::kNeedMore;
      std::memcpy(g.rate, rate, sizeof rate);
      g.has_rate = true;
    }
  }
  FUZZ_CHECK(r == expected);
  if (r != DecodeStatus::kOk) FUZZ_CHECK(std::memcmp(before, &out, sizeof out) == 0);
  if (r == DecodeStatus::kOk && emitted != nullptr) *emitted = out;
  return r;
}

CanFrame sample_time_frame(uint32_t ticks, const Ids& ids) {
  CanFrame f;
  f.id = ids.sample_time;
  f.dlc = xsens_can::kSampleTimeDlc;
  detail::store_be32(f.data, ticks);
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  Ids ids;
  const bool custom = (data[0] & 1) != 0;
  ++data;
  --size;
  if (custom) {
    if (size < 8) return 0;
    uint32_t* fields[4] = {&ids.error, &ids.sample_time, &ids.quaternion, &ids.rate_of_turn};
    for (int i = 0; i < 4; ++i) {
      *fields[i] =
          (static_cast<uint32_t>(data[2 * i]) | (static_cast<uint32_t>(data[2 * i + 1]) << 8)) &
          suitkf::hal::kCanStandardIdMask;
    }
    data += 8;
    size -= 8;
  }
  xsens_can::Assembler assembler(ids);
  GroupModel model;
  CanFrame f;
  while (suitkf::fuzz::next_can_frame(data, size, &f)) {
    check_decoders(f, ids);
    push_checked(assembler, model, f, ids, nullptr);
  }

  if (ids.quaternion == ids.sample_time) return 0;
  const float q_in[4] = {0.5f, -0.5f, 0.5f, 0.5f};
  CanFrame q_frame;
  FUZZ_CHECK(xsens_can::encode_quaternion(q_in, &q_frame, ids) == DecodeStatus::kOk);
  float q_expected[4];
  FUZZ_CHECK(xsens_can::decode_quaternion(q_frame, q_expected, ids) == DecodeStatus::kOk);
  push_checked(assembler, model, sample_time_frame(4562336, ids), ids, nullptr);
  FUZZ_CHECK(push_checked(assembler, model, q_frame, ids, nullptr) == DecodeStatus::kNeedMore);
  OrientationSample s;
  FUZZ_CHECK(push_checked(assembler, model, sample_time_frame(4562337, ids), ids, &s) ==
             DecodeStatus::kOk);
  FUZZ_CHECK(bits_equal(s.q_wxyz, q_expected, 4));
  FUZZ_CHECK(s.has_timestamp && s.timestamp_us == 4562336u * xsens_can::kSampleTimeUs);
  FUZZ_CHECK(!s.has_rate);
  return 0;
}
