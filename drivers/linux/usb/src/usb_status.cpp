#include "suitkf/linux/usb/usb_status.hpp"

#include <libusb.h>

namespace suitkf::linux_usb {

hal::IoStatus status_from_libusb(int libusb_error) {
  using hal::IoStatus;
  switch (libusb_error) {
    case LIBUSB_SUCCESS:
      return IoStatus::kOk;
    case LIBUSB_ERROR_TIMEOUT:
      return IoStatus::kTimeout;
    case LIBUSB_ERROR_NO_DEVICE:
      return IoStatus::kDisconnected;
    case LIBUSB_ERROR_NOT_FOUND:
      return IoStatus::kNotFound;
    case LIBUSB_ERROR_BUSY:
      return IoStatus::kBusy;
    case LIBUSB_ERROR_ACCESS:
      return IoStatus::kPermission;
    case LIBUSB_ERROR_INVALID_PARAM:
      return IoStatus::kInvalidArgument;
    case LIBUSB_ERROR_OVERFLOW:
      return IoStatus::kOverflow;
    // A stall (PIPE) is an I/O error of that one transfer; the caller clears the halt.
    case LIBUSB_ERROR_PIPE:
    case LIBUSB_ERROR_IO:
    case LIBUSB_ERROR_INTERRUPTED:
    case LIBUSB_ERROR_NO_MEM:
    case LIBUSB_ERROR_NOT_SUPPORTED:
    case LIBUSB_ERROR_OTHER:
    default:
      return IoStatus::kIoError;
  }
}

}  // namespace suitkf::linux_usb
