// The FunctionFS peer: descriptors and strings to ep0 (then the UDC may be bound), a thread that
// echoes bulk OUT (ep1) to bulk IN (ep2), and ep0's events served on the main thread. While the
// gadget is unbound or disabled the endpoint files fail (ESHUTDOWN) or block: the echo thread
// pauses and reopens them, so an unplug/replug needs nothing from this side.
#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <string>
#include <thread>
#include <unistd.h>

#include "ffs_descriptors.hpp"
#include "peers.hpp"

namespace suitkf::guest_peers {
namespace {

// Read one high-speed packet at a time: a transfer whose length is a multiple of the packet
// size ends without a short packet, and a larger read would wait for more data forever. Each
// chunk goes straight back, so the host's IN transfer ends where its OUT transfer ended.
void echo_bulk(const std::string& dir) {
  const std::string out_path = dir + "/ep1";
  const std::string in_path = dir + "/ep2";
  unsigned char buf[kHighSpeedBulkPacket];
  for (;;) {
    const int out_fd = ::open(out_path.c_str(), O_RDWR);
    const int in_fd = ::open(in_path.c_str(), O_RDWR);
    while (out_fd >= 0 && in_fd >= 0) {
      const ssize_t n = ::read(out_fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;  // ESHUTDOWN: unbound or disabled
      if (::write(in_fd, buf, static_cast<size_t>(n)) < 0 && errno != ESHUTDOWN) break;
    }
    if (out_fd >= 0) ::close(out_fd);
    if (in_fd >= 0) ::close(in_fd);
    pause_ms(20);
  }
}

// Class or vendor requests to the interface: none are defined, so stall them (a transfer in the
// direction opposite to the request's data stage stalls ep0).
void stall(int ep0, const usb_ctrlrequest& setup) {
  if (setup.bRequestType & USB_DIR_IN) {
    [[maybe_unused]] ssize_t r = ::read(ep0, nullptr, 0);
  } else {
    [[maybe_unused]] ssize_t r = ::write(ep0, nullptr, 0);
  }
}

}  // namespace

int run_ffs_echo(const char* ffs_dir) {
  const std::string dir = ffs_dir;
  const int ep0 = ::open((dir + "/ep0").c_str(), O_RDWR);
  if (ep0 < 0) {
    report_errno("ffs", "open ep0");
    return 1;
  }
  const FfsDescriptors descriptors = ffs_descriptors();
  const FfsStrings strings = ffs_strings();
  if (!write_all(ep0, &descriptors, sizeof descriptors)) {
    report_errno("ffs", "write descriptors");
    return 1;
  }
  if (!write_all(ep0, &strings, sizeof strings)) {
    report_errno("ffs", "write strings");
    return 1;
  }
  std::thread(echo_bulk, dir).detach();
  for (;;) {
    usb_functionfs_event events[4];
    const ssize_t n = ::read(ep0, events, sizeof events);
    if (n < 0) {
      if (errno != EINTR && errno != EAGAIN) pause_ms(20);
      continue;
    }
    for (size_t i = 0; i < static_cast<size_t>(n) / sizeof events[0]; ++i) {
      if (events[i].type == FUNCTIONFS_SETUP) stall(ep0, events[i].u.setup);
    }
  }
}

}  // namespace suitkf::guest_peers
