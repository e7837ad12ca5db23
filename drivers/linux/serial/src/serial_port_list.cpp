#include <libserialport.h>

#include <cerrno>

#include "suitkf/linux/serial/serial_port_info.hpp"

namespace suitkf::linux_serial {
namespace {

std::string string_or_empty(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

SerialPortInfo info_from(const sp_port* port) {
  SerialPortInfo info;
  info.path = string_or_empty(sp_get_port_name(port));
  info.description = string_or_empty(sp_get_port_description(port));
  switch (sp_get_port_transport(port)) {
    case SP_TRANSPORT_USB: {
      info.transport = SerialTransport::kUsb;
      int vid = 0;
      int pid = 0;
      if (sp_get_port_usb_vid_pid(port, &vid, &pid) == SP_OK) {
        info.usb_vid = static_cast<uint16_t>(vid);
        info.usb_pid = static_cast<uint16_t>(pid);
      }
      info.usb_manufacturer = string_or_empty(sp_get_port_usb_manufacturer(port));
      info.usb_product = string_or_empty(sp_get_port_usb_product(port));
      info.usb_serial = string_or_empty(sp_get_port_usb_serial(port));
      break;
    }
    case SP_TRANSPORT_BLUETOOTH:
      info.transport = SerialTransport::kBluetooth;
      break;
    case SP_TRANSPORT_NATIVE:
      info.transport = SerialTransport::kNative;
      break;
  }
  return info;
}

}  // namespace

const char* to_string(SerialTransport transport) {
  switch (transport) {
    case SerialTransport::kNative:
      return "native";
    case SerialTransport::kUsb:
      return "usb";
    case SerialTransport::kBluetooth:
      return "bluetooth";
  }
  return "unknown";
}

hal::IoStatus list_serial_ports(std::vector<SerialPortInfo>* ports) {
  ports->clear();
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) {
    // No /sys/class/tty at all: a system (or container) without ttys has no ports.
    return sp_last_error_code() == ENOENT ? hal::IoStatus::kOk : hal::IoStatus::kIoError;
  }
  for (sp_port** p = list; *p != nullptr; ++p) ports->push_back(info_from(*p));
  sp_free_port_list(list);
  return hal::IoStatus::kOk;
}

hal::IoStatus describe_serial_port(const std::string& path, SerialPortInfo* info) {
  sp_port* port = nullptr;
  // Fails for a name without /sys/class/tty/<name>: absent, or not a tty libserialport knows.
  if (sp_get_port_by_name(path.c_str(), &port) != SP_OK) return hal::IoStatus::kNotFound;
  *info = info_from(port);
  sp_free_port(port);
  return hal::IoStatus::kOk;
}

}  // namespace suitkf::linux_serial
