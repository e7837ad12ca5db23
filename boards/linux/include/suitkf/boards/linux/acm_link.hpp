// The suit link on the gadget's CDC-ACM function: the gadget-side tty (/dev/ttyGSn) in raw mode
// carries the COBS-framed byte stream as it is (the host opens /dev/ttyACMn).
#pragma once

#include <string>

#include "suitkf/boards/linux/gadget_link.hpp"
#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_board {

class AcmLink final : public GadgetLink {
 public:
  ~AcmLink() override;
  // Opens the tty raw and starts the threads. Attached once the host has sent something: what
  // the gadget tty holds before the host opens its port would reach it stale (and a host tty
  // echoes what arrives before it is put in raw mode), so nothing is written before that.
  hal::IoStatus open(const std::string& tty_path, std::string* error);
  const char* name() const override { return "acm"; }

 private:
  void read_loop();
  void write_loop();

  int fd_ = -1;
};

}  // namespace suitkf::linux_board
