#include "suitkf/boards/linux/tcp_host_link.hpp"

namespace suitkf::linux_board {

hal::IoStatus TcpHostLink::listen(const std::string& address, uint16_t port) {
  return listener_.listen(address, port);
}

bool TcpHostLink::poll_session() {
  if (stream_.is_open()) return false;
  linux_tcp::TcpStream next;
  if (listener_.accept(&next, 0) != hal::IoStatus::kOk) return false;
  stream_ = std::move(next);
  return true;
}

hal::IoStatus TcpHostLink::send_frame(const uint8_t* frame, size_t size) {
  if (!stream_.is_open()) return hal::IoStatus::kDisconnected;
  // 20 ms, as the UART link: a host that stops reading costs frames, not the loop's timing.
  return stream_.write(frame, size, 20).status;
}

hal::IoResult TcpHostLink::receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (!stream_.is_open()) return {hal::IoStatus::kDisconnected, 0};
  return stream_.read(dst, capacity, timeout_ms);
}

}  // namespace suitkf::linux_board
