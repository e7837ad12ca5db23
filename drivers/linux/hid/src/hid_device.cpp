#include "suitkf/linux/hid/hid_device.hpp"

#include <hidapi/hidapi.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <utility>

#include "suitkf/linux/hid/hid_status.hpp"

namespace suitkf::linux_hid {

HidDevice::HidDevice(HidMatch match, HidReportLayout layout)
    : match_(std::move(match)), layout_(layout), report_(1 + layout.output_report_size) {}

HidDevice::~HidDevice() { close(); }

hal::IoStatus HidDevice::open() {
  if (dev_ != nullptr) return hal::IoStatus::kOk;
  std::vector<HidDeviceInfo> found;
  const hal::IoStatus s = enumerate(match_, &found);
  if (s != hal::IoStatus::kOk) return s;
  if (found.empty()) return hal::IoStatus::kNotFound;
  by_path_ = false;
  const hal::IoStatus opened = open_hidraw(found.front().path);
  if (opened == hal::IoStatus::kOk) info_ = found.front();
  return opened;
}

hal::IoStatus HidDevice::open_path(const std::string& path) {
  close();
  by_path_ = true;
  info_ = HidDeviceInfo{};
  info_.path = path;
  return open_hidraw(path);
}

hal::IoStatus HidDevice::open_hidraw(const std::string& path) {
  if (hid_init() != 0) return hal::IoStatus::kIoError;
  errno = 0;
  dev_ = hid_open_path(path.c_str());
  if (dev_ == nullptr) {
    // open() failing sets errno (ENOENT, EACCES); a node that is no hidraw device does not.
    return errno != 0 ? status_from_errno(errno) : hal::IoStatus::kIoError;
  }
  return hal::IoStatus::kOk;
}

hal::IoStatus HidDevice::reconnect() {
  close();
  if (by_path_) return open_hidraw(info_.path);
  return open();
}

void HidDevice::close() {
  if (dev_ == nullptr) return;
  hid_close(dev_);
  dev_ = nullptr;
}

hal::IoResult HidDevice::failed(int err) {
  const hal::IoStatus s = status_from_errno(err);
  if (s == hal::IoStatus::kDisconnected) close();
  return {s, 0};
}

hal::IoResult HidDevice::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (dev_ == nullptr) return {hal::IoStatus::kDisconnected, 0};
  if (dst == nullptr || capacity == 0) return {hal::IoStatus::kInvalidArgument, 0};
  const int ms =
      timeout_ms > static_cast<uint32_t>(INT_MAX) ? INT_MAX : static_cast<int>(timeout_ms);
  errno = 0;
  const int n = hid_read_timeout(dev_, dst, capacity, ms);
  if (n > 0) return {hal::IoStatus::kOk, static_cast<size_t>(n)};
  if (n == 0) return {hal::IoStatus::kTimeout, 0};
  // hidapi fails a read when poll() reports POLLERR/POLLHUP, which hidraw sets only once its
  // device is gone (errno untouched then), or when read() returns EIO/ENODEV for the same reason.
  const int err = errno;
  if (err == 0 || err == EIO || err == ENODEV) {
    close();
    return {hal::IoStatus::kDisconnected, 0};
  }
  return failed(err);
}

hal::IoResult HidDevice::write_report(const uint8_t* report, size_t size) {
  if (dev_ == nullptr) return {hal::IoStatus::kDisconnected, 0};
  if (report == nullptr || size == 0) return {hal::IoStatus::kInvalidArgument, 0};
  errno = 0;
  const int n = hid_write(dev_, report, size);
  if (n < 0) return failed(errno);
  return {hal::IoStatus::kOk, static_cast<size_t>(n)};
}

hal::IoResult HidDevice::write(const uint8_t* src, size_t size, uint32_t /*timeout_ms*/) {
  if (src == nullptr && size != 0) return {hal::IoStatus::kInvalidArgument, 0};
  const size_t chunk = layout_.output_report_size;
  if (chunk == 0) return {hal::IoStatus::kInvalidArgument, 0};
  size_t sent = 0;
  while (sent < size) {
    const size_t n = std::min(chunk, size - sent);
    report_[0] = layout_.report_id;
    std::memcpy(report_.data() + 1, src + sent, n);
    std::fill(report_.begin() + 1 + static_cast<std::ptrdiff_t>(n), report_.end(), 0);
    const hal::IoResult r = write_report(report_.data(), report_.size());
    if (!r.ok()) return {r.status, sent};
    sent += n;
  }
  return {hal::IoStatus::kOk, sent};
}

hal::IoResult HidDevice::get_feature_report(uint8_t report_id, uint8_t* dst, size_t capacity) {
  if (dev_ == nullptr) return {hal::IoStatus::kDisconnected, 0};
  if (dst == nullptr || capacity == 0) return {hal::IoStatus::kInvalidArgument, 0};
  dst[0] = report_id;
  errno = 0;
  const int n = hid_get_feature_report(dev_, dst, capacity);
  if (n < 0) return failed(errno);
  return {hal::IoStatus::kOk, static_cast<size_t>(n)};
}

hal::IoResult HidDevice::send_feature_report(const uint8_t* report, size_t size) {
  if (dev_ == nullptr) return {hal::IoStatus::kDisconnected, 0};
  if (report == nullptr || size == 0) return {hal::IoStatus::kInvalidArgument, 0};
  errno = 0;
  const int n = hid_send_feature_report(dev_, report, size);
  if (n < 0) return failed(errno);
  return {hal::IoStatus::kOk, static_cast<size_t>(n)};
}

}  // namespace suitkf::linux_hid
