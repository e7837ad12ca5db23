#include "suitkf/logger/transport.hpp"

#include <cstdlib>

#include "transport_tcp.hpp"

namespace suitkf::logger {
namespace {

constexpr const char* kSpecHelp =
    "device specs: tcp:HOST:PORT, serial:PATH, usb[:VID:PID], hid[:VID:PID]";

bool parse_port(const std::string& text, uint16_t* out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v <= 0 || v > 65535) return false;
  *out = static_cast<uint16_t>(v);
  return true;
}

}  // namespace

std::unique_ptr<Transport> make_transport(const std::string& spec, std::string* error) {
  if (spec.rfind("tcp:", 0) == 0) {
    const std::string rest = spec.substr(4);
    const size_t colon = rest.rfind(':');
    uint16_t port = kDefaultTcpPort;
    std::string host = rest;
    if (colon != std::string::npos) {
      host = rest.substr(0, colon);
      if (!parse_port(rest.substr(colon + 1), &port)) {
        *error = "bad TCP port in '" + spec + "'";
        return nullptr;
      }
    }
    if (host.empty()) host = "127.0.0.1";
    return std::make_unique<TcpTransport>(host, port);
  }
  *error = "unknown device '" + spec + "' (" + kSpecHelp + ")";
  return nullptr;
}

std::vector<std::string> discover_controllers() { return {}; }

}  // namespace suitkf::logger
