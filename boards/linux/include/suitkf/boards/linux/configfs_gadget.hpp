// The Linux board's USB device: a configfs gadget (Documentation/usb/gadget_configfs.rst) with the
// suitkf VID/PID (protocol/usb_ids.hpp) and three functions in one configuration, in this order:
//   ffs.<name>  FunctionFS vendor bulk (mounted at ffs_dir(); binds once FfsLink wrote ep0),
//   acm.<name>  CDC-ACM (gadget tty /dev/ttyGS<port_num>),
//   hid.<name>  HID, usage page 0xFF00, 64-byte input and output reports without ids.
// The vendor function comes first so that it gets the first bulk IN endpoint (0x81).
// destroy() (also the destructor) unbinds the UDC and removes everything create() made.
#pragma once

#include <string>
#include <vector>

namespace suitkf::linux_board {

struct GadgetSettings {
  std::string name = "suitkf-board";  // usb_gadget/<name>, the function instances, ffs source
  std::string udc;                    // empty: the first one in /sys/class/udc
  std::string manufacturer = "suitkf";
  std::string product = "suitkf linux board";
  std::string serial = "linux-0001";
};

class ConfigfsGadget {
 public:
  ConfigfsGadget() = default;
  ~ConfigfsGadget() { destroy(); }
  ConfigfsGadget(const ConfigfsGadget&) = delete;
  ConfigfsGadget& operator=(const ConfigfsGadget&) = delete;

  // Builds the gadget and mounts FunctionFS; false with *error on the first step that failed
  // (what was made so far is removed again).
  bool create(const GadgetSettings& settings, std::string* error);
  const std::string& ffs_dir() const { return ffs_dir_; }
  std::string acm_tty() const;  // /dev/ttyGSn
  // Binds the gadget to its UDC; the host then enumerates it.
  bool bind(std::string* error);
  // /dev/hidgN, from the function's dev attribute (it exists once bound); empty if unknown.
  std::string hidg_path() const;
  // Unbinds from the UDC (the host sees an unplug; the endpoint files start failing).
  void unbind();
  void destroy();

 private:
  bool step(bool ok, const std::string& what, std::string* error);
  bool make_dir(const std::string& path, std::string* error);

  GadgetSettings settings_;
  std::string root_;  // /sys/kernel/config/usb_gadget/<name>
  std::string ffs_dir_;
  std::vector<std::string> dirs_;   // made by create(), removed in reverse
  std::vector<std::string> links_;  // function links in the configuration
  bool mounted_ = false;
  bool bound_ = false;
};

}  // namespace suitkf::linux_board
