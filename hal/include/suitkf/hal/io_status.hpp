// The outcome of every HAL and driver I/O call. Errors are values the caller handles: a
// transport never throws, never aborts, and says whether the device went away (kDisconnected,
// try to reconnect) or the call merely found nothing to do (kTimeout).
#pragma once

#include <cstddef>
#include <cstdint>

namespace suitkf::hal {

enum class IoStatus : uint8_t {
  kOk = 0,
  kTimeout,          // nothing arrived / nothing could be sent within the timeout
  kDisconnected,     // the device went away (unplugged, interface down); reconnect later
  kNotFound,         // no device matches (absent, or not yet back after a replug)
  kBusy,             // the device exists but another process holds it
  kPermission,       // the device exists but this user may not open it (see the udev rule)
  kInvalidArgument,  // the caller passed something the transport cannot carry
  kOverflow,         // data arrived faster than it was read; some was lost
  kBusError,         // CAN: an error frame or a bus-off / error-passive state was reported
  kIoError,          // any other failure of the underlying call
};

constexpr const char* to_string(IoStatus s) {
  switch (s) {
    case IoStatus::kOk:
      return "ok";
    case IoStatus::kTimeout:
      return "timeout";
    case IoStatus::kDisconnected:
      return "device disconnected";
    case IoStatus::kNotFound:
      return "device not found";
    case IoStatus::kBusy:
      return "device busy (held by another process)";
    case IoStatus::kPermission:
      return "permission denied (see data/udev/99-suitkf.rules)";
    case IoStatus::kInvalidArgument:
      return "invalid argument";
    case IoStatus::kOverflow:
      return "receive overflow: data lost";
    case IoStatus::kBusError:
      return "CAN bus error";
    case IoStatus::kIoError:
      return "I/O error";
  }
  return "unknown I/O status";
}

// A status and, for reads and writes, how many bytes moved (possibly some even on an error).
struct IoResult {
  IoStatus status = IoStatus::kOk;
  size_t bytes = 0;

  constexpr bool ok() const { return status == IoStatus::kOk; }
};

}  // namespace suitkf::hal
