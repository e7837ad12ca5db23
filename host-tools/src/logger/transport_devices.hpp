// The controller transports over the Linux drivers: USB vendor bulk (libusb), HID (hidapi) and
// serial (libserialport; CDC-ACM found by USB ids, or a UART by path).
#pragma once

#include <string>

#include "suitkf/linux/hid/hid_device.hpp"
#include "suitkf/linux/serial/serial_port.hpp"
#include "suitkf/linux/usb/usb_bulk_device.hpp"
#include "suitkf/logger/transport.hpp"

namespace suitkf::logger {

class UsbTransport final : public Transport {
 public:
  explicit UsbTransport(linux_usb::UsbMatch match) : match_(match), device_(match) {}
  hal::BytePort& port() override { return device_; }
  hal::IoStatus open() override { return device_.open(); }
  hal::IoStatus reconnect() override { return device_.reconnect(); }
  std::string describe() const override;

 private:
  linux_usb::UsbMatch match_;
  linux_usb::UsbBulkDevice device_;
};

class HidTransport final : public Transport {
 public:
  explicit HidTransport(linux_hid::HidMatch match);
  hal::BytePort& port() override { return device_; }
  hal::IoStatus open() override { return device_.open(); }
  hal::IoStatus reconnect() override { return device_.reconnect(); }
  std::string describe() const override;

 private:
  linux_hid::HidMatch match_;
  linux_hid::HidDevice device_;
};

class SerialTransport final : public Transport {
 public:
  SerialTransport(linux_serial::SerialPortMatch match, linux_serial::SerialConfig config)
      : match_(match), port_(match, config) {}
  hal::BytePort& port() override { return port_; }
  hal::IoStatus open() override { return port_.open(); }
  hal::IoStatus reconnect() override { return port_.reconnect(); }
  std::string describe() const override { return "serial " + match_.to_string(); }

 private:
  linux_serial::SerialPortMatch match_;
  linux_serial::SerialPort port_;
};

}  // namespace suitkf::logger
