#include "suitkf/linux/can/socket_can_port.hpp"

#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

#include "can_errno.hpp"
#include "suitkf/linux/can/can_frame_codec.hpp"
#include "suitkf/linux/common/monotonic_deadline.hpp"

namespace suitkf::linux_can {
namespace {

using hal::IoStatus;

int64_t clock_us(clockid_t id) {
  timespec t{};
  clock_gettime(id, &t);
  return static_cast<int64_t>(t.tv_sec) * 1000000 + t.tv_nsec / 1000;
}

bool set_flag(int fd, int option) {
  const int on = 1;
  return setsockopt(fd, SOL_SOCKET, option, &on, sizeof on) == 0;
}

}  // namespace

SocketCanPort::SocketCanPort(CanSocketFactory& factory, SocketCanConfig config)
    : factory_(factory), config_(std::move(config)) {
  for (const CanFilter& f : config_.filters) raw_filters_.push_back(to_can_raw_filter(f));
}

SocketCanPort::~SocketCanPort() { close(); }

IoStatus SocketCanPort::open() {
  if (is_open()) return IoStatus::kOk;
  CanRawSocketRequest request;
  request.interface = config_.interface.c_str();
  request.filters = raw_filters_.data();
  request.filter_count = raw_filters_.size();
  request.error_mask = config_.error_mask;
  const int fd = factory_.open_raw(request);
  if (fd < 0) {
    last_open_errno_ = -fd;
    return open_status_from_errno(-fd);
  }
  // Generic socket options: the same calls on a CAN_RAW socket and on the contract peer.
  const bool ok = (config_.timestamps != TimestampSource::kSocket || set_flag(fd, SO_TIMESTAMP)) &&
                  set_flag(fd, SO_RXQ_OVFL) &&
                  (config_.receive_buffer_bytes <= 0 ||
                   setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &config_.receive_buffer_bytes,
                              sizeof config_.receive_buffer_bytes) == 0);
  if (!ok) {
    last_open_errno_ = errno;
    ::close(fd);
    return IoStatus::kIoError;
  }
  fd_ = fd;
  last_open_errno_ = 0;
  drops_.reset();
  bus_off_ = false;
  has_pending_ = false;
  return IoStatus::kOk;
}

IoStatus SocketCanPort::reconnect() {
  close();
  return open();
}

void SocketCanPort::close() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  has_pending_ = false;
}

IoStatus SocketCanPort::fail(int error_number) {
  const IoStatus status = io_status_from_errno(error_number);
  if (status == IoStatus::kDisconnected) close();
  return status;
}

hal::TimeUs SocketCanPort::now_us() const {
  if (config_.clock != nullptr) return config_.clock->now_us();
  return static_cast<hal::TimeUs>(clock_us(CLOCK_MONOTONIC));
}

hal::TimeUs SocketCanPort::arrival_time(const CanReceiveMetadata& metadata) const {
  const hal::TimeUs now = now_us();
  if (config_.timestamps != TimestampSource::kSocket || !metadata.has_timestamp) return now;
  // The frame's age by the wall clock, moved into the monotonic time base. A wall-clock step
  // between queueing and reading skews one frame; a negative age is clamped to "now".
  int64_t age_us = clock_us(CLOCK_REALTIME) - metadata.timestamp_realtime_us;
  if (age_us < 0) age_us = 0;
  return static_cast<hal::TimeUs>(age_us) > now ? 0 : now - static_cast<hal::TimeUs>(age_us);
}

IoStatus SocketCanPort::deliver(const can_frame& raw, hal::TimeUs arrival, hal::CanFrame* frame,
                                hal::TimeUs* arrival_us) {
  *frame = decode_can_frame(raw);
  *arrival_us = arrival;
  if (!frame->error) return IoStatus::kOk;
  if ((frame->id & CAN_ERR_BUSOFF) != 0) bus_off_ = true;
  if ((frame->id & CAN_ERR_RESTARTED) != 0) bus_off_ = false;
  return IoStatus::kBusError;
}

IoStatus SocketCanPort::receive(hal::CanFrame* frame, hal::TimeUs* arrival_us,
                                uint32_t timeout_ms) {
  if (frame == nullptr || arrival_us == nullptr) return IoStatus::kInvalidArgument;
  if (has_pending_) {
    has_pending_ = false;
    return deliver(pending_, pending_arrival_, frame, arrival_us);
  }
  if (!is_open()) return IoStatus::kDisconnected;
  const linux_common::MonotonicDeadline deadline(timeout_ms);
  for (;;) {
    can_frame raw{};
    iovec iov{&raw, sizeof raw};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(uint32_t))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n == static_cast<ssize_t>(sizeof raw) && (msg.msg_flags & MSG_TRUNC) == 0) {
      const CanReceiveMetadata metadata = parse_can_receive_metadata(msg);
      const hal::TimeUs arrival = arrival_time(metadata);
      const uint32_t fresh_drops = drops_.update(metadata);
      if (fresh_drops > 0) {
        dropped_frames_ += fresh_drops;
        pending_ = raw;
        pending_arrival_ = arrival;
        has_pending_ = true;
        return IoStatus::kOverflow;
      }
      return deliver(raw, arrival, frame, arrival_us);
    }
    if (n == 0) {  // end of stream: CAN_RAW never does this; the contract peer hung up
      close();
      return IoStatus::kDisconnected;
    }
    if (n > 0) return IoStatus::kIoError;  // not a classic frame (CAN FD is not enabled)
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return fail(errno);

    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, deadline.remaining_ms());
    if (r < 0) {
      if (errno == EINTR) continue;
      return fail(errno);
    }
    if (r == 0) return IoStatus::kTimeout;
    // POLLERR: the next recvmsg() returns the socket error (ENETDOWN after `ip link set down`).
  }
}

IoStatus SocketCanPort::send(const hal::CanFrame& frame, uint32_t timeout_ms) {
  can_frame raw{};
  const IoStatus encoded = encode_can_frame(frame, &raw);
  if (encoded != IoStatus::kOk) return encoded;
  if (!is_open()) return IoStatus::kDisconnected;
  const linux_common::MonotonicDeadline deadline(timeout_ms);
  for (;;) {
    const ssize_t n = ::send(fd_, &raw, sizeof raw, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof raw)) return IoStatus::kOk;
    if (n >= 0) return IoStatus::kIoError;
    if (errno == EINTR) continue;
    if (errno != ENOBUFS && errno != EAGAIN && errno != EWOULDBLOCK) return fail(errno);
    // The interface's transmit queue is full. CAN_RAW says ENOBUFS at once and poll() cannot
    // wait for room in a qdisc, so retry every 200 us until the deadline.
    if (deadline.remaining_ms() == 0) return IoStatus::kTimeout;
    const timespec pause{0, 200000};
    nanosleep(&pause, nullptr);
  }
}

}  // namespace suitkf::linux_can
