// Decoding of the Xsens MTi 600-series CAN output (classic CAN, standard ids, big-endian).
//
// Sources:
//  - mtidocs.movella.com "CAN messages" (MTi 600-series, Avior, Sirius): basic layout (11- or
//    29-bit id, lowest id wins arbitration, up to 8 bytes, up to 1 Mbps); XCID_Error 0x001
//    (uint8 code, 0x01 = output buffer overflow); XCID_SampleTime 0x005 (uint32, "timestamp
//    expressed in 10 kHz (100 us) clock ticks", Xbus equivalent XDI_SampleTimeFine);
//    XCID_GroupCounter 0x006 (uint16).
//  - The quaternion and rate-of-turn rows of that page were NOT in the excerpt we could read.
//    Their id, layout and scaling below come from the .dbc file Xsens distributes (copy in
//    github.com/jiminghe/Xsens_MTi_CAN_ROS_Driver, config/xsens.dbc):
//      BO_ 33 Quaternion: 8   Q1..Q4 int16, Motorola (big-endian) byte order, factor
//                             3.0517578125e-05 (= 2^-15)
//      BO_ 50 RateOfTurn: 6   gyrX..Z int16 big-endian, factor 0.001953125 (= 2^-9) rad/s
//    i.e. XCID_Quaternion = 0x021, XCID_RateOfTurn = 0x032.
//  - UNCONFIRMED: (1) the scale: the same repository's parser divides by 2^15 - 1 = 32767, not
//    32768 (a 3e-5 relative difference, within our unit tolerance either way); we follow the
//    .dbc. (2) The component order Q1..Q4 = w, x, y, z (scalar first) is assumed from the Xbus
//    equivalent XDI_Quaternion (q0 = real part). (3) The .dbc labels SampleTime "us" while
//    mtidocs says 10 kHz ticks; we follow mtidocs. (4) The ids are the defaults; MT Manager /
//    SetCanOutputConfig can change them, hence the Ids parameter.
//
// Note that with 2^-15 scaling +1.0 is not representable (max 32767/32768): the identity arrives
// as w = 0.99997, which the norm check accepts and the decoder renormalises.
#pragma once

#include <cstdint>

#include "suitkf/sensors/sample.hpp"
#include "suitkf/sensors/suit_can.hpp"  // CanFrame

namespace suitkf {
namespace sensors {
namespace xsens_can {

struct Ids {
  uint32_t error = 0x001;         // confirmed (mtidocs)
  uint32_t sample_time = 0x005;   // confirmed (mtidocs)
  uint32_t quaternion = 0x021;    // from the .dbc, see header comment
  uint32_t rate_of_turn = 0x032;  // from the .dbc
};

constexpr float kQuaternionScale = 1.0f / 32768.0f;  // 2^-15 (.dbc)
constexpr float kRateScale = 1.0f / 512.0f;          // 2^-9 rad/s (.dbc)
constexpr uint8_t kQuaternionDlc = 8;
constexpr uint8_t kRateDlc = 6;
constexpr uint8_t kSampleTimeDlc = 4;
constexpr uint32_t kSampleTimeUs = 100;  // 10 kHz ticks (mtidocs)

inline DecodeStatus check_frame(const CanFrame& f, uint32_t id, uint8_t dlc) {
  if (f.extended || f.error || f.id != id) return DecodeStatus::kBadId;
  if (f.rtr) return DecodeStatus::kUnsupported;
  if (f.dlc != dlc) return DecodeStatus::kBadDlc;
  return DecodeStatus::kOk;
}

// The quaternion message, renormalised, into q_wxyz (see UNCONFIRMED (2) above).
inline DecodeStatus decode_quaternion(const CanFrame& f, float q_wxyz[4], const Ids& ids = Ids{}) {
  if (q_wxyz == nullptr) return DecodeStatus::kBufferTooSmall;
  const DecodeStatus s = check_frame(f, ids.quaternion, kQuaternionDlc);
  if (s != DecodeStatus::kOk) return s;
  float q[4];
  for (int i = 0; i < 4; ++i) {
    q[i] = static_cast<float>(static_cast<int16_t>(detail::load_be16(&f.data[2 * i]))) *
           kQuaternionScale;
  }
  const DecodeStatus qs = detail::check_quaternion(q);
  if (qs != DecodeStatus::kOk) return qs;
  const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const float inv = 1.5f - 0.5f * n2;  // one Newton step of 1/sqrt around 1
  for (int i = 0; i < 4; ++i) q_wxyz[i] = q[i] * inv;
  return DecodeStatus::kOk;
}

inline DecodeStatus decode_rate_of_turn(const CanFrame& f, float rate_rad_s[3],
                                        const Ids& ids = Ids{}) {
  if (rate_rad_s == nullptr) return DecodeStatus::kBufferTooSmall;
  const DecodeStatus s = check_frame(f, ids.rate_of_turn, kRateDlc);
  if (s != DecodeStatus::kOk) return s;
  for (int i = 0; i < 3; ++i) {
    rate_rad_s[i] =
        static_cast<float>(static_cast<int16_t>(detail::load_be16(&f.data[2 * i]))) * kRateScale;
  }
  return DecodeStatus::kOk;
}

// SampleTime in us (ticks * 100, modulo 2^32).
inline DecodeStatus decode_sample_time(const CanFrame& f, uint32_t* timestamp_us,
                                       const Ids& ids = Ids{}) {
  if (timestamp_us == nullptr) return DecodeStatus::kBufferTooSmall;
  const DecodeStatus s = check_frame(f, ids.sample_time, kSampleTimeDlc);
  if (s != DecodeStatus::kOk) return s;
  *timestamp_us = detail::load_be32(f.data) * kSampleTimeUs;
  return DecodeStatus::kOk;
}

// Test encoder for the quaternion message (round to nearest, saturate at +32767).
inline DecodeStatus encode_quaternion(const float q_wxyz[4], CanFrame* out,
                                      const Ids& ids = Ids{}) {
  if (q_wxyz == nullptr || out == nullptr) return DecodeStatus::kBufferTooSmall;
  const DecodeStatus qs = detail::check_quaternion(q_wxyz);
  if (qs != DecodeStatus::kOk) return qs;
  *out = CanFrame{};
  out->id = ids.quaternion;
  out->dlc = kQuaternionDlc;
  for (int i = 0; i < 4; ++i) {
    const int16_t v = detail::saturate_round_i16(q_wxyz[i] / kQuaternionScale);
    detail::store_be16(&out->data[2 * i], static_cast<uint16_t>(v));
  }
  return DecodeStatus::kOk;
}

// Groups the per-message frames of one sample. The MTi sends one frame per enabled output per
// sample; the order inside a group is not documented in what we read, so a group is closed by
// the next SampleTime frame (enable SampleTime, as the Xsens CAN ROS driver's README requires
// for the same reason). poll-free: push() returns kOk when it closed a group holding a
// quaternion and wrote it to *out, kNeedMore otherwise, or the frame's decode error.
class Assembler {
 public:
  explicit Assembler(const Ids& ids = Ids{}) : ids_(ids) {}

  DecodeStatus push(const CanFrame& f, OrientationSample* out) {
    if (out == nullptr) return DecodeStatus::kBufferTooSmall;
    if (!f.extended && f.id == ids_.sample_time) {
      uint32_t t = 0;
      const DecodeStatus s = decode_sample_time(f, &t, ids_);
      if (s != DecodeStatus::kOk) return s;
      const bool emit = have_q_;
      if (emit) *out = pending_;
      pending_ = OrientationSample{};
      pending_.has_timestamp = true;
      pending_.timestamp_us = t;
      have_q_ = false;
      return emit ? DecodeStatus::kOk : DecodeStatus::kNeedMore;
    }
    if (!f.extended && f.id == ids_.quaternion) {
      const DecodeStatus s = decode_quaternion(f, pending_.q_wxyz, ids_);
      if (s != DecodeStatus::kOk) return s;
      have_q_ = true;
      return DecodeStatus::kNeedMore;
    }
    if (!f.extended && f.id == ids_.rate_of_turn) {
      const DecodeStatus s = decode_rate_of_turn(f, pending_.rate_rad_s, ids_);
      if (s != DecodeStatus::kOk) return s;
      pending_.has_rate = true;
      return DecodeStatus::kNeedMore;
    }
    return DecodeStatus::kNeedMore;  // other outputs: ignored
  }

 private:
  Ids ids_;
  OrientationSample pending_;
  bool have_q_ = false;
};

}  // namespace xsens_can
}  // namespace sensors
}  // namespace suitkf
