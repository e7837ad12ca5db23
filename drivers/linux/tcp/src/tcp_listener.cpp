#include "suitkf/linux/tcp/tcp_listener.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "socket_errors.hpp"

namespace suitkf::linux_tcp {

TcpListener::~TcpListener() { close(); }

hal::IoStatus TcpListener::listen(const std::string& address, uint16_t port) {
  close();
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1)
    return hal::IoStatus::kInvalidArgument;
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return status_from_errno(errno);
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 || ::listen(fd_, 4) != 0) {
    const int e = errno;
    close();
    return status_from_errno(e);
  }
  socklen_t len = sizeof(a);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  return hal::IoStatus::kOk;
}

hal::IoStatus TcpListener::accept(TcpStream* out, uint32_t timeout_ms) {
  if (fd_ < 0) return hal::IoStatus::kInvalidArgument;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout_ms));
  if (ready == 0) return hal::IoStatus::kTimeout;
  if (ready < 0) return status_from_errno(errno);
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return status_from_errno(errno);
  *out = TcpStream(fd);
  return hal::IoStatus::kOk;
}

void TcpListener::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  port_ = 0;
}

}  // namespace suitkf::linux_tcp
