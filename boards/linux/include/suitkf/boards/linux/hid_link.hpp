// The suit link on the gadget's HID function (/dev/hidgN): each wire frame goes out as 64-byte
// input reports without report ids (protocol/usb_ids.hpp), the last one padded with zeros, which
// the COBS framing reads as empty frames; the host's output reports are its bytes, zeros and all.
#pragma once

#include <string>

#include "suitkf/boards/linux/gadget_link.hpp"
#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_board {

class HidLink final : public GadgetLink {
 public:
  ~HidLink() override;
  hal::IoStatus open(const std::string& hidg_path, std::string* error);
  const char* name() const override { return "hid"; }

 private:
  void read_loop();
  void write_loop();

  int fd_ = -1;
};

}  // namespace suitkf::linux_board
