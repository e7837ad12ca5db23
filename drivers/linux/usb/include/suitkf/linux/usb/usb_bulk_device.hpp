// A vendor-class USB device as a hal::BytePort over libusb: one bulk OUT pipe for writes, one
// bulk IN pipe for reads. A read returns one bulk transfer's bytes (ended by a short or
// zero-length packet, or by filling `capacity`).
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/linux/usb/usb_enumerate.hpp"
#include "suitkf/linux/usb/usb_vendor_interface.hpp"

namespace suitkf::linux_usb {

struct UsbBulkOptions {
  // A write whose length is a multiple of the OUT max packet size is followed by a zero-length
  // packet, so the device sees where the transfer ends (USB 2.0 section 5.8.3).
  bool terminate_full_writes_with_zlp = true;
};

class UsbBulkDevice final : public hal::BytePort {
 public:
  explicit UsbBulkDevice(UsbMatch match, UsbBulkOptions options = {});
  ~UsbBulkDevice();
  UsbBulkDevice(const UsbBulkDevice&) = delete;
  UsbBulkDevice& operator=(const UsbBulkDevice&) = delete;

  // Finds the device, its vendor bulk interface, detaches a bound kernel driver, claims it.
  hal::IoStatus open();
  // Closes what is left and opens again in a fresh libusb context (see the .cpp for why): the
  // device may be back at another bus address. kNotFound while it is not back yet.
  hal::IoStatus reconnect();
  void close();
  bool is_open() const { return handle_ != nullptr; }

  // Timeouts in milliseconds; 0 is taken as 1 (libusb would read 0 as "wait forever").
  // kDisconnected closes the handle: call reconnect(). A stall clears the halt and reports
  // kIoError; the next transfer on that pipe can succeed. read() returns at least one byte or
  // an error: zero-length transfers are skipped. write() of 0 bytes sends a zero-length packet.
  // Give read() a capacity that is a multiple of the IN max packet size, or a transfer longer
  // than the buffer is kOverflow.
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;

  // Valid while open.
  const VendorBulkInterface& pipe() const { return pipe_; }
  uint8_t bus() const { return bus_; }
  uint8_t address() const { return address_; }
  // How many stalls read() and write() have cleared since construction.
  uint32_t stalls_cleared() const { return stalls_cleared_; }
  // Whether open() detached a kernel driver from the interface (reattached on close()).
  bool detached_kernel_driver() const { return detached_kernel_driver_; }

 private:
  hal::IoStatus open_in_context();
  hal::IoResult transfer(uint8_t endpoint, uint8_t* data, size_t size, uint32_t timeout_ms);
  hal::IoStatus finish(int libusb_error, uint8_t endpoint);

  UsbMatch match_;
  UsbBulkOptions options_;
  struct libusb_context* ctx_ = nullptr;
  struct libusb_device_handle* handle_ = nullptr;
  VendorBulkInterface pipe_;
  uint8_t bus_ = 0;
  uint8_t address_ = 0;
  bool claimed_ = false;
  bool detached_kernel_driver_ = false;
  uint32_t stalls_cleared_ = 0;
};

}  // namespace suitkf::linux_usb
