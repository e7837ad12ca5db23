// A 32-bit fingerprint of a suit's segment table, sent in the device hello so that the host can
// check that it interprets pose frames with the same skeleton as the firmware (names, parents,
// bone offsets, which segments carry a sensor). FNV-1a: tiny, constexpr, and good enough to tell
// the handful of suits apart; not a security measure.
#pragma once

#include <cstdint>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf {

namespace topology_detail {

constexpr uint32_t kFnvOffset = 2166136261u;
constexpr uint32_t kFnvPrime = 16777619u;

constexpr uint32_t mix_byte(uint32_t h, uint8_t b) { return (h ^ b) * kFnvPrime; }

constexpr uint32_t mix_u32(uint32_t h, uint32_t v) {
  for (int i = 0; i < 4; ++i) h = mix_byte(h, static_cast<uint8_t>(v >> (8 * i)));
  return h;
}

// Offsets enter as whole micrometres so that the same table hashes alike on every FPU.
constexpr int32_t micrometres(float metres) {
  const float um = metres * 1e6f;
  return static_cast<int32_t>(um < 0 ? um - 0.5f : um + 0.5f);
}

}  // namespace topology_detail

constexpr uint32_t topology_hash(const Segment* segments, int count) {
  using namespace topology_detail;
  uint32_t h = mix_u32(kFnvOffset, static_cast<uint32_t>(count));
  for (int i = 0; i < count; ++i) {
    const Segment& s = segments[i];
    for (const char* c = s.name; *c != '\0'; ++c) h = mix_byte(h, static_cast<uint8_t>(*c));
    h = mix_byte(h, 0);
    h = mix_u32(h, static_cast<uint32_t>(static_cast<int32_t>(s.parent)));
    for (float o : s.offset_m) h = mix_u32(h, static_cast<uint32_t>(micrometres(o)));
    h = mix_byte(h, s.has_sensor ? 1 : 0);
  }
  return h;
}

}  // namespace suitkf
