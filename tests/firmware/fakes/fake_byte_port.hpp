// A byte port that serves a prepared byte stream, at most `chunk` bytes per read, as a UART
// flooded by its sender would; once the stream is exhausted a read waits out its timeout on the
// fake clock and returns kTimeout.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fakes/fake_clock.hpp"
#include "suitkf/hal/byte_port.hpp"

namespace suitkf::fakes {

class FakeBytePort final : public hal::BytePort {
 public:
  FakeBytePort(FakeClock* clock, std::vector<uint8_t> stream, size_t chunk = 16)
      : clock_(clock), stream_(std::move(stream)), chunk_(chunk) {}

  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override {
    if (pos_ >= stream_.size()) {
      clock_->advance(hal::TimeUs{timeout_ms} * 1000);
      return {hal::IoStatus::kTimeout, 0};
    }
    const size_t n = std::min({capacity, chunk_, stream_.size() - pos_});
    std::memcpy(dst, stream_.data() + pos_, n);
    pos_ += n;
    return {hal::IoStatus::kOk, n};
  }
  hal::IoResult write(const uint8_t*, size_t size, uint32_t) override {
    return {hal::IoStatus::kOk, size};
  }
  size_t consumed() const { return pos_; }

 private:
  FakeClock* clock_;
  std::vector<uint8_t> stream_;
  size_t chunk_;
  size_t pos_ = 0;
};

}  // namespace suitkf::fakes
