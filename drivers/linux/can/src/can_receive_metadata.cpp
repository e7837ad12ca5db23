#include "suitkf/linux/can/can_receive_metadata.hpp"

#include <sys/time.h>

#include <cstring>

namespace suitkf::linux_can {

CanReceiveMetadata parse_can_receive_metadata(const msghdr& message) {
  CanReceiveMetadata m;
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr;
       c = CMSG_NXTHDR(const_cast<msghdr*>(&message), c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMP && c->cmsg_len >= CMSG_LEN(sizeof(timeval))) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      m.has_timestamp = true;
      m.timestamp_realtime_us = static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
    } else if (c->cmsg_type == SO_RXQ_OVFL && c->cmsg_len >= CMSG_LEN(sizeof(uint32_t))) {
      std::memcpy(&m.drop_count, CMSG_DATA(c), sizeof m.drop_count);
      m.has_drop_count = true;
    }
  }
  return m;
}

uint32_t DropCounter::update(const CanReceiveMetadata& metadata) {
  if (!metadata.has_drop_count || metadata.drop_count == last_) return 0;
  const uint32_t fresh = metadata.drop_count - last_;  // modulo 2^32
  last_ = metadata.drop_count;
  return fresh;
}

}  // namespace suitkf::linux_can
