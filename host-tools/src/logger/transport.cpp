#include "suitkf/logger/transport.hpp"

#include <cstdlib>

#include "suitkf/linux/hid/hid_enumerate.hpp"
#include "suitkf/linux/serial/serial_port_info.hpp"
#include "suitkf/linux/usb/usb_enumerate.hpp"
#include "suitkf/protocol/usb_ids.hpp"
#include "transport_devices.hpp"
#include "transport_tcp.hpp"

namespace suitkf::logger {
namespace {

constexpr const char* kSpecHelp =
    "device specs: tcp:HOST:PORT, usb[:VID:PID[:SERIAL]], hid[:VID:PID[:SERIAL]], "
    "acm[:VID:PID[:SERIAL]], serial:PATH[@BAUD]";

bool parse_number(const std::string& text, int base, long max, long* out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, base);
  if (text.empty() || *end != '\0' || v < 0 || v > max) return false;
  *out = v;
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

// "[VID:PID[:SERIAL]]" after the transport name; the suitkf ids when absent.
struct UsbIds {
  uint16_t vid = protocol::kUsbVendorId;
  uint16_t pid = protocol::kUsbProductId;
  std::string serial;
};

bool parse_ids(const std::vector<std::string>& parts, UsbIds* out) {
  if (parts.size() == 1) return true;
  if (parts.size() != 3 && parts.size() != 4) return false;
  long vid = 0, pid = 0;
  if (!parse_number(parts[1], 16, 0xFFFF, &vid) || !parse_number(parts[2], 16, 0xFFFF, &pid)) {
    return false;
  }
  out->vid = static_cast<uint16_t>(vid);
  out->pid = static_cast<uint16_t>(pid);
  if (parts.size() == 4) out->serial = parts[3];
  return true;
}

std::unique_ptr<Transport> tcp_transport(const std::string& rest, std::string* error) {
  const size_t colon = rest.rfind(':');
  long port = kDefaultTcpPort;
  std::string host = colon == std::string::npos ? rest : rest.substr(0, colon);
  if (colon != std::string::npos &&
      (!parse_number(rest.substr(colon + 1), 10, 65535, &port) || port == 0)) {
    *error = "bad TCP port in 'tcp:" + rest + "'";
    return nullptr;
  }
  if (host.empty()) host = "127.0.0.1";
  return std::make_unique<TcpTransport>(host, static_cast<uint16_t>(port));
}

std::unique_ptr<Transport> serial_path_transport(const std::string& rest, std::string* error) {
  linux_serial::SerialConfig config;
  std::string path = rest;
  const size_t at = rest.rfind('@');
  if (at != std::string::npos) {
    long baud = 0;
    if (!parse_number(rest.substr(at + 1), 10, 20000000, &baud) || baud == 0) {
      *error = "bad baud rate in 'serial:" + rest + "'";
      return nullptr;
    }
    config.baud_rate = static_cast<uint32_t>(baud);
    path = rest.substr(0, at);
  }
  if (path.empty()) {
    *error = "serial needs a path: serial:/dev/ttyUSB0";
    return nullptr;
  }
  return std::make_unique<SerialTransport>(linux_serial::SerialPortMatch::by_path(path), config);
}

}  // namespace

std::unique_ptr<Transport> make_transport(const std::string& spec, std::string* error) {
  if (spec.rfind("tcp:", 0) == 0) return tcp_transport(spec.substr(4), error);
  if (spec.rfind("serial:", 0) == 0) return serial_path_transport(spec.substr(7), error);
  const std::vector<std::string> parts = split(spec, ':');
  UsbIds ids;
  const std::string& kind = parts[0];
  if ((kind == "usb" || kind == "hid" || kind == "acm") && !parse_ids(parts, &ids)) {
    *error = "bad USB ids in '" + spec + "' (" + kSpecHelp + ")";
    return nullptr;
  }
  if (kind == "usb") {
    return std::make_unique<UsbTransport>(linux_usb::UsbMatch{ids.vid, ids.pid, ids.serial});
  }
  if (kind == "hid") {
    return std::make_unique<HidTransport>(
        linux_hid::HidMatch{ids.vid, ids.pid, protocol::kHidUsagePage, ids.serial});
  }
  if (kind == "acm") {
    return std::make_unique<SerialTransport>(
        linux_serial::SerialPortMatch::by_usb(ids.vid, ids.pid, ids.serial),
        linux_serial::SerialConfig{});
  }
  *error = "unknown device '" + spec + "' (" + kSpecHelp + ")";
  return nullptr;
}

std::vector<std::string> discover_controllers() {
  const auto spec = [](const char* kind, uint16_t vid, uint16_t pid, const std::string& serial) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s:%04x:%04x", kind, vid, pid);
    return std::string(buf) + (serial.empty() ? "" : ":" + serial);
  };
  // One spec per controller, by the best transport it offers: vendor bulk, then HID, then ACM.
  std::vector<std::string> found;
  std::vector<linux_usb::UsbDeviceInfo> usb;
  if (linux_usb::enumerate({protocol::kUsbVendorId, protocol::kUsbProductId, ""}, &usb) ==
      hal::IoStatus::kOk) {
    for (const auto& d : usb) found.push_back(spec("usb", d.vendor_id, d.product_id, d.serial));
  }
  if (!found.empty()) return found;
  std::vector<linux_hid::HidDeviceInfo> hid;
  if (linux_hid::enumerate(
          {protocol::kUsbVendorId, protocol::kUsbProductId, protocol::kHidUsagePage, ""}, &hid) ==
      hal::IoStatus::kOk) {
    for (const auto& d : hid) found.push_back(spec("hid", d.vendor_id, d.product_id, d.serial));
  }
  if (!found.empty()) return found;
  std::vector<linux_serial::SerialPortInfo> ports;
  if (linux_serial::list_serial_ports(&ports) == hal::IoStatus::kOk) {
    for (const auto& p : ports) {
      if (p.usb_vid == protocol::kUsbVendorId && p.usb_pid == protocol::kUsbProductId) {
        found.push_back(spec("acm", p.usb_vid, p.usb_pid, p.usb_serial));
      }
    }
  }
  return found;
}

}  // namespace suitkf::logger
