// The suit link on the gadget's FunctionFS vendor-bulk interface: the host's bulk OUT transfers
// are its bytes, each wire frame goes out as one bulk IN transfer (shorter than a packet
// multiple: a wire frame is at most 325 bytes, so it ends with a short packet). ep0's events say
// whether the host has configured the device (ENABLE / DISABLE): that is host_attached().
#pragma once

#include <string>

#include "suitkf/boards/linux/gadget_link.hpp"
#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_board {

class FfsLink final : public GadgetLink {
 public:
  ~FfsLink() override;
  // Writes the descriptors and strings to DIR/ep0 (then the gadget may be bound) and starts the
  // threads. kNotFound: no DIR/ep0 (FunctionFS not mounted there); kIoError: ep0 refused them.
  hal::IoStatus open(const std::string& dir, std::string* error);
  const char* name() const override { return "usb"; }

 private:
  void serve_ep0();
  void read_out();
  void write_in();

  std::string dir_;
  int ep0_ = -1;
};

}  // namespace suitkf::linux_board
