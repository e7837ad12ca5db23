// The USB identity of a suitkf controller, shared by the gadget side (boards/linux), the host
// tools (suitkf log's discovery) and the udev rule (data/udev/99-suitkf.rules).
#pragma once

#include <cstdint>

namespace suitkf::protocol {

// pid.codes' test VID/PID (https://pid.codes/1209/0001/): for development and tests. A shipped
// controller needs its own PID allocated; change it here and in the udev rule.
inline constexpr uint16_t kUsbVendorId = 0x1209;
inline constexpr uint16_t kUsbProductId = 0x0001;
// The HID interface's vendor-defined usage page, 64-byte reports without ids.
inline constexpr uint16_t kHidUsagePage = 0xFF00;
inline constexpr uint16_t kHidReportSize = 64;

}  // namespace suitkf::protocol
