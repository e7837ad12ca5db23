#include "serial_errno.hpp"

#include <cerrno>

namespace suitkf::linux_serial {

hal::IoStatus open_status_from_errno(int error_number) {
  switch (error_number) {
    case EACCES:
    case EPERM:
      return hal::IoStatus::kPermission;
    case EBUSY:
    case EWOULDBLOCK:  // flock(): another process holds the port
      return hal::IoStatus::kBusy;
    case ENOENT:
    case ENODEV:
    case ENXIO:  // the node is there but the device behind it is not (mid-replug)
      return hal::IoStatus::kNotFound;
    case EINVAL:
      return hal::IoStatus::kInvalidArgument;
    default:
      return hal::IoStatus::kIoError;
  }
}

hal::IoStatus io_status_from_errno(int error_number) {
  switch (error_number) {
    case EIO:  // a hung-up tty (cdc-acm after an unplug), a pty whose other side closed
    case ENXIO:
    case ENODEV:
    case EPIPE:
    case ESHUTDOWN:
      return hal::IoStatus::kDisconnected;
    case EACCES:
    case EPERM:
      return hal::IoStatus::kPermission;
    case EBUSY:
      return hal::IoStatus::kBusy;
    case EINVAL:
      return hal::IoStatus::kInvalidArgument;
    default:
      return hal::IoStatus::kIoError;
  }
}

}  // namespace suitkf::linux_serial
