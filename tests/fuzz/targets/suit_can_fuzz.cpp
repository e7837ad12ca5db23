// libFuzzer target: the suit's own CAN protocol, suit_can::decode and decode_orientation
// (drivers/sensors/include/suitkf/sensors/suit_can.hpp), on CAN frames built from the input
// (can_records.hpp), one after another as the controller's CAN receive loop sees them.
// Properties:
// - a rejected frame leaves *out untouched (the header's contract);
// - SYNC, heartbeat and error frames re-encode to the same id, dlc and data bytes;
// - an orientation is unit to the renormalisation's documented O((n2-1)^2) <= 4e-4, and
//   re-encodes to a frame that decodes within Q14 quantisation plus one renormalisation
//   (|dq| <= 0.5/16384 + 2.1e-4 <= 3e-4 per component, derived in the comment below);
// - decode_orientation agrees with decode.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "can_records.hpp"
#include "fuzz_check.hpp"
#include "suitkf/sensors/suit_can.hpp"

namespace {

using namespace suitkf::sensors;
using suit_can::Message;
using suit_can::MessageKind;

// |q| - 1 after decode: at most 3/8 (n2 - 1)^2 = 1.5e-4 at the 1 % tolerance (Newton step), plus
// float rounding: 4e-4 is the bound the header states.
constexpr double kUnitBound = 4e-4;
// Re-encoding: each component moves by at most half a Q14 step (3.1e-5); the quantised norm is
// then off by at most 1.5e-4 + 2 * 3.1e-5 = 2.1e-4, which the second renormalisation removes.
constexpr float kRoundTripBound = 3e-4f;

bool same_payload(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.dlc != b.dlc || b.extended || b.rtr || b.error) return false;
  return std::memcmp(a.data, b.data, a.dlc) == 0;
}

void check_frame(const CanFrame& f) {
  Message m;
  std::memset(&m, 0xA5, sizeof m);  // no valid kind or node id: any write to it shows
  unsigned char before[sizeof m];
  std::memcpy(before, &m, sizeof m);
  const DecodeStatus s = suit_can::decode(f, &m);
  OrientationSample o;
  const DecodeStatus so = suit_can::decode_orientation(f, 99, &o);
  if (s != DecodeStatus::kOk) {
    FUZZ_CHECK(std::memcmp(before, &m, sizeof m) == 0);
    FUZZ_CHECK(so == s);
    return;
  }
  FUZZ_CHECK(f.dlc <= 8 && !f.extended && !f.rtr && !f.error);
  CanFrame re;
  switch (m.kind) {
    case MessageKind::kSync:
      FUZZ_CHECK(suit_can::encode_sync(m.sync_counter, &re) == DecodeStatus::kOk);
      FUZZ_CHECK(same_payload(f, re));
      FUZZ_CHECK(so == DecodeStatus::kBadId);
      return;
    case MessageKind::kHeartbeat:
      FUZZ_CHECK(suit_can::encode_heartbeat(m.node_id, m.state, &re) == DecodeStatus::kOk);
      FUZZ_CHECK(same_payload(f, re));
      FUZZ_CHECK(so == DecodeStatus::kBadId);
      return;
    case MessageKind::kError:
      FUZZ_CHECK(suit_can::encode_error(m.node_id, m.error, m.error_detail, &re) ==
                 DecodeStatus::kOk);
      FUZZ_CHECK(same_payload(f, re));
      FUZZ_CHECK(so == DecodeStatus::kBadId);
      return;
    case MessageKind::kOrientation:
      break;
  }
  double n2 = 0;
  for (float c : m.q_wxyz) n2 += static_cast<double>(c) * c;
  FUZZ_CHECK(std::fabs(std::sqrt(n2) - 1.0) <= kUnitBound);
  FUZZ_CHECK(so == DecodeStatus::kOk && o.sensor_id == m.node_id && o.counter == 99);
  FUZZ_CHECK(std::memcmp(o.q_wxyz, m.q_wxyz, sizeof o.q_wxyz) == 0);
  FUZZ_CHECK(suit_can::encode_orientation(m.node_id, m.q_wxyz, &re) == DecodeStatus::kOk);
  FUZZ_CHECK(re.id == f.id && re.dlc == f.dlc);
  Message again;
  FUZZ_CHECK(suit_can::decode(re, &again) == DecodeStatus::kOk);
  FUZZ_CHECK(again.kind == MessageKind::kOrientation && again.node_id == m.node_id);
  for (int i = 0; i < 4; ++i)
    FUZZ_CHECK(std::fabs(again.q_wxyz[i] - m.q_wxyz[i]) <= kRoundTripBound);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  CanFrame f;
  while (suitkf::fuzz::next_can_frame(data, size, &f)) check_frame(f);
  return 0;
}
