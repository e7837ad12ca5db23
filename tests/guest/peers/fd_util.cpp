#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "peers.hpp"

namespace suitkf::guest_peers {

bool write_all(int fd, const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

void pause_ms(long ms) {
  timespec t{ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, nullptr);
}

void report_errno(const char* mode, const char* what) {
  std::fprintf(stderr, "guest_peers[%s]: %s: %s\n", mode, what, std::strerror(errno));
}

}  // namespace suitkf::guest_peers
