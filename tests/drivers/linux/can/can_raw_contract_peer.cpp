#include "can_raw_contract_peer.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace suitkf::test {

bool can_raw_filter_matches(const can_filter& filter, canid_t id) {
  const bool inverted = (filter.can_id & CAN_INV_FILTER) != 0;
  const canid_t fid = filter.can_id & ~CAN_INV_FILTER;
  const bool match = (id & filter.can_mask) == (fid & filter.can_mask);
  return inverted ? !match : match;
}

CanRawContractPeer::CanRawContractPeer(std::string interface) : interface_(std::move(interface)) {}

CanRawContractPeer::~CanRawContractPeer() { hang_up(); }

void CanRawContractPeer::hang_up() {
  if (bus_fd_ >= 0) ::close(bus_fd_);
  bus_fd_ = -1;
}

int CanRawContractPeer::open_raw(const linux_can::CanRawSocketRequest& request) {
  if (request.interface == nullptr || interface_ != request.interface) return -ENODEV;
  if (!up_) return -ENETDOWN;
  int pair[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) return -errno;
  hang_up();  // one port socket at a time, as a test needs
  bus_fd_ = pair[1];
  // No filters given: the kernel's default filter, every data frame (id 0, mask 0).
  filters_.assign(request.filters, request.filters + request.filter_count);
  if (filters_.empty()) filters_.push_back(can_filter{0, 0});
  error_mask_ = request.error_mask;
  ++opens_;
  return pair[0];
}

bool CanRawContractPeer::accepts(const can_frame& frame) const {
  if ((frame.can_id & CAN_ERR_FLAG) != 0) return (frame.can_id & error_mask_ & CAN_ERR_MASK) != 0;
  for (const can_filter& f : filters_) {
    if (can_raw_filter_matches(f, frame.can_id)) return true;
  }
  return false;
}

bool CanRawContractPeer::deliver(const can_frame& frame) {
  if (bus_fd_ < 0 || !accepts(frame)) return false;
  return ::send(bus_fd_, &frame, sizeof frame, MSG_NOSIGNAL) == sizeof frame;
}

bool CanRawContractPeer::take_sent(can_frame* frame, int timeout_ms) {
  if (bus_fd_ < 0) return false;
  pollfd p{bus_fd_, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return false;
  unsigned char buf[128];
  const ssize_t n = ::recv(bus_fd_, buf, sizeof buf, MSG_DONTWAIT);
  if (n != static_cast<ssize_t>(sizeof(can_frame))) {
    // CAN_RAW would have failed this write with EINVAL.
    if (n > 0) ++violations_;
    return false;
  }
  std::memcpy(frame, buf, sizeof *frame);
  return true;
}

void CanRawContractPeer::set_down() {
  up_ = false;
  hang_up();
}

void CanRawContractPeer::set_up() { up_ = true; }

}  // namespace suitkf::test
