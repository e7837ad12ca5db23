// The Linux board's host side, as the options pick it: the USB gadget with its three links, a
// TCP listener, or a UART; all behind one HostLinkSelector for the device loop.
#pragma once

#include <memory>
#include <string>

#include "suitkf/boards/linux/acm_link.hpp"
#include "suitkf/boards/linux/board_options.hpp"
#include "suitkf/boards/linux/byte_port_link.hpp"
#include "suitkf/boards/linux/configfs_gadget.hpp"
#include "suitkf/boards/linux/ffs_link.hpp"
#include "suitkf/boards/linux/hid_link.hpp"
#include "suitkf/boards/linux/host_link_selector.hpp"
#include "suitkf/boards/linux/tcp_host_link.hpp"
#include "suitkf/linux/serial/serial_port.hpp"

namespace suitkf::linux_board {

class BoardHost {
 public:
  ~BoardHost() { close(); }
  // false with *error when the host side cannot be set up.
  bool open(const BoardOptions& options, std::string* error);
  HostLinkSelector& link() { return *selector_; }
  // Lets queued frames out (up to timeout_ms), stops the links, removes the gadget.
  void close(uint32_t drain_ms = 0);
  std::string summary() const;

 private:
  bool open_gadget(const BoardOptions& options, std::string* error);
  std::string summary_now() const;

  ConfigfsGadget gadget_;
  std::unique_ptr<FfsLink> ffs_;
  std::unique_ptr<AcmLink> acm_;
  std::unique_ptr<HidLink> hid_;
  std::unique_ptr<TcpHostLink> tcp_;
  std::unique_ptr<linux_serial::SerialPort> serial_;
  std::unique_ptr<BytePortLink> serial_link_;
  std::unique_ptr<HostLinkSelector> selector_;
  std::string summary_;  // of the links, as close() found them
};

}  // namespace suitkf::linux_board
