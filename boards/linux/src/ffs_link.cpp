#include "suitkf/boards/linux/ffs_link.hpp"

#include <fcntl.h>
#include <linux/usb/functionfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fd_io.hpp"
#include "suitkf/boards/linux/ffs_descriptors.hpp"

namespace suitkf::linux_board {

FfsLink::~FfsLink() {
  stop();
  if (ep0_ >= 0) ::close(ep0_);
}

hal::IoStatus FfsLink::open(const std::string& dir, std::string* error) {
  dir_ = dir;
  ep0_ = ::open((dir + "/ep0").c_str(), O_RDWR);
  if (ep0_ < 0) {
    *error = "open " + dir + "/ep0: " + std::strerror(errno);
    return hal::IoStatus::kNotFound;
  }
  const FfsBlobs b = make_ffs_blobs();
  if (!write_all(ep0_, b.descriptors, b.descriptors_size) ||
      !write_all(ep0_, b.strings, b.strings_size)) {
    *error = "FunctionFS refused the descriptors: " + std::string(std::strerror(errno));
    return hal::IoStatus::kIoError;
  }
  spawn([this] { serve_ep0(); });
  spawn([this] { read_out(); });
  spawn([this] { write_in(); });
  return hal::IoStatus::kOk;
}

// Control requests to the vendor interface are not defined: stall them (a transfer against the
// direction of the request's data stage stalls ep0).
void FfsLink::serve_ep0() {
  while (!stopping()) {
    usb_functionfs_event events[4];
    const ssize_t n = ::read(ep0_, events, sizeof events);
    if (n < 0) {
      if (errno != EINTR && errno != EAGAIN) pause_ms(20);
      continue;
    }
    for (size_t i = 0; i < static_cast<size_t>(n) / sizeof events[0]; ++i) {
      switch (events[i].type) {
        case FUNCTIONFS_ENABLE:
          set_attached(true);
          break;
        case FUNCTIONFS_DISABLE:
        case FUNCTIONFS_UNBIND:
        case FUNCTIONFS_SUSPEND:
          set_attached(false);
          break;
        case FUNCTIONFS_RESUME:
          set_attached(true);
          break;
        case FUNCTIONFS_SETUP: {
          const usb_ctrlrequest& setup = events[i].u.setup;
          [[maybe_unused]] ssize_t r =
              (setup.bRequestType & 0x80) ? ::read(ep0_, nullptr, 0) : ::write(ep0_, nullptr, 0);
          break;
        }
        default:
          break;
      }
    }
  }
}

// One high-speed packet per read: a read larger than what the host sends would wait for more.
void FfsLink::read_out() {
  uint8_t buf[512];
  while (!stopping()) {
    const int fd = ::open((dir_ + "/ep1").c_str(), O_RDWR);
    while (fd >= 0 && !stopping()) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;  // ESHUTDOWN: unbound or disabled
      if (n > 0) rx_.append(buf, static_cast<size_t>(n));
    }
    if (fd >= 0) ::close(fd);
    if (!stopping()) pause_ms(20);
  }
}

void FfsLink::write_in() {
  std::vector<uint8_t> frame;
  while (!stopping()) {
    const int fd = ::open((dir_ + "/ep2").c_str(), O_RDWR);
    while (fd >= 0 && !stopping()) {
      if (!tx_.pop(&frame, 100)) continue;
      // One write, one IN transfer. Interrupted or shut down: the frame is lost, as on a cable
      // pull; the host sees the gap in the sequence numbers.
      const ssize_t n = ::write(fd, frame.data(), frame.size());
      if (n == static_cast<ssize_t>(frame.size())) {
        ++frames_written_;
      } else if (n < 0 && errno != EINTR && errno != ESHUTDOWN) {
        break;
      }
    }
    if (fd >= 0) ::close(fd);
    if (!stopping()) pause_ms(20);
  }
}

}  // namespace suitkf::linux_board
