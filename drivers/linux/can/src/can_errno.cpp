#include "can_errno.hpp"

#include <cerrno>

namespace suitkf::linux_can {

hal::IoStatus open_status_from_errno(int error_number) {
  switch (error_number) {
    case ENODEV:
    case ENXIO:
      return hal::IoStatus::kNotFound;
    case ENETDOWN:
      return hal::IoStatus::kDisconnected;
    case EACCES:
    case EPERM:
      return hal::IoStatus::kPermission;
    case EINVAL:
    case ENOMEM:  // CAN_RAW_FILTER with more filters than the kernel accepts (512)
      return hal::IoStatus::kInvalidArgument;
    default:  // EAFNOSUPPORT: this kernel has no SocketCAN
      return hal::IoStatus::kIoError;
  }
}

hal::IoStatus io_status_from_errno(int error_number) {
  switch (error_number) {
    case ENETDOWN:  // ip link set can0 down
    case ENODEV:    // the interface was removed (USB-CAN adapter unplugged)
    case ENXIO:
    case EPIPE:  // the contract peer hung up: its stand-in for the above
    case ECONNRESET:
      return hal::IoStatus::kDisconnected;
    case EINVAL:
      return hal::IoStatus::kInvalidArgument;
    default:
      return hal::IoStatus::kIoError;
  }
}

}  // namespace suitkf::linux_can
