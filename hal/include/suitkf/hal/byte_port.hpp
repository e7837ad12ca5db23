// A byte stream: a UART, a CDC-ACM port, a pipe to a simulator. Reads return what has arrived
// (at least one byte, or kTimeout); writes return how much was accepted.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/hal/io_status.hpp"

namespace suitkf::hal {

class BytePort {
 public:
  virtual IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) = 0;
  virtual IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) = 0;

 protected:
  ~BytePort() = default;
};

}  // namespace suitkf::hal
