#include "suitkf/linux/usb/usb_bulk_device.hpp"

#include <libusb.h>

#include <chrono>
#include <climits>
#include <utility>

#include "suitkf/linux/usb/usb_status.hpp"

namespace suitkf::linux_usb {
namespace {

unsigned int libusb_timeout(uint32_t timeout_ms) { return timeout_ms == 0 ? 1u : timeout_ms; }

}  // namespace

UsbBulkDevice::UsbBulkDevice(UsbMatch match, UsbBulkOptions options)
    : match_(std::move(match)), options_(options) {}

UsbBulkDevice::~UsbBulkDevice() {
  close();
  if (ctx_ != nullptr) libusb_exit(ctx_);
}

hal::IoStatus UsbBulkDevice::open() {
  if (handle_ != nullptr) return hal::IoStatus::kOk;
  if (ctx_ == nullptr) {
    const int r = libusb_init(&ctx_);
    if (r != LIBUSB_SUCCESS) {
      ctx_ = nullptr;
      return status_from_libusb(r);
    }
  }
  return open_in_context();
}

// libusb keeps its device list up to date from hotplug events (udev or netlink). Where no udev
// daemon runs (the test guest, minimal boards) a context never sees a replugged device, so a
// reconnect starts a new context, which scans sysfs afresh.
hal::IoStatus UsbBulkDevice::reconnect() {
  close();
  if (ctx_ != nullptr) {
    libusb_exit(ctx_);
    ctx_ = nullptr;
  }
  return open();
}

hal::IoStatus UsbBulkDevice::open_in_context() {
  libusb_device_handle* handle = nullptr;
  hal::IoStatus s = open_first_match(ctx_, match_, &handle);
  if (s != hal::IoStatus::kOk) return s;
  handle_ = handle;
  libusb_device* dev = libusb_get_device(handle_);
  bus_ = libusb_get_bus_number(dev);
  address_ = libusb_get_device_address(dev);

  libusb_config_descriptor* config = nullptr;
  int r = libusb_get_active_config_descriptor(dev, &config);
  if (r != LIBUSB_SUCCESS) {
    close();
    return status_from_libusb(r);
  }
  s = find_vendor_bulk_interface(*config, &pipe_);
  libusb_free_config_descriptor(config);
  if (s != hal::IoStatus::kOk) {
    close();
    return s;
  }

  // 1 means a kernel driver is bound; 0 none; LIBUSB_ERROR_NOT_SUPPORTED off Linux.
  if (libusb_kernel_driver_active(handle_, pipe_.interface_number) == 1) {
    r = libusb_detach_kernel_driver(handle_, pipe_.interface_number);
    if (r != LIBUSB_SUCCESS) {
      close();
      return status_from_libusb(r);
    }
    detached_kernel_driver_ = true;
  }
  r = libusb_claim_interface(handle_, pipe_.interface_number);
  if (r != LIBUSB_SUCCESS) {
    close();
    return status_from_libusb(r);
  }
  claimed_ = true;
  if (pipe_.alternate_setting != 0) {
    r = libusb_set_interface_alt_setting(handle_, pipe_.interface_number, pipe_.alternate_setting);
    if (r != LIBUSB_SUCCESS) {
      close();
      return status_from_libusb(r);
    }
  }
  return hal::IoStatus::kOk;
}

void UsbBulkDevice::close() {
  if (handle_ == nullptr) return;
  // On a device that is gone these fail with NO_DEVICE; nothing is left to undo then.
  if (claimed_) libusb_release_interface(handle_, pipe_.interface_number);
  if (detached_kernel_driver_) libusb_attach_kernel_driver(handle_, pipe_.interface_number);
  libusb_close(handle_);
  handle_ = nullptr;
  claimed_ = false;
}

hal::IoStatus UsbBulkDevice::finish(int libusb_error, uint8_t endpoint) {
  if (libusb_error == LIBUSB_ERROR_PIPE) {
    // The device halted the endpoint; clearing it also resets the data toggle on both sides.
    if (libusb_clear_halt(handle_, endpoint) == LIBUSB_SUCCESS) ++stalls_cleared_;
  }
  const hal::IoStatus s = status_from_libusb(libusb_error);
  if (s == hal::IoStatus::kDisconnected) close();
  return s;
}

hal::IoResult UsbBulkDevice::transfer(uint8_t endpoint, uint8_t* data, size_t size,
                                      uint32_t timeout_ms) {
  if (handle_ == nullptr) return {hal::IoStatus::kDisconnected, 0};
  if (size > static_cast<size_t>(INT_MAX)) return {hal::IoStatus::kInvalidArgument, 0};
  int moved = 0;
  const int r = libusb_bulk_transfer(handle_, endpoint, data, static_cast<int>(size), &moved,
                                     libusb_timeout(timeout_ms));
  return {finish(r, endpoint), static_cast<size_t>(moved)};
}

hal::IoResult UsbBulkDevice::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (dst == nullptr || capacity == 0) return {hal::IoStatus::kInvalidArgument, 0};
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
    const uint32_t left_ms = left.count() > 0 ? static_cast<uint32_t>(left.count()) : 0;
    const hal::IoResult r = transfer(pipe_.in_endpoint, dst, capacity, left_ms);
    // A transfer of no bytes is the zero-length packet that ends a transfer of whole packets
    // when the reader asked for exactly its size: nothing to return, so keep waiting.
    if (!r.ok() || r.bytes > 0) return r;
    if (left_ms == 0 || Clock::now() >= deadline) return {hal::IoStatus::kTimeout, 0};
  }
}

hal::IoResult UsbBulkDevice::write(const uint8_t* src, size_t size, uint32_t timeout_ms) {
  if (src == nullptr && size != 0) return {hal::IoStatus::kInvalidArgument, 0};
  // libusb takes a non-const buffer for both directions; it does not write to an OUT buffer.
  hal::IoResult result = transfer(pipe_.out_endpoint, const_cast<uint8_t*>(src), size, timeout_ms);
  const uint16_t packet = pipe_.out_max_packet_size;
  if (result.ok() && options_.terminate_full_writes_with_zlp && packet != 0 && size != 0 &&
      size % packet == 0) {
    const hal::IoResult zlp = transfer(pipe_.out_endpoint, nullptr, 0, timeout_ms);
    result.status = zlp.status;
  }
  return result;
}

}  // namespace suitkf::linux_usb
