#include "bxcan.hpp"

#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards::stm32 {
namespace {

// RM0090 32.9: control and status, then the mailboxes (stride 0x10) and FIFO 0, then filters.
constexpr uint32_t kMcr = 0x000, kMsr = 0x004, kTsr = 0x008, kRf0r = 0x00C, kEsr = 0x018,
                   kBtr = 0x01C;
constexpr uint32_t kTi0r = 0x180, kTdt0r = 0x184, kTdl0r = 0x188, kTdh0r = 0x18C;
constexpr uint32_t kRi0r = 0x1B0, kRdt0r = 0x1B4, kRdl0r = 0x1B8, kRdh0r = 0x1BC;
constexpr uint32_t kFmr = 0x200, kFm1r = 0x204, kFs1r = 0x20C, kFfa1r = 0x214, kFa1r = 0x21C,
                   kF0r1 = 0x240, kF0r2 = 0x244;
constexpr uint32_t kMcrInrq = 1u << 0, kMcrSleep = 1u << 1, kMcrAbom = 1u << 6;
constexpr uint32_t kMsrInak = 1u << 0;
constexpr uint32_t kTsrTme0 = 1u << 26, kTsrCodeShift = 24;
constexpr uint32_t kRf0rFmp = 3u, kRf0rFovr = 1u << 4, kRf0rRfom = 1u << 5;
constexpr uint32_t kEsrBoff = 1u << 2, kEsrEpvf = 1u << 1;
constexpr uint32_t kTxrq = 1u << 0, kRtr = 1u << 1, kIde = 1u << 2;

}  // namespace

using cortex_m::reg;

bool BxCan::wait(uint32_t offset, uint32_t mask, uint32_t value, uint32_t timeout_ms) const {
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  while ((reg(base_ + offset) & mask) != value) {
    if (clock_->now_us() >= deadline) return false;
  }
  return true;
}

hal::IoStatus BxCan::start(uint32_t apb1_hz) {
  reg(base_ + kMcr) = (reg(base_ + kMcr) & ~kMcrSleep) | kMcrInrq;
  if (!wait(kMsr, kMsrInak, kMsrInak, 10)) return hal::IoStatus::kIoError;
  reg(base_ + kMcr) |= kMcrAbom;  // leave bus-off by itself after 128 x 11 recessive bits
  // 1 Mbit/s: 14 time quanta per bit (sync 1 + BS1 11 + BS2 2: sample point 86 %),
  // prescaler apb1_hz / 14 MHz (3 at 42 MHz); SJW 1.
  const uint32_t prescaler = apb1_hz / 14000000u;
  reg(base_ + kBtr) = (prescaler - 1u) | (10u << 16) | (1u << 20) | (0u << 24);
  // Filter bank 0: 32-bit mask mode, mask 0 (accept all), to FIFO 0.
  reg(base_ + kFmr) |= 1u;  // FINIT
  reg(base_ + kFa1r) &= ~1u;
  reg(base_ + kFs1r) |= 1u;
  reg(base_ + kFm1r) &= ~1u;
  reg(base_ + kFfa1r) &= ~1u;
  reg(base_ + kF0r1) = 0;
  reg(base_ + kF0r2) = 0;
  reg(base_ + kFa1r) |= 1u;
  reg(base_ + kFmr) &= ~1u;
  reg(base_ + kMcr) &= ~kMcrInrq;
  return wait(kMsr, kMsrInak, 0, 10) ? hal::IoStatus::kOk : hal::IoStatus::kTimeout;
}

hal::IoStatus BxCan::send(const hal::CanFrame& f, uint32_t timeout_ms) {
  if (f.dlc > hal::kCanMaxDlc || f.error) return hal::IoStatus::kInvalidArgument;
  if (reg(base_ + kEsr) & kEsrBoff) return hal::IoStatus::kBusError;
  // Wait for any empty mailbox (TME0..2); TSR.CODE then names the next free one.
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  while ((reg(base_ + kTsr) & (7u * kTsrTme0)) == 0) {
    if (clock_->now_us() >= deadline) return hal::IoStatus::kTimeout;
  }
  const uint32_t box = (reg(base_ + kTsr) >> kTsrCodeShift) & 3u;
  const uint32_t m = 0x10u * box;
  const uint32_t id = f.extended ? ((f.id & hal::kCanExtendedIdMask) << 3) | kIde
                                 : (f.id & hal::kCanStandardIdMask) << 21;
  reg(base_ + kTdt0r + m) = f.dlc;
  reg(base_ + kTdl0r + m) = uint32_t{f.data[0]} | uint32_t{f.data[1]} << 8 |
                            uint32_t{f.data[2]} << 16 | uint32_t{f.data[3]} << 24;
  reg(base_ + kTdh0r + m) = uint32_t{f.data[4]} | uint32_t{f.data[5]} << 8 |
                            uint32_t{f.data[6]} << 16 | uint32_t{f.data[7]} << 24;
  reg(base_ + kTi0r + m) = id | (f.rtr ? kRtr : 0u) | kTxrq;
  return hal::IoStatus::kOk;
}

hal::IoStatus BxCan::receive(hal::CanFrame* f, hal::TimeUs* arrival_us, uint32_t timeout_ms) {
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  while ((reg(base_ + kRf0r) & kRf0rFmp) == 0) {
    if (reg(base_ + kEsr) & (kEsrBoff | kEsrEpvf)) return hal::IoStatus::kBusError;
    if (clock_->now_us() >= deadline) return hal::IoStatus::kTimeout;
  }
  *arrival_us = clock_->now_us();  // polled: late by up to the caller's polling interval
  const uint32_t ri = reg(base_ + kRi0r);
  f->extended = (ri & kIde) != 0;
  f->rtr = (ri & kRtr) != 0;
  f->error = false;
  f->id = f->extended ? (ri >> 3) & hal::kCanExtendedIdMask : (ri >> 21) & hal::kCanStandardIdMask;
  f->dlc = static_cast<uint8_t>(reg(base_ + kRdt0r) & 0xFu);
  if (f->dlc > hal::kCanMaxDlc) f->dlc = hal::kCanMaxDlc;
  const uint32_t lo = reg(base_ + kRdl0r), hi = reg(base_ + kRdh0r);
  for (int i = 0; i < 4; ++i) {
    f->data[i] = static_cast<uint8_t>(lo >> (8 * i));
    f->data[4 + i] = static_cast<uint8_t>(hi >> (8 * i));
  }
  const bool overrun = (reg(base_ + kRf0r) & kRf0rFovr) != 0;
  reg(base_ + kRf0r) = kRf0rRfom | (overrun ? kRf0rFovr : 0u);  // release; clear the overrun
  return overrun ? hal::IoStatus::kOverflow : hal::IoStatus::kOk;
}

}  // namespace suitkf::boards::stm32
