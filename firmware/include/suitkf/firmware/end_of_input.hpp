// How a test or simulator tells an MCU image that its sensor stream is over: the bus master's
// Xbus GoToConfig message (MID 0x30, "leave measurement mode", Xsens MT0101P), the way a host
// stops an Xsens sensor. QEMU test images pace their clock on the sensor UART (boards/common
// CmsdkUart::set_paced) and need an explicit end: silence alone would depend on the host's speed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace suitkf::firmware {

// FA (preamble) FF (master) 30 (GoToConfig) 00 (no data) D1 (checksum: FF+30+00+D1 = 0 mod 256).
inline constexpr uint8_t kEndOfInput[] = {0xFA, 0xFF, 0x30, 0x00, 0xD1};
inline constexpr size_t kEndOfInputSize = sizeof(kEndOfInput);

// Recognises kEndOfInput in a byte stream, one byte at a time.
class EndOfInputMatcher {
 public:
  void push(uint8_t b) {
    matched_ = b == kEndOfInput[matched_] ? matched_ + 1 : (b == kEndOfInput[0] ? 1 : 0);
    if (matched_ == kEndOfInputSize) {
      seen_ = true;
      matched_ = 0;
    }
  }
  bool seen() const { return seen_; }

 private:
  size_t matched_ = 0;
  bool seen_ = false;
};

}  // namespace suitkf::firmware
