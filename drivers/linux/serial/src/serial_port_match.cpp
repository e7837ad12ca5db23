#include "suitkf/linux/serial/serial_port_match.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace suitkf::linux_serial {
namespace {

// /dev/serial/by-id/usb-...-if00 -> /dev/ttyACM0, so that a stable link matches its port.
std::string resolved(const std::string& path) {
  char* real = realpath(path.c_str(), nullptr);
  if (real == nullptr) return path;
  std::string out(real);
  std::free(real);
  return out;
}

}  // namespace

SerialPortMatch SerialPortMatch::by_path(std::string path) {
  SerialPortMatch m;
  m.path = std::move(path);
  return m;
}

SerialPortMatch SerialPortMatch::by_usb(uint16_t vid, uint16_t pid, std::string usb_serial) {
  SerialPortMatch m;
  m.usb = true;
  m.usb_vid = vid;
  m.usb_pid = pid;
  m.usb_serial = std::move(usb_serial);
  return m;
}

bool SerialPortMatch::matches(const SerialPortInfo& port) const {
  if (usb) {
    return port.transport == SerialTransport::kUsb && port.usb_vid == usb_vid &&
           port.usb_pid == usb_pid && (usb_serial.empty() || port.usb_serial == usb_serial);
  }
  return port.path == path || port.path == resolved(path);
}

std::string SerialPortMatch::to_string() const {
  if (!usb) return path;
  char ids[32];
  std::snprintf(ids, sizeof ids, "usb %04x:%04x", usb_vid, usb_pid);
  return usb_serial.empty() ? std::string(ids) : std::string(ids) + " serial " + usb_serial;
}

hal::IoStatus find_serial_port(const SerialPortMatch& match, SerialPortInfo* found) {
  if (!match.usb) {
    // Ask for the one path instead of listing: cheaper, and it finds ports the listing skips.
    SerialPortInfo info;
    hal::IoStatus status = describe_serial_port(match.path, &info);
    if (status != hal::IoStatus::kOk) status = describe_serial_port(resolved(match.path), &info);
    if (status == hal::IoStatus::kOk) *found = info;
    return status;
  }
  std::vector<SerialPortInfo> ports;
  const hal::IoStatus status = list_serial_ports(&ports);
  if (status != hal::IoStatus::kOk) return status;
  for (const SerialPortInfo& port : ports) {
    if (match.matches(port)) {
      *found = port;
      return hal::IoStatus::kOk;
    }
  }
  return hal::IoStatus::kNotFound;
}

}  // namespace suitkf::linux_serial
