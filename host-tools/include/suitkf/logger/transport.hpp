// A controller connection as the logger opens it, whatever carries it: parsed from a device
// spec (`tcp:HOST:PORT`, `serial:PATH`, `usb[:VID:PID]`, `hid[:VID:PID]`), opened, reopened after
// a disconnect.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "suitkf/hal/byte_port.hpp"

namespace suitkf::logger {

class Transport {
 public:
  virtual ~Transport() = default;
  virtual hal::BytePort& port() = 0;
  virtual hal::IoStatus open() = 0;
  // After kDisconnected: kOk once the device is back, kNotFound until then.
  virtual hal::IoStatus reconnect() = 0;
  virtual std::string describe() const = 0;
};

// nullptr with *error set (one line, saying what a valid spec looks like) if `spec` is invalid.
std::unique_ptr<Transport> make_transport(const std::string& spec, std::string* error);

// The specs of the controllers attached to this host now (USB vendor bulk, HID, CDC-ACM by the
// suitkf VID/PID), best transport first.
std::vector<std::string> discover_controllers();

inline constexpr uint16_t kDefaultTcpPort = 7470;

}  // namespace suitkf::logger
