// The acm peer: /dev/ttyGS0 echoes every byte. The gadget tty starts in canonical mode (a read
// would wait for a newline), so it is put in raw mode at every open. An unbind hangs the tty up
// (read returns 0 or EIO): reopen it.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "peers.hpp"

namespace suitkf::guest_peers {
namespace {

int open_raw(const char* path) {
  const int fd = ::open(path, O_RDWR | O_NOCTTY);
  if (fd < 0) return -1;
  termios t{};
  if (tcgetattr(fd, &t) == 0) {
    cfmakeraw(&t);
    tcsetattr(fd, TCSANOW, &t);
  }
  return fd;
}

}  // namespace

int run_acm_echo(const char* tty_path) {
  unsigned char buf[4096];
  for (;;) {
    const int fd = open_raw(tty_path);
    if (fd < 0) {
      pause_ms(50);
      continue;
    }
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      const int r = ::poll(&p, 1, 1000);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0 || (p.revents & (POLLERR | POLLNVAL))) break;
      if (r == 0) continue;
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) break;  // hung up by an unbind
      if (!write_all(fd, buf, static_cast<size_t>(n))) break;
    }
    ::close(fd);
    pause_ms(50);
  }
}

}  // namespace suitkf::guest_peers
