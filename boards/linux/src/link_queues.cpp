#include "suitkf/boards/linux/link_queues.hpp"

namespace suitkf::linux_board {

bool FrameQueue::push(const uint8_t* frame, size_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_ || frames_.size() >= capacity_) return false;
  frames_.emplace_back(frame, frame + size);
  ready_.notify_one();
  return true;
}

bool FrameQueue::pop(std::vector<uint8_t>* frame, uint32_t timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                       [this] { return closed_ || !frames_.empty(); })) {
    return false;
  }
  if (frames_.empty()) return false;
  *frame = std::move(frames_.front());
  frames_.pop_front();
  return true;
}

void FrameQueue::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
}

void FrameQueue::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  ready_.notify_all();
}

size_t FrameQueue::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_.size();
}

void ByteInbox::append(const uint8_t* bytes, size_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  bytes_.insert(bytes_.end(), bytes, bytes + size);
  total_ += size;
  ready_.notify_one();
}

size_t ByteInbox::take(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (timeout_ms > 0) {
    ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [this] { return !bytes_.empty(); });
  }
  size_t n = 0;
  while (n < capacity && !bytes_.empty()) {
    dst[n++] = bytes_.front();
    bytes_.pop_front();
  }
  return n;
}

}  // namespace suitkf::linux_board
