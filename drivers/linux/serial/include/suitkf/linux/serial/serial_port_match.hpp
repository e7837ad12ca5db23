// How a SerialPort finds its device, at open and again after a replug (when a CDC-ACM port may
// come back under another tty name: ttyACM0 -> ttyACM1 while the old node is still held).
#pragma once

#include <cstdint>
#include <string>

#include "suitkf/hal/io_status.hpp"
#include "suitkf/linux/serial/serial_port_info.hpp"

namespace suitkf::linux_serial {

struct SerialPortMatch {
  // By device path: a native UART, or a USB port whose name is known to be stable
  // (/dev/serial/by-id/... resolves through its symlink).
  static SerialPortMatch by_path(std::string path);
  // By USB ids; `usb_serial` empty matches any serial number (the first such port).
  static SerialPortMatch by_usb(uint16_t vid, uint16_t pid, std::string usb_serial = {});

  bool matches(const SerialPortInfo& port) const;
  std::string to_string() const;  // for messages: "/dev/ttyS1" or "usb 1209:0001 serial x"

  std::string path;
  bool usb = false;
  uint16_t usb_vid = 0;
  uint16_t usb_pid = 0;
  std::string usb_serial;
};

// The first port that matches, in the system's enumeration order. kNotFound when none does.
hal::IoStatus find_serial_port(const SerialPortMatch& match, SerialPortInfo* found);

}  // namespace suitkf::linux_serial
