#include "suitkf/linux/serial/serial_port.hpp"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "serial_errno.hpp"
#include "suitkf/linux/common/monotonic_deadline.hpp"

namespace suitkf::linux_serial {
namespace {

using hal::IoResult;
using hal::IoStatus;

bool valid(const SerialConfig& c) {
  return c.baud_rate > 0 && c.data_bits >= 5 && c.data_bits <= 8 &&
         (c.stop_bits == 1 || c.stop_bits == 2);
}

sp_parity sp_parity_of(Parity p) {
  switch (p) {
    case Parity::kOdd:
      return SP_PARITY_ODD;
    case Parity::kEven:
      return SP_PARITY_EVEN;
    case Parity::kNone:
      break;
  }
  return SP_PARITY_NONE;
}

sp_flowcontrol sp_flow_of(FlowControl f) {
  switch (f) {
    case FlowControl::kXonXoff:
      return SP_FLOWCONTROL_XONXOFF;
    case FlowControl::kRtsCts:
      return SP_FLOWCONTROL_RTSCTS;
    case FlowControl::kNone:
      break;
  }
  return SP_FLOWCONTROL_NONE;
}

// libserialport reports SP_ERR_FAIL with errno set, SP_ERR_ARG for a setting it rejects itself.
IoStatus config_status(sp_return r, int error_number) {
  if (r == SP_ERR_ARG || r == SP_ERR_SUPP) return IoStatus::kInvalidArgument;
  return io_status_from_errno(error_number);
}

}  // namespace

SerialPort::SerialPort(SerialPortMatch match, SerialConfig config)
    : match_(std::move(match)), config_(config) {}

SerialPort::~SerialPort() { close(); }

IoStatus SerialPort::open() {
  if (is_open()) return IoStatus::kOk;
  if (!valid(config_)) return IoStatus::kInvalidArgument;
  SerialPortInfo found;
  IoStatus status = find_serial_port(match_, &found);
  if (status != IoStatus::kOk) return status;

  sp_port* port = nullptr;
  if (sp_get_port_by_name(found.path.c_str(), &port) != SP_OK) return IoStatus::kNotFound;
  if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
    const int error_number = sp_last_error_code();
    sp_free_port(port);
    return open_status_from_errno(error_number);
  }
  int fd = -1;
  if (sp_get_port_handle(port, &fd) != SP_OK || fd < 0) {
    sp_close(port);
    sp_free_port(port);
    return IoStatus::kIoError;
  }
  // One owner per port: flock() between suitkf processes (root too), TIOCEXCL against other
  // programs (a second open() gets EBUSY unless it has CAP_SYS_ADMIN).
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error_number = errno;
    sp_close(port);
    sp_free_port(port);
    return open_status_from_errno(error_number);
  }
  ioctl(fd, TIOCEXCL);  // best effort: the flock above is what suitkf relies on
  // Our own poll()-based reads and writes need a non-blocking descriptor.
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);

  port_ = port;
  fd_ = fd;
  info_ = found;
  status = configure();
  if (status != IoStatus::kOk) close();
  return status;
}

IoStatus SerialPort::configure() {
  sp_port_config* cfg = nullptr;
  if (sp_new_config(&cfg) != SP_OK) return IoStatus::kIoError;
  // Every field starts at "leave unchanged"; set the ones suitkf cares about.
  sp_set_config_baudrate(cfg, static_cast<int>(config_.baud_rate));
  sp_set_config_bits(cfg, config_.data_bits);
  sp_set_config_parity(cfg, sp_parity_of(config_.parity));
  sp_set_config_stopbits(cfg, config_.stop_bits);
  sp_set_config_flowcontrol(cfg, sp_flow_of(config_.flow_control));
  sp_set_config_dtr(cfg, config_.assert_dtr ? SP_DTR_ON : SP_DTR_OFF);
  if (config_.flow_control != FlowControl::kRtsCts) sp_set_config_rts(cfg, SP_RTS_ON);
  const sp_return r = sp_set_config(port_, cfg);
  const int error_number = sp_last_error_code();
  sp_free_config(cfg);
  if (r != SP_OK) return config_status(r, error_number);
  return config_.flow_control == FlowControl::kRtsCts ? enable_rts_cts() : IoStatus::kOk;
}

// libserialport 0.1.1 returns SP_OK for RTS/CTS flow control yet leaves CRTSCTS clear (seen on
// the 8250 driver in the kernel guest and on a pty), so set it here and check that it stuck.
IoStatus SerialPort::enable_rts_cts() {
  termios t{};
  if (tcgetattr(fd_, &t) != 0) return io_status_from_errno(errno);
  if ((t.c_cflag & CRTSCTS) != 0) return IoStatus::kOk;
  t.c_cflag |= CRTSCTS;
  if (tcsetattr(fd_, TCSANOW, &t) != 0) return io_status_from_errno(errno);
  if (tcgetattr(fd_, &t) != 0) return io_status_from_errno(errno);
  return (t.c_cflag & CRTSCTS) != 0 ? IoStatus::kOk : IoStatus::kInvalidArgument;
}

IoStatus SerialPort::reconnect() {
  close();
  return open();
}

void SerialPort::close() {
  if (port_ == nullptr) return;
  sp_close(port_);  // also releases the flock
  sp_free_port(port_);
  port_ = nullptr;
  fd_ = -1;
}

IoStatus SerialPort::fail(int error_number) {
  const IoStatus status = io_status_from_errno(error_number);
  if (status == IoStatus::kDisconnected) close();
  return status;
}

bool SerialPort::node_vanished() const {
  struct stat st {};
  return stat(info_.path.c_str(), &st) != 0 && errno == ENOENT;
}

IoResult SerialPort::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (!is_open()) return {IoStatus::kDisconnected, 0};
  if (dst == nullptr || capacity == 0) return {IoStatus::kInvalidArgument, 0};
  const linux_common::MonotonicDeadline deadline(timeout_ms);
  bool hung_up = false;
  for (;;) {
    const ssize_t n = ::read(fd_, dst, capacity);
    if (n > 0) return {IoStatus::kOk, static_cast<size_t>(n)};
    if (n < 0 && errno != EAGAIN && errno != EINTR) return {fail(errno), 0};
    // Nothing to read. After POLLHUP that means a hung-up tty: cdc-acm after an unplug
    // returns 0 from read() forever.
    if (hung_up) {
      close();
      return {IoStatus::kDisconnected, 0};
    }
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, deadline.remaining_ms());
    if (r < 0) {
      if (errno == EINTR) continue;
      return {fail(errno), 0};
    }
    if (r == 0) {
      if (node_vanished()) {
        close();
        return {IoStatus::kDisconnected, 0};
      }
      return {IoStatus::kTimeout, 0};
    }
    hung_up = (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
  }
}

IoResult SerialPort::write(const uint8_t* src, size_t size, uint32_t timeout_ms) {
  if (!is_open()) return {IoStatus::kDisconnected, 0};
  if (size == 0) return {IoStatus::kOk, 0};
  if (src == nullptr) return {IoStatus::kInvalidArgument, 0};
  const linux_common::MonotonicDeadline deadline(timeout_ms);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, src + done, size - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return {fail(errno), done};
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, deadline.remaining_ms());
    if (r < 0) {
      if (errno == EINTR) continue;
      return {fail(errno), done};
    }
    if (r == 0) {
      if (node_vanished()) {
        close();
        return {IoStatus::kDisconnected, done};
      }
      return {IoStatus::kTimeout, done};
    }
    // POLLHUP / POLLERR: the next write() reports the error (EIO on a hung-up tty).
  }
  return {IoStatus::kOk, done};
}

IoStatus SerialPort::flush_input() {
  if (!is_open()) return IoStatus::kDisconnected;
  return sp_flush(port_, SP_BUF_INPUT) == SP_OK ? IoStatus::kOk : fail(sp_last_error_code());
}

IoStatus SerialPort::flush_output() {
  if (!is_open()) return IoStatus::kDisconnected;
  return sp_flush(port_, SP_BUF_OUTPUT) == SP_OK ? IoStatus::kOk : fail(sp_last_error_code());
}

IoStatus SerialPort::drain() {
  if (!is_open()) return IoStatus::kDisconnected;
  return sp_drain(port_) == SP_OK ? IoStatus::kOk : fail(sp_last_error_code());
}

}  // namespace suitkf::linux_serial

namespace suitkf::linux_serial {

hal::IoStatus SerialPort::modem_lines(ModemLines* lines) {
  if (!is_open()) return hal::IoStatus::kDisconnected;
  sp_signal mask{};
  if (sp_get_signals(port_, &mask) != SP_OK) return fail(sp_last_error_code());
  lines->cts = (mask & SP_SIG_CTS) != 0;
  lines->dsr = (mask & SP_SIG_DSR) != 0;
  lines->dcd = (mask & SP_SIG_DCD) != 0;
  lines->ri = (mask & SP_SIG_RI) != 0;
  return hal::IoStatus::kOk;
}

}  // namespace suitkf::linux_serial
