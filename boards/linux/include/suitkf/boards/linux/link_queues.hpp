// What the gadget links share between the device loop's thread and their I/O threads: a bounded
// queue of whole wire frames to send (full: the frame is dropped, the loop counts it) and an
// inbox of received host bytes. The gadget's endpoint files block while no host reads, so the
// loop never touches them itself.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace suitkf::linux_board {

class FrameQueue {
 public:
  explicit FrameQueue(size_t capacity) : capacity_(capacity) {}
  // false when full or closed (the frame is not queued).
  bool push(const uint8_t* frame, size_t size);
  // Waits up to timeout_ms for a frame; false on timeout or once closed.
  bool pop(std::vector<uint8_t>* frame, uint32_t timeout_ms);
  void clear();
  void close();
  size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::vector<uint8_t>> frames_;
  size_t capacity_;
  bool closed_ = false;
};

class ByteInbox {
 public:
  void append(const uint8_t* bytes, size_t size);
  // Takes up to capacity bytes, waiting up to timeout_ms for the first; 0 on timeout.
  size_t take(uint8_t* dst, size_t capacity, uint32_t timeout_ms);
  uint64_t total() const { return total_; }  // bytes appended so far

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<uint8_t> bytes_;
  std::atomic<uint64_t> total_{0};
};

}  // namespace suitkf::linux_board
