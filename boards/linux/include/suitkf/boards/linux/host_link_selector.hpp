// The device loop's one hal::HostLink over all the links the Linux board serves (USB vendor
// bulk, CDC-ACM and HID at once, or one TCP listener): one host at a time. Until a host speaks,
// what the loop sends (its hellos) goes to every attached link; the link on which host bytes
// arrive becomes the active one and then carries everything, both ways. A new session starts
// when another link speaks, when the active link reports a new connection, or after release()
// (the board calls it when the host stopped the stream) when any link speaks again; poll() says
// so, and the board then configures its loop afresh (a new hello for the new host).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "suitkf/boards/linux/session_link.hpp"

namespace suitkf::linux_board {

class HostLinkSelector final : public hal::HostLink {
 public:
  explicit HostLinkSelector(std::vector<SessionLink*> links) : links_(std::move(links)) {}

  // Once per frame, before the loop runs it: true when a new host session began. The bytes that
  // began it are kept for the loop's next receive().
  bool poll();
  // The active host is done (it stopped the stream): the next one to speak starts a session.
  void release() { active_ = -1; }
  // The active link, or nullptr before any host spoke.
  const SessionLink* active() const { return active_ >= 0 ? links_[active_] : nullptr; }

  bool host_attached() const override;
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override;
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;

 private:
  std::vector<SessionLink*> links_;
  int active_ = -1;
  std::vector<uint8_t> pending_;  // host bytes read by poll(), not yet taken by receive()
};

}  // namespace suitkf::linux_board
