// A classic CAN 2.0 frame as it crosses the HAL, independent of SocketCAN's or an MCU's layout.
#pragma once

#include <cstdint>

namespace suitkf::hal {

inline constexpr uint32_t kCanStandardIdMask = 0x7FFu;
inline constexpr uint32_t kCanExtendedIdMask = 0x1FFFFFFFu;
inline constexpr uint8_t kCanMaxDlc = 8;

struct CanFrame {
  uint32_t id = 0;  // 11-bit, or 29-bit when `extended`
  uint8_t dlc = 0;  // 0..8 data bytes
  uint8_t data[8] = {};
  bool extended = false;
  bool rtr = false;
  // An error frame reported by the controller (SocketCAN CAN_ERR_FLAG): `id` then holds the
  // error class bits and `data` the details, as in linux/can/error.h.
  bool error = false;
};

}  // namespace suitkf::hal
