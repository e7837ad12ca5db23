#include "suitkf/boards/linux/configfs_gadget.hpp"

#include <dirent.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fd_io.hpp"
#include "suitkf/protocol/usb_ids.hpp"

namespace suitkf::linux_board {
namespace {

constexpr const char* kConfigfs = "/sys/kernel/config";

// Usage page 0xFF00, usage 1; 64 input and 64 output bytes (0..255); no report ids.
constexpr unsigned char kHidReportDescriptor[] = {
    0x06, 0x00, 0xff, 0x09, 0x01, 0xa1, 0x01, 0x15, 0x00, 0x26, 0xff, 0x00, 0x75, 0x08,
    0x95, 0x40, 0x09, 0x01, 0x81, 0x02, 0x95, 0x40, 0x09, 0x01, 0x91, 0x02, 0xc0};
static_assert(protocol::kHidReportSize == 0x40, "the report descriptor says 64 bytes");

std::string hex4(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%04x", v);
  return buf;
}

std::string first_udc() {
  DIR* d = opendir("/sys/class/udc");
  if (d == nullptr) return "";
  std::string name;
  while (dirent* e = readdir(d)) {
    if (e->d_name[0] != '.') {
      name = e->d_name;
      break;
    }
  }
  closedir(d);
  return name;
}

}  // namespace

bool ConfigfsGadget::step(bool ok, const std::string& what, std::string* error) {
  if (!ok && error->empty()) *error = what + ": " + std::strerror(errno);
  return ok;
}

bool ConfigfsGadget::make_dir(const std::string& path, std::string* error) {
  if (::mkdir(path.c_str(), 0755) != 0) return step(false, "mkdir " + path, error);
  dirs_.push_back(path);
  return true;
}

bool ConfigfsGadget::create(const GadgetSettings& settings, std::string* error) {
  settings_ = settings;
  error->clear();
  const std::string gadgets = std::string(kConfigfs) + "/usb_gadget";
  if (::access(gadgets.c_str(), F_OK) != 0) {
    // configfs may not be mounted yet (libcomposite must be loaded for usb_gadget to appear).
    ::mount("configfs", kConfigfs, "configfs", 0, nullptr);
    if (::access(gadgets.c_str(), F_OK) != 0) {
      *error = gadgets + " is missing: load libcomposite and mount configfs";
      return false;
    }
  }
  root_ = gadgets + "/" + settings.name;
  const std::string& g = root_;
  const std::string n = settings.name;
  const std::string fn = g + "/functions";
  const std::string cfg = g + "/configs/c.1";
  const bool ok =
      make_dir(g, error) && write_file(g + "/idVendor", hex4(protocol::kUsbVendorId), error) &&
      write_file(g + "/idProduct", hex4(protocol::kUsbProductId), error) &&
      write_file(g + "/bcdDevice", "0x0100", error) && write_file(g + "/bcdUSB", "0x0200", error) &&
      // Miscellaneous / common class / interface association: a composite device with CDC-ACM.
      write_file(g + "/bDeviceClass", "0xEF", error) &&
      write_file(g + "/bDeviceSubClass", "0x02", error) &&
      write_file(g + "/bDeviceProtocol", "0x01", error) && make_dir(g + "/strings/0x409", error) &&
      write_file(g + "/strings/0x409/manufacturer", settings.manufacturer, error) &&
      write_file(g + "/strings/0x409/product", settings.product, error) &&
      write_file(g + "/strings/0x409/serialnumber", settings.serial, error) &&
      make_dir(cfg, error) && make_dir(cfg + "/strings/0x409", error) &&
      write_file(cfg + "/strings/0x409/configuration", "suitkf", error) &&
      write_file(cfg + "/MaxPower", "100", error) && make_dir(fn + "/ffs." + n, error) &&
      make_dir(fn + "/acm." + n, error) && make_dir(fn + "/hid." + n, error) &&
      write_file(fn + "/hid." + n + "/protocol", "0", error) &&
      write_file(fn + "/hid." + n + "/subclass", "0", error) &&
      write_file(fn + "/hid." + n + "/report_length", std::to_string(protocol::kHidReportSize),
                 error) &&
      write_file(fn + "/hid." + n + "/report_desc",
                 std::string(reinterpret_cast<const char*>(kHidReportDescriptor),
                             sizeof kHidReportDescriptor),
                 error);
  if (!ok) {
    destroy();
    return false;
  }
  for (const char* f : {"ffs.", "acm.", "hid."}) {
    const std::string target = fn + "/" + f + n;
    const std::string link = cfg + "/" + f + n;
    if (!step(::symlink(target.c_str(), link.c_str()) == 0, "link " + link, error)) {
      destroy();
      return false;
    }
    links_.push_back(link);
  }
  ffs_dir_ = "/dev/" + n + "-ffs";
  if (::mkdir(ffs_dir_.c_str(), 0755) != 0 && errno != EEXIST) {
    step(false, "mkdir " + ffs_dir_, error);
    destroy();
    return false;
  }
  if (!step(::mount(n.c_str(), ffs_dir_.c_str(), "functionfs", 0, nullptr) == 0,
            "mount functionfs " + n + " on " + ffs_dir_, error)) {
    destroy();
    return false;
  }
  mounted_ = true;
  return true;
}

std::string ConfigfsGadget::acm_tty() const {
  const std::string port = read_file(root_ + "/functions/acm." + settings_.name + "/port_num");
  return port.empty() ? "" : "/dev/ttyGS" + port;
}

bool ConfigfsGadget::bind(std::string* error) {
  const std::string udc = settings_.udc.empty() ? first_udc() : settings_.udc;
  if (udc.empty()) {
    *error = "no USB device controller in /sys/class/udc";
    return false;
  }
  if (!write_file(root_ + "/UDC", udc, error)) return false;
  bound_ = true;
  return true;
}

std::string ConfigfsGadget::hidg_path() const {
  const std::string dev = read_file(root_ + "/functions/hid." + settings_.name + "/dev");
  if (dev.empty()) return "";
  // /sys/dev/char/MAJ:MIN/uevent names the node: DEVNAME=hidg0.
  const std::string uevent = read_file("/sys/dev/char/" + dev + "/uevent");
  const size_t at = uevent.find("DEVNAME=");
  if (at == std::string::npos) return "";
  const size_t end = uevent.find('\n', at);
  return "/dev/" + uevent.substr(at + 8, end == std::string::npos ? end : end - at - 8);
}

void ConfigfsGadget::unbind() {
  if (bound_) write_file(root_ + "/UDC", "\n", nullptr);
  bound_ = false;
}

void ConfigfsGadget::destroy() {
  unbind();
  for (auto it = links_.rbegin(); it != links_.rend(); ++it) ::unlink(it->c_str());
  links_.clear();
  if (mounted_) ::umount2(ffs_dir_.c_str(), MNT_DETACH);
  mounted_ = false;
  for (auto it = dirs_.rbegin(); it != dirs_.rend(); ++it) ::rmdir(it->c_str());
  dirs_.clear();
  if (!ffs_dir_.empty()) ::rmdir(ffs_dir_.c_str());
}

}  // namespace suitkf::linux_board
