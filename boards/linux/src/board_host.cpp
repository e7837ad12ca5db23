#include "suitkf/boards/linux/board_host.hpp"

#include <time.h>
#include <unistd.h>

#include <initializer_list>

namespace suitkf::linux_board {
namespace {

// The HID node appears once the host has enumerated the bound gadget.
std::string wait_for_hidg(const ConfigfsGadget& gadget, int timeout_ms) {
  for (int waited = 0; waited < timeout_ms; waited += 20) {
    const std::string path = gadget.hidg_path();
    if (!path.empty() && ::access(path.c_str(), F_OK) == 0) return path;
    timespec t{0, 20 * 1000000L};
    nanosleep(&t, nullptr);
  }
  return "";
}

}  // namespace

bool BoardHost::open_gadget(const BoardOptions& options, std::string* error) {
  install_wakeup_signal();
  GadgetSettings settings;
  settings.udc = options.udc;
  if (!gadget_.create(settings, error)) return false;
  ffs_ = std::make_unique<FfsLink>();
  if (ffs_->open(gadget_.ffs_dir(), error) != hal::IoStatus::kOk) return false;
  acm_ = std::make_unique<AcmLink>();
  if (acm_->open(gadget_.acm_tty(), error) != hal::IoStatus::kOk) return false;
  if (!gadget_.bind(error)) return false;
  const std::string hidg = wait_for_hidg(gadget_, 5000);
  if (hidg.empty()) {
    *error = "the HID function has no /dev/hidgN after binding";
    return false;
  }
  hid_ = std::make_unique<HidLink>();
  if (hid_->open(hidg, error) != hal::IoStatus::kOk) return false;
  selector_.reset(new HostLinkSelector({ffs_.get(), acm_.get(), hid_.get()}));
  return true;
}

bool BoardHost::open(const BoardOptions& options, std::string* error) {
  switch (options.host) {
    case HostKind::kGadget:
      return open_gadget(options, error);
    case HostKind::kTcp: {
      tcp_ = std::make_unique<TcpHostLink>();
      const hal::IoStatus s = tcp_->listen(options.host_address, options.host_port);
      if (s != hal::IoStatus::kOk) {
        *error = "listen on " + options.host_address + ":" + std::to_string(options.host_port) +
                 ": " + hal::to_string(s);
        return false;
      }
      selector_.reset(new HostLinkSelector({tcp_.get()}));
      return true;
    }
    case HostKind::kSerial: {
      linux_serial::SerialConfig config;
      config.baud_rate = options.serial_baud;
      serial_ = std::make_unique<linux_serial::SerialPort>(
          linux_serial::SerialPortMatch::by_path(options.serial_path), config);
      const hal::IoStatus s = serial_->open();
      if (s != hal::IoStatus::kOk) {
        *error = "serial port " + options.serial_path + ": " + hal::to_string(s);
        return false;
      }
      serial_link_ = std::make_unique<BytePortLink>(serial_.get(), "serial");
      selector_.reset(new HostLinkSelector({serial_link_.get()}));
      return true;
    }
    case HostKind::kNone:
      break;
  }
  *error = "no host link chosen";
  return false;
}

void BoardHost::close(uint32_t drain_ms) {
  summary_ = summary_now();
  for (GadgetLink* l : {static_cast<GadgetLink*>(ffs_.get()), static_cast<GadgetLink*>(acm_.get()),
                        static_cast<GadgetLink*>(hid_.get())}) {
    if (l != nullptr && selector_ && selector_->active() == l) l->drain(drain_ms);
  }
  // Unbinding first makes the endpoint files fail, which ends the threads' blocking calls.
  gadget_.unbind();
  hid_.reset();
  acm_.reset();
  ffs_.reset();
  gadget_.destroy();
}

std::string BoardHost::summary() const { return summary_.empty() ? summary_now() : summary_; }

std::string BoardHost::summary_now() const {
  std::string s;
  for (const GadgetLink* l :
       {static_cast<const GadgetLink*>(ffs_.get()), static_cast<const GadgetLink*>(acm_.get()),
        static_cast<const GadgetLink*>(hid_.get())}) {
    if (l == nullptr) continue;
    s += std::string(s.empty() ? "" : ", ") + l->name() + " " +
         std::to_string(l->frames_written()) + " frames written, " +
         std::to_string(l->frames_dropped()) + " dropped, " + std::to_string(l->bytes_received()) +
         " bytes received";
  }
  return s;
}

}  // namespace suitkf::linux_board
