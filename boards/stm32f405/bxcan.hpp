// bxCAN (RM0090 32) of the STM32F405 as a hal::CanPort: CAN1 at 1 Mbit/s, all frames accepted
// into FIFO 0 (filter bank 0 in mask mode, mask 0), polled. For the real board's CAN sensor bus
// (drivers/sensors/suit_can.hpp); QEMU's netduinoplus2 has no CAN controller, so this compiles
// (the boards build checks it) but nothing here has run: it is written against the manual only.
#pragma once

#include <cstdint>

#include "suitkf/hal/can_port.hpp"
#include "suitkf/hal/clock.hpp"

namespace suitkf::boards::stm32 {

class BxCan final : public hal::CanPort {
 public:
  BxCan(uint32_t base, const hal::Clock* clock) : base_(base), clock_(clock) {}
  // kOk when the controller left initialisation mode (it needs 11 recessive bits on the bus).
  hal::IoStatus start(uint32_t apb1_hz);

  hal::IoStatus send(const hal::CanFrame& frame, uint32_t timeout_ms) override;
  hal::IoStatus receive(hal::CanFrame* frame, hal::TimeUs* arrival_us,
                        uint32_t timeout_ms) override;

 private:
  bool wait(uint32_t offset, uint32_t mask, uint32_t value, uint32_t timeout_ms) const;

  uint32_t base_;
  const hal::Clock* clock_;
};

}  // namespace suitkf::boards::stm32
