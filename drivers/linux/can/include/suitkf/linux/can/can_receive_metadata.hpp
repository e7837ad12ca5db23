// What recvmsg() says about a frame besides its bytes: the SO_TIMESTAMP arrival time and the
// SO_RXQ_OVFL drop counter (frames the kernel dropped because this socket's queue was full).
#pragma once

#include <sys/socket.h>

#include <cstdint>

namespace suitkf::linux_can {

struct CanReceiveMetadata {
  bool has_timestamp = false;
  int64_t timestamp_realtime_us = 0;  // SO_TIMESTAMP is CLOCK_REALTIME
  bool has_drop_count = false;
  uint32_t drop_count = 0;  // cumulative for the socket
};

CanReceiveMetadata parse_can_receive_metadata(const msghdr& message);

// Turns the socket's cumulative drop counter into "new drops since the last frame": the counter
// only comes with frames received after a drop, and it wraps at 2^32.
class DropCounter {
 public:
  // New drops this frame reveals (0 if none).
  uint32_t update(const CanReceiveMetadata& metadata);
  void reset() { last_ = 0; }  // a new socket counts from 0

 private:
  uint32_t last_ = 0;
};

}  // namespace suitkf::linux_can
