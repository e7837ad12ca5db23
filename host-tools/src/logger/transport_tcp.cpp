#include "transport_tcp.hpp"

namespace suitkf::logger {

namespace {
constexpr uint32_t kConnectTimeoutMs = 1000;
}

TcpTransport::TcpTransport(std::string host, uint16_t port) : host_(std::move(host)), port_(port) {}

hal::IoStatus TcpTransport::open() { return stream_.connect(host_, port_, kConnectTimeoutMs); }

hal::IoStatus TcpTransport::reconnect() { return open(); }

std::string TcpTransport::describe() const { return "tcp:" + host_ + ":" + std::to_string(port_); }

}  // namespace suitkf::logger
