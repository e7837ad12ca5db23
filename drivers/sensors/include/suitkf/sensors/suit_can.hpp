// The suit's own CAN protocol (our design, not a standard): classic CAN 2.0A, 11-bit ids,
// at most 8 data bytes, 1 Mbit/s. Identifier plan borrowed from CANopen's predefined connection
// set (CiA 301): SYNC 0x080, EMCY 0x080 + node, TPDO1 0x180 + node, heartbeat 0x700 + node,
// so a generic CANopen bus analyser labels our frames sensibly. It is NOT CANopen: no SDO, no
// NMT commands, no object dictionary.
//
//   id            dlc  payload                              sender
//   0x080         1    [0] sample counter (uint8, wraps)    controller: starts a sampling instant
//   0x080 + n     2    [0] error code, [1] detail           node n (1..127): error report
//   0x180 + n     8    w,x,y,z int16 little-endian, Q14     node n: orientation q_world_node
//   0x700 + n     1    [0] state (CANopen NMT codes)        node n: heartbeat
//
// Quaternion encoding: 4 x int16 Q14 (1.0 = 16384, range [-2, 2)), little-endian as in CANopen.
// Resolution 6.1e-5 per component, i.e. about 2 * 6.1e-5 rad = 0.007 deg of rotation, far below
// the sensors' accuracy (~0.5..1 deg). We chose it over smallest-three (3 x 19 bit + 2 bit index
// in 64 bits, ~4x finer) because (a) the fourth component is redundant, so the decoder can check
// the norm and reject a corrupted or mis-scaled frame (CRC-15 catches bus errors, not sender
// bugs), (b) encode/decode are branch-free integer ops on a Cortex-M0 node, (c) resolution is
// already not the limiting error.
//
// Timing: a node answers the SYNC with counter k using the orientation it sampled at that SYNC;
// the frame has no room for the counter, so the controller attributes every 0x180+n frame
// received between SYNC k and SYNC k+1 to instant k (and drops a node's second frame in a
// window). See docs/sensor_protocols.md.
//
// Bus load, 23 nodes at 240 Hz at 1 Mbit/s (arithmetic repeated in docs/sensor_protocols.md):
//   Classic base frame with n data bytes: SOF 1 + id 11 + RTR 1 + IDE 1 + r0 1 + DLC 4
//   + data 8n + CRC 15 + CRC delimiter 1 + ACK 2 + EOF 7 = 44 + 8n bits, + 3 bits intermission
//   = 47 + 8n. Stuff bits occur only from SOF to the end of the CRC (34 + 8n bits); worst case
//   one per 4 bits after the first: floor((34 + 8n - 1) / 4).
//   n = 8: 44 + 64 = 108, + 3 = 111 bits nominal, + floor(97/4) = 24 stuff bits = 135 bits.
//   n = 1: 44 + 8 = 52, + 3 = 55 bits nominal, + floor(41/4) = 10 = 65 bits.
//   Per second: orientation 23 * 240 * 135 = 745 200 bits; SYNC 240 * 65 = 15 600 bits;
//   heartbeat at 10 Hz per node 23 * 10 * 65 = 14 950 bits; total 775 750 bits/s = 77.6 % of
//   the bus worst case (63.9 % without stuffing: 612 720 + 13 200 + 12 650 = 638 570).
//   Per 4167 us SYNC period: 65 + 23 * 135 = 3170 us = 76 % worst case. It fits, with little
//   margin for retransmissions; see the doc for the options (CAN FD, two buses, 200 Hz).
#pragma once

#include <cstdint>

#include "suitkf/hal/can_frame.hpp"
#include "suitkf/sensors/sample.hpp"

namespace suitkf {
namespace sensors {

// The HAL owns the frame type; the decoders take it as it crosses the CAN port.
using CanFrame = hal::CanFrame;

namespace suit_can {

constexpr uint32_t kSyncId = 0x080;
constexpr uint32_t kErrorBase = 0x080;        // + node id
constexpr uint32_t kOrientationBase = 0x180;  // + node id
constexpr uint32_t kHeartbeatBase = 0x700;    // + node id
constexpr uint8_t kMinNodeId = 1;
constexpr uint8_t kMaxNodeId = 127;
constexpr uint8_t kSyncDlc = 1;
constexpr uint8_t kErrorDlc = 2;
constexpr uint8_t kOrientationDlc = 8;
constexpr uint8_t kHeartbeatDlc = 1;
constexpr float kQ14One = 16384.0f;

// Heartbeat states: the CANopen NMT state codes (CiA 301), so analysers decode them.
enum class NodeState : uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

// Error codes of the 0x080 + n frame (ours). The detail byte is code specific.
enum class NodeError : uint8_t {
  kSensorTimeout = 1,   // the node's IMU stopped answering; detail: consecutive misses (sat.)
  kSensorChecksum = 2,  // the IMU link delivered a corrupt frame; detail: count (saturating)
  kFilterDiverged = 3,  // the node's on-board fusion reset itself
  kSyncMissed = 4,      // no SYNC for > 2 periods; detail: periods missed (saturating)
  kBrownout = 5,        // supply dipped; detail: minimum voltage in 0.1 V
  kTxOverrun = 6,       // the node could not send its frame before the next SYNC
};
constexpr uint8_t kMaxErrorCode = 6;

enum class MessageKind : uint8_t { kSync, kOrientation, kHeartbeat, kError };

struct Message {
  MessageKind kind = MessageKind::kSync;
  uint8_t node_id = 0;                          // 0 for SYNC
  uint8_t sync_counter = 0;                     // kSync
  float q_wxyz[4] = {1.0f, 0.0f, 0.0f, 0.0f};   // kOrientation, normalised
  NodeState state = NodeState::kBootUp;         // kHeartbeat
  NodeError error = NodeError::kSensorTimeout;  // kError
  uint8_t error_detail = 0;                     // kError
};

inline bool valid_node(uint8_t node_id) { return node_id >= kMinNodeId && node_id <= kMaxNodeId; }

inline bool valid_state(uint8_t s) { return s == 0x00 || s == 0x04 || s == 0x05 || s == 0x7F; }

// ---- Encoders (node and controller side). Each validates its inputs.

inline DecodeStatus encode_sync(uint8_t counter, CanFrame* out) {
  if (out == nullptr) return DecodeStatus::kBufferTooSmall;
  *out = CanFrame{};
  out->id = kSyncId;
  out->dlc = kSyncDlc;
  out->data[0] = counter;
  return DecodeStatus::kOk;
}

// Encodes q_world_node. Rejects a non-finite or non-unit input rather than sending it.
inline DecodeStatus encode_orientation(uint8_t node_id, const float q_wxyz[4], CanFrame* out) {
  if (out == nullptr || q_wxyz == nullptr) return DecodeStatus::kBufferTooSmall;
  if (!valid_node(node_id)) return DecodeStatus::kBadId;
  const DecodeStatus qs = detail::check_quaternion(q_wxyz);
  if (qs != DecodeStatus::kOk) return qs;
  *out = CanFrame{};
  out->id = kOrientationBase + node_id;
  out->dlc = kOrientationDlc;
  for (int i = 0; i < 4; ++i) {
    const int16_t v = detail::saturate_round_i16(q_wxyz[i] * kQ14One);
    detail::store_le16(&out->data[2 * i], static_cast<uint16_t>(v));
  }
  return DecodeStatus::kOk;
}

inline DecodeStatus encode_heartbeat(uint8_t node_id, NodeState state, CanFrame* out) {
  if (out == nullptr) return DecodeStatus::kBufferTooSmall;
  if (!valid_node(node_id)) return DecodeStatus::kBadId;
  if (!valid_state(static_cast<uint8_t>(state))) return DecodeStatus::kOutOfRange;
  *out = CanFrame{};
  out->id = kHeartbeatBase + node_id;
  out->dlc = kHeartbeatDlc;
  out->data[0] = static_cast<uint8_t>(state);
  return DecodeStatus::kOk;
}

inline DecodeStatus encode_error(uint8_t node_id, NodeError error, uint8_t detail_byte,
                                 CanFrame* out) {
  if (out == nullptr) return DecodeStatus::kBufferTooSmall;
  if (!valid_node(node_id)) return DecodeStatus::kBadId;
  const uint8_t code = static_cast<uint8_t>(error);
  if (code < 1 || code > kMaxErrorCode) return DecodeStatus::kOutOfRange;
  *out = CanFrame{};
  out->id = kErrorBase + node_id;
  out->dlc = kErrorDlc;
  out->data[0] = code;
  out->data[1] = detail_byte;
  return DecodeStatus::kOk;
}

// ---- Decoder (controller side).
//
// Rejections, each with its own status: extended ids, controller error frames and ids outside our
// four ranges -> kBadId (includes node id 0 in the heartbeat/orientation ranges); remote frames ->
// kUnsupported; wrong dlc -> kBadDlc; |q| off by more than kUnitNormTolerance -> kNotUnit; unknown
// heartbeat state or error code -> kOutOfRange. On any rejection *out is left untouched.
inline DecodeStatus decode(const CanFrame& f, Message* out) {
  if (out == nullptr) return DecodeStatus::kBufferTooSmall;
  if (f.extended || f.error || f.id > 0x7FF) return DecodeStatus::kBadId;
  if (f.rtr) return DecodeStatus::kUnsupported;
  if (f.dlc > 8) return DecodeStatus::kBadDlc;
  Message m;
  if (f.id == kSyncId) {
    if (f.dlc != kSyncDlc) return DecodeStatus::kBadDlc;
    m.kind = MessageKind::kSync;
    m.sync_counter = f.data[0];
    *out = m;
    return DecodeStatus::kOk;
  }
  if (f.id > kErrorBase && f.id <= kErrorBase + kMaxNodeId) {
    if (f.dlc != kErrorDlc) return DecodeStatus::kBadDlc;
    if (f.data[0] < 1 || f.data[0] > kMaxErrorCode) return DecodeStatus::kOutOfRange;
    m.kind = MessageKind::kError;
    m.node_id = static_cast<uint8_t>(f.id - kErrorBase);
    m.error = static_cast<NodeError>(f.data[0]);
    m.error_detail = f.data[1];
    *out = m;
    return DecodeStatus::kOk;
  }
  if (f.id > kOrientationBase && f.id <= kOrientationBase + kMaxNodeId) {
    if (f.dlc != kOrientationDlc) return DecodeStatus::kBadDlc;
    float q[4];
    for (int i = 0; i < 4; ++i) {
      q[i] = static_cast<float>(static_cast<int16_t>(detail::load_le16(&f.data[2 * i]))) / kQ14One;
    }
    const DecodeStatus qs = detail::check_quaternion(q);
    if (qs != DecodeStatus::kOk) return qs;
    // Renormalise without <cmath>: one Newton step of 1/sqrt(n2) around 1 is exact to
    // O((n2-1)^2) <= 4e-4 at the tolerance bound and ~1e-8 for honest Q14 rounding.
    const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    const float inv = 1.5f - 0.5f * n2;
    m.kind = MessageKind::kOrientation;
    m.node_id = static_cast<uint8_t>(f.id - kOrientationBase);
    for (int i = 0; i < 4; ++i) m.q_wxyz[i] = q[i] * inv;
    *out = m;
    return DecodeStatus::kOk;
  }
  if (f.id > kHeartbeatBase && f.id <= kHeartbeatBase + kMaxNodeId) {
    if (f.dlc != kHeartbeatDlc) return DecodeStatus::kBadDlc;
    if (!valid_state(f.data[0])) return DecodeStatus::kOutOfRange;
    m.kind = MessageKind::kHeartbeat;
    m.node_id = static_cast<uint8_t>(f.id - kHeartbeatBase);
    m.state = static_cast<NodeState>(f.data[0]);
    *out = m;
    return DecodeStatus::kOk;
  }
  return DecodeStatus::kBadId;
}

// Convenience: an orientation frame straight into the common sample (sensor_id = node id,
// counter = the SYNC counter the caller attributes the frame to).
inline DecodeStatus decode_orientation(const CanFrame& f, uint8_t sync_counter,
                                       OrientationSample* out) {
  if (out == nullptr) return DecodeStatus::kBufferTooSmall;
  Message m;
  const DecodeStatus s = decode(f, &m);
  if (s != DecodeStatus::kOk) return s;
  if (m.kind != MessageKind::kOrientation) return DecodeStatus::kBadId;
  OrientationSample o;
  o.sensor_id = m.node_id;
  o.counter = sync_counter;
  for (int i = 0; i < 4; ++i) o.q_wxyz[i] = m.q_wxyz[i];
  *out = o;
  return DecodeStatus::kOk;
}

// ---- Bus-load arithmetic, as constexpr so the test pins the numbers in the comment above.

// Bits of a classic base-format data frame with n data bytes, including 3 bits intermission;
// worst_case adds the maximum number of stuff bits.
constexpr uint32_t classic_frame_bits(uint32_t n, bool worst_case) {
  return 47u + 8u * n + (worst_case ? (34u + 8u * n - 1u) / 4u : 0u);
}

// Bits per second on the bus for `nodes` nodes answering each SYNC at `rate_hz`, with a
// 1-byte heartbeat from every node at `heartbeat_hz`.
constexpr uint32_t suit_bus_bits_per_s(uint32_t nodes, uint32_t rate_hz, uint32_t heartbeat_hz,
                                       bool worst_case) {
  return nodes * rate_hz * classic_frame_bits(8, worst_case) +
         rate_hz * classic_frame_bits(1, worst_case) +
         nodes * heartbeat_hz * classic_frame_bits(1, worst_case);
}

}  // namespace suit_can
}  // namespace sensors
}  // namespace suitkf
