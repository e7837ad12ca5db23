// A stand-in for the kernel's CAN_RAW on a machine without AF_CAN (testing-without-hardware.md):
// SocketCanPort gets one end of socketpair(AF_UNIX, SOCK_SEQPACKET) through the factory seam,
// and this peer plays the bus and the kernel on the other. SEQPACKET keeps message boundaries
// and SO_TIMESTAMP works as on CAN_RAW; what AF_UNIX does not do, the peer enforces itself:
//  - only 16-byte writes (struct can_frame) are frames; anything else is a contract violation,
//  - the acceptance filters and the error mask the port asked for are applied as
//    net/can/af_can.c does (can_rcv_filter): error frames (CAN_ERR_FLAG) by class, data frames
//    by (id & mask) == (filter_id & mask), delivered once however many filters match,
//  - an interface that goes down hangs the socket up; opening then fails with ENETDOWN, and
//    with ENODEV for an interface that does not exist.
// What it cannot emulate: the SO_RXQ_OVFL drop counter (the kernel writes that control
// message; a peer cannot), so overflow is tested in the kernel guest (can_guest_test).
#pragma once

#include <linux/can.h>

#include <cstddef>
#include <string>
#include <vector>

#include "suitkf/linux/can/can_socket_factory.hpp"

namespace suitkf::test {

class CanRawContractPeer final : public linux_can::CanSocketFactory {
 public:
  explicit CanRawContractPeer(std::string interface = "vcan0");
  ~CanRawContractPeer();
  CanRawContractPeer(const CanRawContractPeer&) = delete;
  CanRawContractPeer& operator=(const CanRawContractPeer&) = delete;

  int open_raw(const linux_can::CanRawSocketRequest& request) override;

  // A frame on the bus (from another node, or an error frame from the controller). Returns
  // whether CAN_RAW would have delivered it to the port's socket, and delivers it if so.
  bool deliver(const can_frame& frame);
  // The next message the port wrote, within timeout_ms. False on timeout, or if the message
  // was not a 16-byte frame (counted in violations()).
  bool take_sent(can_frame* frame, int timeout_ms);
  size_t violations() const { return violations_; }

  void set_down();  // ip link set down: the port's socket is hung up
  void set_up();
  int opens() const { return opens_; }

 private:
  bool accepts(const can_frame& frame) const;
  void hang_up();

  std::string interface_;
  bool up_ = true;
  int bus_fd_ = -1;
  int opens_ = 0;
  size_t violations_ = 0;
  std::vector<can_filter> filters_;
  can_err_mask_t error_mask_ = 0;
};

// The kernel's rule for one data frame against one CAN_RAW filter (CAN_INV_FILTER inverts it).
bool can_raw_filter_matches(const can_filter& filter, canid_t id);

}  // namespace suitkf::test
