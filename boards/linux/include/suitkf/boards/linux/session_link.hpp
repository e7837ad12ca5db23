// A host link of the Linux board that knows when a new host session may have begun: a TCP
// client connected, or (for the links the host merely opens, such as USB functions) nothing of
// its own; HostLinkSelector then tells sessions apart by who speaks.
#pragma once

#include "suitkf/hal/host_link.hpp"

namespace suitkf::linux_board {

class SessionLink : public hal::HostLink {
 public:
  virtual ~SessionLink() = default;
  // The link's own housekeeping, called once per frame (accepting a client, ...): true when a new
  // host connected to this link since the last call.
  virtual bool poll_session() { return false; }
  virtual const char* name() const = 0;
};

}  // namespace suitkf::linux_board
