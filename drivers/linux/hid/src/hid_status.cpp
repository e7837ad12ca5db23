#include "suitkf/linux/hid/hid_status.hpp"

#include <cerrno>

namespace suitkf::linux_hid {

hal::IoStatus status_from_errno(int err) {
  using hal::IoStatus;
  switch (err) {
    case 0:
      return IoStatus::kOk;
    case ENODEV:
    case ENXIO:
    case EIO:
    case ESHUTDOWN:
      return IoStatus::kDisconnected;
    case ETIMEDOUT:
    case EAGAIN:
      return IoStatus::kTimeout;
    case EACCES:
    case EPERM:
      return IoStatus::kPermission;
    case EBUSY:
      return IoStatus::kBusy;
    case ENOENT:
      return IoStatus::kNotFound;
    case EINVAL:
    case EMSGSIZE:
      return IoStatus::kInvalidArgument;
    case EOVERFLOW:
      return IoStatus::kOverflow;
    default:  // EPIPE (the device stalled the request) and anything else
      return IoStatus::kIoError;
  }
}

}  // namespace suitkf::linux_hid
