// A HID device through hidapi's hidraw backend, as a hal::BytePort: write() sends output
// reports, read() returns one input report; feature reports on the side.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/linux/hid/hid_enumerate.hpp"

typedef struct hid_device_ hid_device;

namespace suitkf::linux_hid {

// hidapi 0.13 cannot return the report descriptor, so the caller states the layout.
struct HidReportLayout {
  uint8_t report_id = 0;           // 0: the device uses no report ids
  size_t output_report_size = 64;  // bytes of data per output report, without the id
};

class HidDevice final : public hal::BytePort {
 public:
  explicit HidDevice(HidMatch match, HidReportLayout layout = {});
  ~HidDevice();
  HidDevice(const HidDevice&) = delete;
  HidDevice& operator=(const HidDevice&) = delete;

  // Opens the first device that enumerate(match) lists.
  hal::IoStatus open();
  // Opens a /dev/hidrawN path directly; info() then holds only the path.
  hal::IoStatus open_path(const std::string& path);
  // Closes and opens again by the match (the hidraw number usually changes on a replug);
  // kNotFound while the device is not back. After open_path() without a match: the same path.
  hal::IoStatus reconnect();
  void close();
  bool is_open() const { return dev_ != nullptr; }
  const HidDeviceInfo& info() const { return info_; }

  // One input report (with the report id first if the device numbers its reports); capacity
  // should be the input report size. kTimeout with 0 bytes when none came. A failed read means
  // the hidraw node is gone: kDisconnected, and the handle is closed.
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  // Splits `src` into output reports of output_report_size bytes, the last one padded with
  // zeros (a COBS-framed stream skips them). hidraw writes block in the kernel (usbhid's own
  // timeout), so timeout_ms is not used. bytes counts data bytes of `src` sent.
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;

  // A raw output report, report[0] the report id (0 without ids), exactly as hidraw takes it.
  hal::IoResult write_report(const uint8_t* report, size_t size);
  // Feature reports: report[0] / dst[0] is the report id, as on the wire; bytes include it.
  hal::IoResult get_feature_report(uint8_t report_id, uint8_t* dst, size_t capacity);
  hal::IoResult send_feature_report(const uint8_t* report, size_t size);

 private:
  hal::IoStatus open_hidraw(const std::string& path);
  hal::IoResult failed(int err);

  HidMatch match_;
  HidReportLayout layout_;
  bool by_path_ = false;
  HidDeviceInfo info_;
  hid_device* dev_ = nullptr;
  std::vector<uint8_t> report_;  // report id + one output report, sized once
};

}  // namespace suitkf::linux_hid
