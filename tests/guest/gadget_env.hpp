// What the kernel guest provides to a test program running inside it (tests/guest/README.md).
// The guest's /init sets this up before it runs the test: the contract between the guest image
// and the in-guest transport tests. Host side = the real Linux USB host stack on dummy_hcd;
// gadget side = configfs functions served by the echo peers that /init starts.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace suitkf::guest {

// pid.codes test VID/PID (https://pid.codes/1209/0001/): for tests only, never for a product.
inline constexpr uint16_t kVendorId = 0x1209;
inline constexpr uint16_t kProductId = 0x0001;
inline constexpr const char* kManufacturer = "suitkf";
inline constexpr const char* kProduct = "suitkf guest gadget";
inline constexpr const char* kSerial = "guest-0001";

inline constexpr const char* kGadgetUdcFile = "/sys/kernel/config/usb_gadget/suitkf/UDC";
inline constexpr const char* kUdcName = "dummy_udc.0";

// acm.usb0: host side /dev/ttyACM0, gadget side /dev/ttyGS0 (raw mode). The peer echoes every
// byte back.
inline constexpr const char* kAcmHostPath = "/dev/ttyACM0";
// hid.usb0: vendor usage page 0xFF00, usage 0x01, 64-byte input and output reports without
// report ids, gadget side /dev/hidg0. The peer answers each output report with the same 64 bytes
// as an input report. GET_REPORT(feature) is answered by the kernel's f_hid (zeros in 6.1).
inline constexpr uint16_t kHidUsagePage = 0xFF00;
inline constexpr size_t kHidReportSize = 64;
// ffs.vendor: one interface of class 0xFF (vendor), bulk IN 0x81 and bulk OUT 0x02 (64 bytes at
// full speed, 512 at high speed). The peer echoes every OUT transfer back on IN.
// Why OUT is 0x02: the host sees the addresses dummy_hcd's endpoints have, in the order autoconfig
// hands them out: the first bulk IN is ep1in (0x81), so ffs.vendor binds first; its OUT is then
// ep2out, because ep1out comes after ep2out, ep7out and ep12out in the driver's list. Asking for
// 0x01 with FUNCTIONFS_VIRTUAL_ADDR makes 6.1's f_fs fail SET_CONFIGURATION (-EIO). Drivers find
// the endpoints from the vendor interface's descriptors anyway.
inline constexpr uint8_t kVendorInterfaceClass = 0xFF;
inline constexpr uint8_t kBulkInEndpoint = 0x81;
inline constexpr uint8_t kGuestBulkOutEndpoint = 0x02;
// The UART path: /dev/ttyS1 is a 16550 of the guest machine whose far end echoes every byte.
inline constexpr const char* kUartPath = "/dev/ttyS1";
// SocketCAN: vcan0 is up, with nobody else on it.
inline constexpr const char* kCanInterface = "vcan0";

inline bool write_sysfs(const char* path, const char* value) {
  FILE* f = std::fopen(path, "w");
  if (f == nullptr) return false;
  const bool ok = std::fputs(value, f) >= 0;
  return std::fclose(f) == 0 && ok;
}

inline void sleep_ms(long ms) {
  timespec t{ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, nullptr);
}

// Unplugs the whole gadget (every function) by unbinding it from the UDC, as pulling the cable.
inline bool unplug() { return write_sysfs(kGadgetUdcFile, "\n"); }
// Plugs it back in. The host side re-enumerates asynchronously: callers retry their reconnect.
inline bool replug() { return write_sysfs(kGadgetUdcFile, kUdcName); }

}  // namespace suitkf::guest
