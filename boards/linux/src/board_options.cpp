#include "suitkf/boards/linux/board_options.hpp"

#include <cstdlib>
#include <cstring>

#include "suitkf/firmware/loop_config.hpp"

namespace suitkf::linux_board {
namespace {

bool to_u32(const std::string& text, uint32_t max, uint32_t* out) {
  char* end = nullptr;
  const unsigned long v = std::strtoul(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-' || v > max) return false;
  *out = static_cast<uint32_t>(v);
  return true;
}

bool to_port(const std::string& text, uint16_t* out) {
  uint32_t v = 0;
  if (!to_u32(text, 65535, &v) || v == 0) return false;
  *out = static_cast<uint16_t>(v);
  return true;
}

}  // namespace

bool parse_board_options(int argc, const char* const* argv, BoardOptions* out, std::string* error) {
  BoardOptions o;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string* v) {
      if (i + 1 >= argc) {
        *error = "option " + a + " needs a value";
        return false;
      }
      *v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--can" || a == "--sensors-tcp") {
      if (o.sensors != SensorKind::kNone) {
        *error = "give one of --can and --sensors-tcp";
        return false;
      }
      if (!value(&v)) return false;
      if (a == "--can") {
        o.sensors = SensorKind::kCan;
        o.can_interface = v;
      } else {
        const size_t colon = v.rfind(':');
        if (colon == std::string::npos || !to_port(v.substr(colon + 1), &o.sensors_port)) {
          *error = "--sensors-tcp needs HOST:PORT, got '" + v + "'";
          return false;
        }
        o.sensors = SensorKind::kXbusTcp;
        o.sensors_host = colon == 0 ? "127.0.0.1" : v.substr(0, colon);
      }
    } else if (a == "--gadget" || a == "--host-tcp" || a == "--host-serial") {
      if (o.host != HostKind::kNone) {
        *error = "give one of --gadget, --host-tcp and --host-serial";
        return false;
      }
      if (a == "--gadget") {
        o.host = HostKind::kGadget;
      } else if (a == "--host-tcp") {
        if (!value(&v)) return false;
        if (!to_port(v, &o.host_port)) {
          *error = "--host-tcp needs a port 1..65535, got '" + v + "'";
          return false;
        }
        o.host = HostKind::kTcp;
      } else {
        if (!value(&v)) return false;
        const size_t at = v.rfind('@');
        if (at != std::string::npos &&
            (!to_u32(v.substr(at + 1), 20000000, &o.serial_baud) || o.serial_baud == 0)) {
          *error = "bad baud rate in '" + v + "'";
          return false;
        }
        o.serial_path = v.substr(0, at);
        o.host = HostKind::kSerial;
      }
    } else if (a == "--udc") {
      if (!value(&o.udc)) return false;
    } else if (a == "--host-address") {
      if (!value(&o.host_address)) return false;
    } else if (a == "--rate") {
      uint32_t r = 0;
      if (!value(&v)) return false;
      if (!to_u32(v, 100000, &r) || r < firmware::kMinRateHz || r > firmware::kMaxRateHz) {
        *error = "--rate must be 60..1000, got '" + v + "'";
        return false;
      }
      o.rate_hz = static_cast<float>(r);
    } else if (a == "--calibration") {
      if (!value(&o.calibration_file)) return false;
    } else if (a == "--priority") {
      uint32_t p = 0;
      if (!value(&v)) return false;
      if (!to_u32(v, 99, &p) || p == 0) {
        *error = "--priority must be 1..99, got '" + v + "'";
        return false;
      }
      o.priority = static_cast<int>(p);
    } else if (a == "--frames") {
      if (!value(&v)) return false;
      if (!to_u32(v, 0xFFFFFFFFu, &o.frames) || o.frames == 0) {
        *error = "--frames must be a positive number, got '" + v + "'";
        return false;
      }
    } else {
      *error = "unknown argument '" + a + "'";
      return false;
    }
  }
  if (!o.help && o.sensors == SensorKind::kNone) {
    *error = "need --can IFACE or --sensors-tcp HOST:PORT";
    return false;
  }
  if (!o.help && o.host == HostKind::kNone) {
    *error = "need --gadget, --host-tcp PORT or --host-serial PATH";
    return false;
  }
  *out = o;
  return true;
}

}  // namespace suitkf::linux_board
