// A SocketCAN CAN_RAW socket as a hal::CanPort. The bitrate is the system's business
// (`ip link set can0 type can bitrate 1000000`); the port takes the interface as it is.
//
// receive() returns:
//   kOk          a data or RTR frame in *frame, its arrival in *arrival_us
//   kBusError    an error frame in *frame (frame->error, class bits in id, linux/can/error.h
//                details in data); bus_off() tells whether the controller is off the bus
//   kOverflow    the kernel dropped frames because this socket's queue was full
//                (SO_RXQ_OVFL); dropped_frames() has the total. Reported once per loss: the
//                frame that revealed it comes with the next receive()
//   kTimeout     nothing within timeout_ms
//   kDisconnected the interface went down or away (ENETDOWN, ENODEV); the socket is closed,
//                reconnect() opens a new one once the interface is up again
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/can_port.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/linux/can/can_filter.hpp"
#include "suitkf/linux/can/can_receive_metadata.hpp"
#include "suitkf/linux/can/can_socket_factory.hpp"

namespace suitkf::linux_can {

enum class TimestampSource : uint8_t {
  // SO_TIMESTAMP: when the kernel queued the frame (CLOCK_REALTIME), moved into the port's
  // time base by its age at recvmsg(). Unaffected by how late the caller reads.
  kSocket,
  // The time base read right after recvmsg(): includes the caller's latency.
  kReadTime,
};

struct SocketCanConfig {
  std::string interface = "can0";
  std::vector<CanFilter> filters;            // empty: every data frame
  can_err_mask_t error_mask = CAN_ERR_MASK;  // every error class; 0: no error frames
  TimestampSource timestamps = TimestampSource::kSocket;
  int receive_buffer_bytes = 0;  // SO_RCVBUF; 0 keeps the system default
  // The board Clock whose time base arrival_us uses; nullptr: CLOCK_MONOTONIC microseconds.
  const hal::Clock* clock = nullptr;
};

class SocketCanPort final : public hal::CanPort {
 public:
  // The factory must outlive the port.
  SocketCanPort(CanSocketFactory& factory, SocketCanConfig config);
  ~SocketCanPort();
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;

  // kOk, kNotFound (no such CAN interface), kDisconnected (it exists but is down),
  // kPermission, kInvalidArgument (too many filters), kIoError (no SocketCAN in the kernel:
  // EAFNOSUPPORT, or another failure).
  hal::IoStatus open();
  hal::IoStatus reconnect();
  void close();
  bool is_open() const { return fd_ >= 0; }

  hal::IoStatus send(const hal::CanFrame& frame, uint32_t timeout_ms) override;
  hal::IoStatus receive(hal::CanFrame* frame, hal::TimeUs* arrival_us,
                        uint32_t timeout_ms) override;

  uint64_t dropped_frames() const { return dropped_frames_; }
  bool bus_off() const { return bus_off_; }
  // The errno of the last failed open() (for a message: EAFNOSUPPORT says "no SocketCAN").
  int last_open_errno() const { return last_open_errno_; }
  int native_handle() const { return fd_; }

 private:
  hal::IoStatus fail(int error_number);
  hal::TimeUs now_us() const;
  hal::TimeUs arrival_time(const CanReceiveMetadata& metadata) const;
  hal::IoStatus deliver(const can_frame& raw, hal::TimeUs arrival, hal::CanFrame* frame,
                        hal::TimeUs* arrival_us);

  CanSocketFactory& factory_;
  SocketCanConfig config_;
  std::vector<can_filter> raw_filters_;
  int fd_ = -1;
  int last_open_errno_ = 0;
  DropCounter drops_;
  uint64_t dropped_frames_ = 0;
  bool bus_off_ = false;
  bool has_pending_ = false;  // a frame held back behind a kOverflow report
  can_frame pending_{};
  hal::TimeUs pending_arrival_ = 0;
};

}  // namespace suitkf::linux_can
