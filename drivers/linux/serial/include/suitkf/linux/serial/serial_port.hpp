// A serial port as a hal::BytePort: found by a SerialPortMatch, opened and configured through
// libserialport, read and written with poll() on its descriptor.
//
// Why not sp_blocking_read_next(): on a hung-up tty (an unplugged CDC-ACM device) read() returns
// 0 and libserialport turns that into a silent timeout. Polling the descriptor ourselves sees
// POLLHUP / EIO and reports kDisconnected.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/hal/io_status.hpp"
#include "suitkf/linux/serial/serial_config.hpp"
#include "suitkf/linux/serial/serial_port_info.hpp"
#include "suitkf/linux/serial/serial_port_match.hpp"

struct sp_port;

namespace suitkf::linux_serial {

struct ModemLines {
  bool cts = false;
  bool dsr = false;
  bool dcd = false;
  bool ri = false;
};

class SerialPort final : public hal::BytePort {
 public:
  explicit SerialPort(SerialPortMatch match, SerialConfig config = {});
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Finds the port by its match, opens it exclusively (a second opener gets kBusy) and applies
  // the configuration. kNotFound, kBusy, kPermission, kInvalidArgument (a setting the port
  // rejects) or kIoError; kOk if it was open already.
  hal::IoStatus open();
  // Closes whatever is left of the old port and opens it again, found afresh by its match.
  // Call it after kDisconnected; kNotFound until the device is back.
  hal::IoStatus reconnect();
  void close();
  bool is_open() const { return port_ != nullptr; }
  // The port opened last (valid after a successful open()).
  const SerialPortInfo& info() const { return info_; }

  // What has arrived, at least one byte, or kTimeout after timeout_ms (0: do not wait).
  // kDisconnected (and the port is closed) when the device went away.
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  // Writes all of `src` unless the timeout passes first (kTimeout with the bytes accepted).
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;

  // Discards received bytes not read yet.
  hal::IoStatus flush_input();
  // Discards written bytes not sent yet.
  hal::IoStatus flush_output();
  // Waits until every written byte has left the port (tcdrain).
  hal::IoStatus drain();
  // The modem input lines (TIOCMGET). A CDC-ACM device reports them through its notification
  // endpoint; a 3-wire UART leaves them as the driver defaults.
  hal::IoStatus modem_lines(ModemLines* lines);

  // The open descriptor, for an event loop's poll() (-1 when closed). Reads and writes must
  // still go through this class.
  int native_handle() const { return fd_; }

 private:
  hal::IoStatus fail(int error_number);  // maps errno; closes the port if the device is gone
  hal::IoStatus configure();
  hal::IoStatus enable_rts_cts();
  bool node_vanished() const;

  SerialPortMatch match_;
  SerialConfig config_;
  SerialPortInfo info_;
  sp_port* port_ = nullptr;
  int fd_ = -1;
};

}  // namespace suitkf::linux_serial
