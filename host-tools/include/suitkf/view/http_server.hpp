// A small HTTP server on POSIX sockets for the view: listens on 127.0.0.1 only (the page and its
// API are for the user at this machine), one thread per connection, one request per connection.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "suitkf/view/http_message.hpp"

namespace suitkf::view {

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

inline constexpr int kMaxConnections = 32;           // at once; more get 503
inline constexpr uint32_t kRequestTimeoutMs = 5000;  // to receive a request's head

class HttpServer {
 public:
  HttpServer() = default;
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;
  ~HttpServer();

  // Binds 127.0.0.1:port (0: the system chooses; port() tells which). False with *error set.
  bool listen(uint16_t port, std::string* error);
  uint16_t port() const { return port_; }

  // Serves until `stop` becomes true (checked every 100 ms), then waits for the connections in
  // flight. The handler runs on the connection threads, concurrently: it must be thread-safe.
  void serve(const HttpHandler& handler, const std::atomic<bool>& stop);

  void close();

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace suitkf::view
