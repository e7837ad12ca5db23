// A listening TCP socket on which a simulated controller waits for the host tool.
#pragma once

#include <cstdint>
#include <string>

#include "suitkf/hal/io_status.hpp"
#include "suitkf/linux/tcp/tcp_stream.hpp"

namespace suitkf::linux_tcp {

class TcpListener {
 public:
  TcpListener() = default;
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // Binds address:port (port 0: the system picks one, see port()). kBusy if the port is taken.
  hal::IoStatus listen(const std::string& address, uint16_t port);
  uint16_t port() const { return port_; }
  // A connected stream, or kTimeout.
  hal::IoStatus accept(TcpStream* out, uint32_t timeout_ms);
  void close();

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace suitkf::linux_tcp
