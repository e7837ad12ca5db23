// What the system says about one serial port: its device path and how it is attached.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_serial {

enum class SerialTransport : uint8_t {
  kNative,     // a UART of the machine (ttyS*, ttyAMA*, ...)
  kUsb,        // a USB serial device (CDC-ACM ttyACM*, USB-UART bridges ttyUSB*)
  kBluetooth,  // an RFCOMM port
};

const char* to_string(SerialTransport transport);

struct SerialPortInfo {
  std::string path;         // "/dev/ttyACM0"
  std::string description;  // libserialport's one-line description
  SerialTransport transport = SerialTransport::kNative;
  // Only for kUsb: the device's ids and strings (empty when the device has none).
  uint16_t usb_vid = 0;
  uint16_t usb_pid = 0;
  std::string usb_manufacturer;
  std::string usb_product;
  std::string usb_serial;
};

// Lists every serial port libserialport finds (sysfs /sys/class/tty). kOk with the list (maybe
// empty), kIoError when enumeration itself failed.
hal::IoStatus list_serial_ports(std::vector<SerialPortInfo>* ports);

// Describes the port at `path` ("/dev/ttyS1"). kNotFound when the system has no such tty.
hal::IoStatus describe_serial_port(const std::string& path, SerialPortInfo* info);

}  // namespace suitkf::linux_serial
