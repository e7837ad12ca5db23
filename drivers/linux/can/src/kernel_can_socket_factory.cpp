#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "suitkf/linux/can/can_socket_factory.hpp"

namespace suitkf::linux_can {
namespace {

int close_with(int fd, int error_number) {
  ::close(fd);
  return -error_number;
}

}  // namespace

int KernelCanSocketFactory::open_raw(const CanRawSocketRequest& request) {
  if (request.interface == nullptr || std::strlen(request.interface) >= IFNAMSIZ) return -EINVAL;
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return -errno;

  ifreq ifr{};
  std::strncpy(ifr.ifr_name, request.interface, IFNAMSIZ - 1);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) != 0) return close_with(fd, errno);
  const int ifindex = ifr.ifr_ifindex;
  // bind() to a down interface succeeds and only flags ENETDOWN later: say it now.
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) return close_with(fd, errno);
  if ((ifr.ifr_flags & IFF_UP) == 0) return close_with(fd, ENETDOWN);

  if (request.filter_count > 0 &&
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, request.filters,
                 static_cast<socklen_t>(request.filter_count * sizeof(can_filter))) != 0) {
    return close_with(fd, errno);
  }
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &request.error_mask,
                 sizeof request.error_mask) != 0) {
    return close_with(fd, errno);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return close_with(fd, errno);
  }
  return fd;
}

}  // namespace suitkf::linux_can
