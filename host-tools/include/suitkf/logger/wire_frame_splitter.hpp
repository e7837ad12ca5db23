// Cuts a suit-link byte stream into wire frames at the 0x00 delimiters, keeping each frame's raw
// bytes (the logger stores frames as received, the decoder runs on a copy). A run longer than any
// valid frame is dropped up to the next delimiter and counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::logger {

class WireFrameSplitter {
 public:
  // Calls on_frame(const uint8_t* frame, size_t size) for every non-empty frame, in order.
  template <typename OnFrame>
  void push(const uint8_t* bytes, size_t size, OnFrame&& on_frame) {
    for (size_t i = 0; i < size; ++i) {
      const uint8_t b = bytes[i];
      if (b != protocol::kFrameDelimiter) {
        if (overlong_) continue;
        if (buffer_.size() == protocol::kMaxEncodedFrameSize) {
          ++overlong_frames_;
          overlong_ = true;
          buffer_.clear();
          continue;
        }
        buffer_.push_back(b);
        continue;
      }
      if (!overlong_ && !buffer_.empty()) on_frame(buffer_.data(), buffer_.size());
      overlong_ = false;
      buffer_.clear();
    }
  }
  uint64_t overlong_frames() const { return overlong_frames_; }

 private:
  std::vector<uint8_t> buffer_;
  bool overlong_ = false;
  uint64_t overlong_frames_ = 0;
};

}  // namespace suitkf::logger
