// A single-producer, single-consumer byte ring between a UART's receive interrupt and the loop.
// On a single-core Cortex-M the indices only need to be read and written whole (32-bit aligned
// accesses are single-copy atomic) and kept in order by the compiler (volatile).
#pragma once

#include <cstddef>
#include <cstdint>

namespace suitkf::boards {

template <size_t kSize>
class ByteRing {
  static_assert((kSize & (kSize - 1)) == 0, "size must be a power of two");

 public:
  bool full() const { return head_ - tail_ == kSize; }
  bool empty() const { return head_ == tail_; }
  void push(uint8_t b) {  // the caller checks full() first
    buf_[head_ & (kSize - 1)] = b;
    head_ = head_ + 1;
  }
  size_t pop(uint8_t* dst, size_t capacity) {
    size_t n = 0;
    while (n < capacity && !empty()) {
      dst[n++] = buf_[tail_ & (kSize - 1)];
      tail_ = tail_ + 1;
    }
    return n;
  }

 private:
  volatile uint32_t head_ = 0;
  volatile uint32_t tail_ = 0;
  uint8_t buf_[kSize] = {};
};

}  // namespace suitkf::boards
