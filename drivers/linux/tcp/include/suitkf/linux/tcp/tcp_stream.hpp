// A connected TCP socket as a hal::BytePort, with TCP_NODELAY (pose frames are small and late
// ones are worthless). The client side connects to host:port and reconnects on demand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "suitkf/hal/byte_port.hpp"

namespace suitkf::linux_tcp {

class TcpStream final : public hal::BytePort {
 public:
  TcpStream() = default;
  explicit TcpStream(int connected_fd);  // takes ownership
  ~TcpStream();
  TcpStream(TcpStream&& other) noexcept;
  TcpStream& operator=(TcpStream&& other) noexcept;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;

  // Connects to host:port (numeric or a name), waiting at most timeout_ms. kNotFound when nobody
  // listens (connection refused or timed out), kInvalidArgument for an unresolvable host.
  hal::IoStatus connect(const std::string& host, uint16_t port, uint32_t timeout_ms);
  // Connects again to the last host:port.
  hal::IoStatus reconnect(uint32_t timeout_ms);
  void close();
  bool is_open() const { return fd_ >= 0; }

  // At least one byte, kTimeout, or kDisconnected (peer closed or reset; the socket is closed).
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  // All of `src`, or kTimeout with the bytes sent so far, or kDisconnected.
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;

 private:
  hal::IoStatus fail(int error_number);

  int fd_ = -1;
  std::string host_;
  uint16_t port_ = 0;
};

}  // namespace suitkf::linux_tcp
