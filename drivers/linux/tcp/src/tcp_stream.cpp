#include "suitkf/linux/tcp/tcp_stream.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "socket_errors.hpp"

namespace suitkf::linux_tcp {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

// Non-blocking connect with a deadline; the socket stays non-blocking (reads and writes poll).
int connect_with_timeout(const addrinfo* a, uint32_t timeout_ms, int* error) {
  const int fd =
      ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
  if (fd < 0) {
    *error = errno;
    return -1;
  }
  if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0 && errno != EINPROGRESS) {
    *error = errno;
    ::close(fd);
    return -1;
  }
  pollfd p{fd, POLLOUT, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout_ms));
  int so_error = 0;
  socklen_t len = sizeof(so_error);
  if (ready <= 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len) != 0 || so_error != 0) {
    *error = ready == 0 ? ETIMEDOUT : (so_error != 0 ? so_error : errno);
    ::close(fd);
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return fd;
}

}  // namespace

TcpStream::TcpStream(int connected_fd) : fd_(connected_fd) {
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

TcpStream::~TcpStream() { close(); }

TcpStream::TcpStream(TcpStream&& other) noexcept { *this = std::move(other); }

TcpStream& TcpStream::operator=(TcpStream&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    host_ = std::move(other.host_);
    port_ = other.port_;
    other.fd_ = -1;
  }
  return *this;
}

hal::IoStatus TcpStream::connect(const std::string& host, uint16_t port, uint32_t timeout_ms) {
  close();
  host_ = host;
  port_ = port;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  const std::string service = std::to_string(port);
  if (::getaddrinfo(host.c_str(), service.c_str(), &hints, &list) != 0) {
    return hal::IoStatus::kInvalidArgument;
  }
  int error = ECONNREFUSED;
  for (const addrinfo* a = list; a != nullptr && fd_ < 0; a = a->ai_next) {
    fd_ = connect_with_timeout(a, timeout_ms, &error);
  }
  ::freeaddrinfo(list);
  if (fd_ >= 0) return hal::IoStatus::kOk;
  const hal::IoStatus s = status_from_errno(error);
  // Nobody answering within the timeout is, to the caller, a controller that is not there.
  return s == hal::IoStatus::kTimeout ? hal::IoStatus::kNotFound : s;
}

hal::IoStatus TcpStream::reconnect(uint32_t timeout_ms) {
  if (host_.empty()) return hal::IoStatus::kInvalidArgument;
  return connect(std::string(host_), port_, timeout_ms);
}

void TcpStream::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

hal::IoStatus TcpStream::fail(int error_number) {
  const hal::IoStatus s = status_from_errno(error_number);
  if (s == hal::IoStatus::kDisconnected || s == hal::IoStatus::kIoError) close();
  return s;
}

hal::IoResult TcpStream::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (fd_ < 0) return {hal::IoStatus::kDisconnected, 0};
  if (capacity == 0) return {hal::IoStatus::kInvalidArgument, 0};
  pollfd p{fd_, POLLIN, 0};
  int ready;
  do {
    ready = ::poll(&p, 1, static_cast<int>(timeout_ms));
  } while (ready < 0 && errno == EINTR);
  if (ready == 0) return {hal::IoStatus::kTimeout, 0};
  if (ready < 0) return {fail(errno), 0};
  const ssize_t n = ::recv(fd_, dst, capacity, 0);
  if (n > 0) return {hal::IoStatus::kOk, static_cast<size_t>(n)};
  if (n == 0) {  // orderly shutdown by the peer
    close();
    return {hal::IoStatus::kDisconnected, 0};
  }
  if (errno == EAGAIN || errno == EINTR) return {hal::IoStatus::kTimeout, 0};
  return {fail(errno), 0};
}

hal::IoResult TcpStream::write(const uint8_t* src, size_t size, uint32_t timeout_ms) {
  if (fd_ < 0) return {hal::IoStatus::kDisconnected, 0};
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fd_, src + sent, size - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return {fail(errno), sent};
    pollfd p{fd_, POLLOUT, 0};
    const int wait = remaining_ms(deadline);
    if (wait == 0 || ::poll(&p, 1, wait) == 0) return {hal::IoStatus::kTimeout, sent};
  }
  return {hal::IoStatus::kOk, sent};
}

}  // namespace suitkf::linux_tcp
