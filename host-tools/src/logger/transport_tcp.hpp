// A simulated controller over TCP (suitkf sim, the Linux board process on another machine).
#pragma once

#include <string>

#include "suitkf/linux/tcp/tcp_stream.hpp"
#include "suitkf/logger/transport.hpp"

namespace suitkf::logger {

class TcpTransport final : public Transport {
 public:
  TcpTransport(std::string host, uint16_t port);
  hal::BytePort& port() override { return stream_; }
  hal::IoStatus open() override;
  hal::IoStatus reconnect() override;
  std::string describe() const override;

 private:
  std::string host_;
  uint16_t port_;
  linux_tcp::TcpStream stream_;
};

}  // namespace suitkf::logger
