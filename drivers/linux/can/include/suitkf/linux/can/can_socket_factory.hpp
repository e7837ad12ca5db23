// The seam between SocketCanPort and the kernel: who makes the CAN_RAW socket. The kernel
// factory does socket(PF_CAN, SOCK_RAW, CAN_RAW), the filters and bind(); a test on a kernel
// without AF_CAN injects a peer over socketpair(AF_UNIX, SOCK_SEQPACKET) instead
// (docs/drivers_linux.md). Everything after creation (send, recvmsg, SO_TIMESTAMP,
// SO_RXQ_OVFL, poll) is the port's own code and runs unchanged on either.
#pragma once

#include <linux/can.h>

#include <cstddef>

namespace suitkf::linux_can {

// What a socket must be: CAN_RAW on `interface`, with the kernel's own filter structures.
struct CanRawSocketRequest {
  const char* interface = nullptr;  // "can0", "vcan0"
  // CAN_RAW_FILTER; filter_count == 0 leaves the kernel default (receive every data frame).
  const can_filter* filters = nullptr;
  size_t filter_count = 0;
  // CAN_RAW_ERR_FILTER: which error classes (linux/can/error.h) arrive as error frames.
  can_err_mask_t error_mask = 0;
};

class CanSocketFactory {
 public:
  // A bound socket descriptor, or -errno: -ENODEV (no such interface, or not a CAN one),
  // -ENETDOWN (the interface is down), -EAFNOSUPPORT (no SocketCAN in this kernel),
  // -EACCES/-EPERM, or another failure.
  virtual int open_raw(const CanRawSocketRequest& request) = 0;

 protected:
  ~CanSocketFactory() = default;
};

// The real one.
class KernelCanSocketFactory final : public CanSocketFactory {
 public:
  int open_raw(const CanRawSocketRequest& request) override;
};

}  // namespace suitkf::linux_can
