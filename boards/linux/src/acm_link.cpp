#include "suitkf/boards/linux/acm_link.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fd_io.hpp"

namespace suitkf::linux_board {

AcmLink::~AcmLink() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

hal::IoStatus AcmLink::open(const std::string& tty_path, std::string* error) {
  fd_ = ::open(tty_path.c_str(), O_RDWR | O_NOCTTY);
  if (fd_ < 0) {
    *error = "open " + tty_path + ": " + std::strerror(errno);
    return errno == ENOENT ? hal::IoStatus::kNotFound : hal::IoStatus::kIoError;
  }
  termios t{};
  // Canonical mode would hold bytes until a newline and echo them back.
  if (tcgetattr(fd_, &t) != 0 || (cfmakeraw(&t), tcsetattr(fd_, TCSANOW, &t)) != 0) {
    *error = "raw mode on " + tty_path + ": " + std::strerror(errno);
    return hal::IoStatus::kIoError;
  }
  spawn([this] { read_loop(); });
  spawn([this] { write_loop(); });
  return hal::IoStatus::kOk;
}

void AcmLink::read_loop() {
  uint8_t buf[512];
  while (!stopping()) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      // Attached first: the loop thread may take these bytes as a new host session at once and
      // greet it; a hello sent while the link still read as unattached was dropped, and the
      // CDC-ACM log then had no hello (linux_board_hil, 2 runs in 10).
      set_attached(true);
      rx_.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      pause_ms(20);  // hung up while the gadget is unbound
    }
  }
}

void AcmLink::write_loop() {
  std::vector<uint8_t> frame;
  while (!stopping()) {
    if (!tx_.pop(&frame, 100)) continue;
    if (write_all(fd_, frame.data(), frame.size(), stop_flag())) ++frames_written_;
  }
}

}  // namespace suitkf::linux_board
