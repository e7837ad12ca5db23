// The host link over TCP (`--host-tcp PORT`): a listener on which one host at a time connects;
// when it goes away, the next one is accepted. Each accepted client is a new session.
#pragma once

#include <cstdint>
#include <string>

#include "suitkf/boards/linux/session_link.hpp"
#include "suitkf/linux/tcp/tcp_listener.hpp"
#include "suitkf/linux/tcp/tcp_stream.hpp"

namespace suitkf::linux_board {

class TcpHostLink final : public SessionLink {
 public:
  hal::IoStatus listen(const std::string& address, uint16_t port);
  uint16_t port() const { return listener_.port(); }

  bool poll_session() override;
  bool host_attached() const override { return stream_.is_open(); }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override;
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  const char* name() const override { return "tcp"; }

 private:
  linux_tcp::TcpListener listener_;
  linux_tcp::TcpStream stream_;
};

}  // namespace suitkf::linux_board
