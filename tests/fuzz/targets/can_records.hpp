// CAN frames built from fuzz bytes, 14 bytes per frame, and the inverse for the seed corpora:
//   [0..3] id, little-endian; only the 11 standard bits unless flag 0x08 keeps all 32
//   [4]    dlc, raw (values above 8 test the decoders' dlc checks)
//   [5]    flags: 0x01 extended, 0x02 remote (rtr), 0x04 error frame, 0x08 raw 32-bit id
//   [6..13] data
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "suitkf/hal/can_frame.hpp"

namespace suitkf::fuzz {

inline constexpr size_t kCanRecordSize = 14;

// Takes the next record from [p, p + n); false when fewer than kCanRecordSize bytes are left.
inline bool next_can_frame(const uint8_t*& p, size_t& n, hal::CanFrame* f) {
  if (n < kCanRecordSize) return false;
  const uint32_t id = static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
                      (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
  const uint8_t flags = p[5];
  *f = hal::CanFrame{};
  f->id = (flags & 0x08) ? id : (id & hal::kCanStandardIdMask);
  f->dlc = p[4];
  f->extended = (flags & 0x01) != 0;
  f->rtr = (flags & 0x02) != 0;
  f->error = (flags & 0x04) != 0;
  for (int i = 0; i < 8; ++i) f->data[i] = p[6 + i];
  p += kCanRecordSize;
  n -= kCanRecordSize;
  return true;
}

inline void append_can_record(const hal::CanFrame& f, std::vector<uint8_t>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(f.id >> (8 * i)));
  out.push_back(f.dlc);
  const bool wide_id = f.id > hal::kCanStandardIdMask;
  out.push_back(static_cast<uint8_t>((f.extended ? 0x01 : 0) | (f.rtr ? 0x02 : 0) |
                                     (f.error ? 0x04 : 0) | (wide_id ? 0x08 : 0)));
  for (int i = 0; i < 8; ++i) out.push_back(f.data[i]);
}

}  // namespace suitkf::fuzz
