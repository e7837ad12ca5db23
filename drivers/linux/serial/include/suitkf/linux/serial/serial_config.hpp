// Line settings of a serial port. The defaults are the suit link's: 1 000 000 baud, 8N1, no flow
// control (docs/protocol.md), with DTR raised so that a CDC-ACM device sees a host attached.
#pragma once

#include <cstdint>

namespace suitkf::linux_serial {

enum class Parity : uint8_t { kNone, kOdd, kEven };
enum class FlowControl : uint8_t { kNone, kXonXoff, kRtsCts };

struct SerialConfig {
  uint32_t baud_rate = 1000000;
  uint8_t data_bits = 8;  // 5..8
  Parity parity = Parity::kNone;
  uint8_t stop_bits = 1;  // 1 or 2
  FlowControl flow_control = FlowControl::kNone;
  bool assert_dtr = true;
};

}  // namespace suitkf::linux_serial
