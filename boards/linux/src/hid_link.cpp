#include "suitkf/boards/linux/hid_link.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fd_io.hpp"
#include "suitkf/protocol/usb_ids.hpp"

namespace suitkf::linux_board {

HidLink::~HidLink() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

hal::IoStatus HidLink::open(const std::string& hidg_path, std::string* error) {
  fd_ = ::open(hidg_path.c_str(), O_RDWR);
  if (fd_ < 0) {
    *error = "open " + hidg_path + ": " + std::strerror(errno);
    return errno == ENOENT ? hal::IoStatus::kNotFound : hal::IoStatus::kIoError;
  }
  set_attached(true);
  spawn([this] { read_loop(); });
  spawn([this] { write_loop(); });
  return hal::IoStatus::kOk;
}

void HidLink::read_loop() {
  uint8_t report[protocol::kHidReportSize];
  while (!stopping()) {
    const ssize_t n = ::read(fd_, report, sizeof report);
    if (n > 0) {
      rx_.append(report, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      pause_ms(20);
    }
  }
}

void HidLink::write_loop() {
  std::vector<uint8_t> frame;
  uint8_t report[protocol::kHidReportSize];
  while (!stopping()) {
    if (!tx_.pop(&frame, 100)) continue;
    bool ok = true;
    for (size_t at = 0; ok && at < frame.size(); at += sizeof report) {
      const size_t n = frame.size() - at < sizeof report ? frame.size() - at : sizeof report;
      std::memset(report, 0, sizeof report);
      std::memcpy(report, frame.data() + at, n);
      ok =
          write_all(fd_, report, sizeof report, stop_flag());  // f_hid: one write, one input report
    }
    if (ok) ++frames_written_;
  }
}

}  // namespace suitkf::linux_board
