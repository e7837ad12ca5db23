// errno of a socket call as a hal::IoStatus.
#pragma once

#include <cerrno>

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_tcp {

inline hal::IoStatus status_from_errno(int e) {
  switch (e) {
    case EAGAIN:
    case ETIMEDOUT:
      return hal::IoStatus::kTimeout;
    case ECONNREFUSED:
    case EHOSTUNREACH:
    case ENETUNREACH:
      return hal::IoStatus::kNotFound;
    case EPIPE:
    case ECONNRESET:
    case ENOTCONN:
    case ESHUTDOWN:
      return hal::IoStatus::kDisconnected;
    case EADDRINUSE:
      return hal::IoStatus::kBusy;
    case EACCES:
    case EPERM:
      return hal::IoStatus::kPermission;
    case EINVAL:
      return hal::IoStatus::kInvalidArgument;
    default:
      return hal::IoStatus::kIoError;
  }
}

}  // namespace suitkf::linux_tcp
