#include "suitkf/boards/linux/host_link_selector.hpp"

#include <cstring>

namespace suitkf::linux_board {

bool HostLinkSelector::poll() {
  bool new_session = false;
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i]->poll_session()) {
      // A connection is a session only once it is the one in use (or nobody is).
      if (active_ < 0 || active_ == static_cast<int>(i)) {
        active_ = static_cast<int>(i);
        pending_.clear();
        new_session = true;
      }
    }
  }
  for (size_t i = 0; i < links_.size(); ++i) {
    if (static_cast<int>(i) == active_) continue;
    uint8_t buf[256];
    const hal::IoResult r = links_[i]->receive(buf, sizeof buf, 0);
    if (!r.ok() || r.bytes == 0) continue;
    active_ = static_cast<int>(i);
    pending_.assign(buf, buf + r.bytes);
    new_session = true;
  }
  return new_session;
}

bool HostLinkSelector::host_attached() const {
  if (active_ >= 0) return links_[active_]->host_attached();
  for (const SessionLink* l : links_) {
    if (l->host_attached()) return true;
  }
  return false;
}

hal::IoStatus HostLinkSelector::send_frame(const uint8_t* frame, size_t size) {
  if (active_ >= 0) return links_[active_]->send_frame(frame, size);
  hal::IoStatus result = hal::IoStatus::kDisconnected;
  for (SessionLink* l : links_) {
    if (!l->host_attached()) continue;
    if (l->send_frame(frame, size) == hal::IoStatus::kOk) result = hal::IoStatus::kOk;
  }
  return result;
}

hal::IoResult HostLinkSelector::receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  if (!pending_.empty()) {
    const size_t n = pending_.size() < capacity ? pending_.size() : capacity;
    std::memcpy(dst, pending_.data(), n);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    return {hal::IoStatus::kOk, n};
  }
  if (active_ < 0) return {hal::IoStatus::kTimeout, 0};
  return links_[active_]->receive(dst, capacity, timeout_ms);
}

}  // namespace suitkf::linux_board
