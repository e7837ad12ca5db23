// What a board does beyond the HAL's data paths: reboot into its bootloader on the host's
// command. A board without a bootloader says so, and the loop acks kUnsupported.
#pragma once

namespace suitkf::firmware {

class BoardControl {
 public:
  virtual bool has_bootloader() const = 0;
  // Called after the Ack has been sent; does not return on a board that has a bootloader.
  virtual void reboot_to_bootloader() = 0;

 protected:
  ~BoardControl() = default;
};

// Samples a sensor source lost before they reached the loop (bad checksum, garbage, overflow):
// the loop adds them to the diagnostics' dropped_samples.
class SampleLossCounter {
 public:
  virtual uint32_t lost_samples() const = 0;

 protected:
  ~SampleLossCounter() = default;
};

}  // namespace suitkf::firmware
