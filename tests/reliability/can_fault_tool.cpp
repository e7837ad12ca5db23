// Faults on a CAN interface for the guest test (reliability_guest.sh), written with a raw CAN
// socket as a broken node or a controller driver would put them on the bus:
//   can_fault_tool babble IFACE NODE COUNT   COUNT orientation frames of NODE, as fast as the
//                                            kernel takes them (a babbling node)
//   can_fault_tool errors IFACE              error frames (CAN_ERR_FLAG): controller problems,
//                                            protocol violations, bus-off, then restarted
// vcan has no controller and never raises an error frame itself; one written with CAN_ERR_FLAG is
// carried to the sockets whose error mask selects it (docs/drivers_linux.md, can_guest). Prints
// what it sent; exit 0, or 1 if the interface cannot be used.
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

int open_raw(const char* iface) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return -1;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, iface, IFNAMSIZ - 1);
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) return -1;
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return -1;
  return fd;
}

// Writes one frame, waiting out a full transmit queue (ENOBUFS) as a node's controller would.
bool send_frame(int fd, const can_frame& f) {
  for (int tries = 0; tries < 10000; ++tries) {
    if (::write(fd, &f, sizeof f) == static_cast<ssize_t>(sizeof f)) return true;
    if (errno != ENOBUFS) return false;
    ::usleep(100);
  }
  return false;
}

int babble(int fd, int node, long count) {
  can_frame f{};
  f.can_id = 0x180 + static_cast<canid_t>(node);
  f.can_dlc = 8;
  f.data[1] = 0x40;  // w = 1.0 in Q14, x = y = z = 0: a plausible, wrong, repeated answer
  long sent = 0;
  for (; sent < count; ++sent) {
    if (!send_frame(fd, f)) break;
  }
  std::printf("can_fault_tool: babbled %ld orientation frames of node %d\n", sent, node);
  return sent == count ? 0 : 1;
}

int errors(int fd) {
  struct Error {
    canid_t cls;
    int byte;
    uint8_t value;
    const char* what;
  };
  const Error list[] = {
      {CAN_ERR_CRTL, 1, CAN_ERR_CRTL_RX_OVERFLOW, "controller: rx overflow"},
      {CAN_ERR_CRTL, 1, CAN_ERR_CRTL_RX_WARNING, "controller: rx error warning"},
      {CAN_ERR_PROT, 2, CAN_ERR_PROT_STUFF, "protocol: stuff error"},
      {CAN_ERR_PROT, 2, CAN_ERR_PROT_FORM, "protocol: form error"},
      {CAN_ERR_ACK, 0, 0, "no ack"},
      {CAN_ERR_BUSOFF, 0, 0, "bus-off"},
      {CAN_ERR_RESTARTED, 0, 0, "restarted"},
  };
  int sent = 0;
  for (const Error& e : list) {
    can_frame f{};
    f.can_id = CAN_ERR_FLAG | e.cls;
    f.can_dlc = CAN_ERR_DLC;
    f.data[e.byte] = e.value;
    if (send_frame(fd, f)) {
      ++sent;
      std::printf("can_fault_tool: error frame: %s\n", e.what);
    }
    ::usleep(20000);
  }
  return sent == static_cast<int>(sizeof list / sizeof list[0]) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: can_fault_tool babble IFACE NODE COUNT | errors IFACE\n");
    return 2;
  }
  const int fd = open_raw(argv[2]);
  if (fd < 0) {
    std::fprintf(stderr, "can_fault_tool: %s: %s\n", argv[2], std::strerror(errno));
    return 1;
  }
  const std::string mode = argv[1];
  if (mode == "babble" && argc == 5) return babble(fd, std::atoi(argv[3]), std::atol(argv[4]));
  if (mode == "errors") return errors(fd);
  std::fprintf(stderr, "can_fault_tool: unknown mode %s\n", argv[1]);
  return 2;
}
