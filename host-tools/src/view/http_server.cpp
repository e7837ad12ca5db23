#include "suitkf/view/http_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace suitkf::view {
namespace {

// Reads the request head (up to the blank line) within the timeout.
ParseStatus read_request(int fd, HttpRequest* request) {
  std::string head;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kRequestTimeoutMs);
  char buf[4096];
  for (;;) {
    const ParseStatus s = parse_request(head, request);
    if (s != ParseStatus::kIncomplete) return s;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return ParseStatus::kBad;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return ParseStatus::kBad;
    const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return ParseStatus::kBad;
    head.append(buf, static_cast<size_t>(n));
  }
}

void send_all(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the client went away: nothing to tell it
    sent += static_cast<size_t>(n);
  }
}

void handle_connection(int fd, const HttpHandler& handler) {
  HttpRequest request;
  const ParseStatus s = read_request(fd, &request);
  HttpResponse response;
  bool head_only = false;
  if (s == ParseStatus::kTooLarge) {
    response = json_error(431, "request headers too large");
  } else if (s != ParseStatus::kOk) {
    response = json_error(400, "malformed request");
  } else if (request.method != "GET" && request.method != "HEAD") {
    response = json_error(405, "only GET and HEAD");
  } else {
    head_only = request.method == "HEAD";
    response = handler(request);
  }
  send_all(fd, serialize_response(response, head_only));
  ::shutdown(fd, SHUT_WR);
  ::close(fd);
}

}  // namespace

HttpServer::~HttpServer() { close(); }

bool HttpServer::listen(uint16_t port, std::string* error) {
  close();
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    *error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(fd_, 64) != 0) {
    *error = "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    close();
    return false;
  }
  socklen_t len = sizeof(addr);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    *error = std::string("getsockname: ") + std::strerror(errno);
    close();
    return false;
  }
  port_ = ntohs(addr.sin_port);
  return true;
}

void HttpServer::serve(const HttpHandler& handler, const std::atomic<bool>& stop) {
  std::atomic<int> active{0};
  while (!stop && fd_ >= 0) {
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r <= 0) continue;
    const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    if (active.load() >= kMaxConnections) {
      send_all(client, serialize_response(json_error(503, "too many connections"), false));
      ::close(client);
      continue;
    }
    ++active;
    std::thread([client, &handler, &active] {
      handle_connection(client, handler);
      --active;
    }).detach();
  }
  // The threads refer to `active` and `handler`: wait for them (each ends within the request
  // timeout plus the handler's time).
  while (active.load() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

void HttpServer::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace suitkf::view
