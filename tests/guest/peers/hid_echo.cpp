// The hid peer: each 64-byte output report read from /dev/hidg0 goes back as an input report.
// Read with poll so that an unbound gadget never leaves the peer stuck; reopen on any error.
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "peers.hpp"

namespace suitkf::guest_peers {

int run_hid_echo(const char* hidg_path) {
  constexpr size_t kReportSize = 64;  // gadget_env.hpp's kHidReportSize, report_length in /init
  unsigned char report[kReportSize];
  for (;;) {
    const int fd = ::open(hidg_path, O_RDWR);
    if (fd < 0) {
      pause_ms(50);
      continue;
    }
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      const int r = ::poll(&p, 1, 1000);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0 || (p.revents & (POLLERR | POLLNVAL | POLLHUP))) break;
      if (r == 0) continue;
      const ssize_t n = ::read(fd, report, sizeof report);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) break;
      // f_hid sends one input report per write; an unbound gadget fails it: drop the report.
      if (::write(fd, report, static_cast<size_t>(n)) < 0 && errno != ESHUTDOWN) break;
    }
    ::close(fd);
    pause_ms(50);
  }
}

}  // namespace suitkf::guest_peers
