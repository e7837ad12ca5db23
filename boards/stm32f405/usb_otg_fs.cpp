// USB OTG FS device (RM0090 rev 19: 34.16 registers, 34.17 "OTG_FS programming model", device
// initialisation 34.17.3, endpoint initialisation 34.17.5, OUT data transfers 34.17.6, IN data
// transfers 34.17.7), with the standard requests of USB 2.0 chapter 9 that enumeration needs.
// Untested on silicon and not runnable in QEMU (no USB controller model): see usb_otg_fs.hpp.
#include "usb_otg_fs.hpp"

#include "stm32_registers.hpp"
#include "suitkf/boards/cortex_m.hpp"
#include "suitkf/protocol/usb_ids.hpp"

namespace suitkf::boards::stm32 {
namespace {

// Core global registers.
constexpr uint32_t kGahbcfg = 0x008, kGusbcfg = 0x00C, kGrstctl = 0x010, kGintsts = 0x014,
                   kGintmsk = 0x018, kGrxstsp = 0x020, kGrxfsiz = 0x024, kDieptxf0 = 0x028,
                   kGccfg = 0x038, kDieptxf1 = 0x104;
// Device registers; endpoint registers at a stride of 0x20; data FIFOs at 0x1000 per endpoint.
constexpr uint32_t kDcfg = 0x800, kDctl = 0x804, kDiepmsk = 0x810, kDoepmsk = 0x814,
                   kDaintmsk = 0x81C, kDiepctl0 = 0x900, kDiepint0 = 0x908, kDieptsiz0 = 0x910,
                   kDtxfsts0 = 0x918, kDoepctl0 = 0xB00, kDoepint0 = 0xB08, kDoeptsiz0 = 0xB10,
                   kPcgcctl = 0xE00, kFifo0 = 0x1000;
constexpr uint32_t ep(uint32_t reg0, int n) { return reg0 + 0x20u * static_cast<uint32_t>(n); }

constexpr uint32_t kGahbcfgGintmsk = 1u << 0;
constexpr uint32_t kGusbcfgPhysel = 1u << 6, kGusbcfgFdmod = 1u << 30, kGusbcfgTrdtShift = 10;
constexpr uint32_t kGrstctlCsrst = 1u << 0, kGrstctlRxfflsh = 1u << 4, kGrstctlTxfflsh = 1u << 5,
                   kGrstctlTxfnumAll = 0x10u << 6, kGrstctlAhbidl = 1u << 31;
constexpr uint32_t kGintRxflvl = 1u << 4, kGintUsbsusp = 1u << 11, kGintUsbrst = 1u << 12,
                   kGintEnumdne = 1u << 13, kGintIepint = 1u << 18, kGintOepint = 1u << 19;
constexpr uint32_t kGccfgPwrdwn = 1u << 16, kGccfgNovbussens = 1u << 21;
constexpr uint32_t kDcfgFullSpeed = 3u, kDcfgDadShift = 4, kDcfgDadMask = 0x7Fu << 4;
constexpr uint32_t kDctlSdis = 1u << 1, kDctlCginak = 1u << 8;
constexpr uint32_t kEpctlUsbaep = 1u << 15, kEpctlBulk = 2u << 18, kEpctlStall = 1u << 21,
                   kEpctlCnak = 1u << 26, kEpctlSnak = 1u << 27, kEpctlSd0pid = 1u << 28,
                   kEpctlEpena = 1u << 31, kEpctlTxfnumShift = 22;
constexpr uint32_t kEpintXfrc = 1u << 0, kOepintStup = 1u << 3;
constexpr uint32_t kTsizPktcntShift = 19, kDoeptsiz0Stupcnt3 = 3u << 29;
// GRXSTSP: EPNUM [3:0], BCNT [14:4], PKTSTS [20:17].
constexpr uint32_t kPktOutData = 2, kPktSetupData = 6;

// FIFO RAM (1.25 KiB = 320 words): RX 128 words (setup packets, two 64-byte packets and their
// status words), EP0 TX 16 words (one packet), EP1 TX 128 words (a whole 325-byte wire frame).
constexpr uint32_t kRxFifoWords = 128, kTx0Words = 16, kTx1Words = 128;

constexpr uint8_t kEp1Out = 0x01, kEp1In = 0x81;
constexpr uint8_t kStringManufacturer = 1, kStringProduct = 2, kStringSerial = 3;

// USB 2.0 9.6.1: bcdUSB 2.00, class per interface, EP0 64 bytes, the suitkf ids, bcdDevice 0.01.
constexpr uint8_t kDeviceDescriptor[18] = {18,
                                           1,
                                           0x00,
                                           0x02,
                                           0,
                                           0,
                                           0,
                                           64,
                                           static_cast<uint8_t>(protocol::kUsbVendorId & 0xFF),
                                           static_cast<uint8_t>(protocol::kUsbVendorId >> 8),
                                           static_cast<uint8_t>(protocol::kUsbProductId & 0xFF),
                                           static_cast<uint8_t>(protocol::kUsbProductId >> 8),
                                           0x01,
                                           0x00,
                                           kStringManufacturer,
                                           kStringProduct,
                                           kStringSerial,
                                           1};
// 9.6.3, 9.6.5, 9.6.6: one configuration (bus powered, 100 mA), one vendor interface, two bulk
// endpoints of 64 bytes.
constexpr uint8_t kConfigurationDescriptor[32] = {
    9, 2, 32,      0, 1,  1,    0, 0x80, 50,  // configuration
    9, 4, 0,       0, 2,  0xFF, 0, 0,    0,   // interface 0: vendor specific, 2 endpoints
    7, 5, kEp1Out, 2, 64, 0,    0,            // EP1 OUT, bulk, 64
    7, 5, kEp1In,  2, 64, 0,    0,            // EP1 IN, bulk, 64
};
constexpr const char* kManufacturer = "suitkf";
constexpr const char* kProduct = "suitkf controller (stm32f405)";

}  // namespace

using cortex_m::reg;

volatile uint32_t& UsbOtgFsDevice::r(uint32_t offset) const { return reg(base_ + offset); }

bool UsbOtgFsDevice::start(const char* serial) {
  serial_ = serial != nullptr ? serial : "";
  // RM0090 7.3.11 (AHB2ENR.OTGFSEN), 8.4: PA11/PA12 alternate function 10.
  reg(kRcc + kRccAhb2Enr) |= 1u << 7;
  reg(kGpioA + kGpioModer) |= (2u << 22) | (2u << 24);
  reg(kGpioA + kGpioAfrh) |= (10u << 12) | (10u << 16);
  // 34.17.1 core initialisation: wait for the AHB master to idle, soft reset.
  int spins = 0;
  while (!(r(kGrstctl) & kGrstctlAhbidl))
    if (++spins > 100000) return false;
  r(kGrstctl) = kGrstctlCsrst;
  spins = 0;
  while (r(kGrstctl) & kGrstctlCsrst)
    if (++spins > 100000) return false;
  // Device mode forced, the embedded full-speed PHY, turnaround 6 (34.16.2: AHB above 32 MHz).
  r(kGusbcfg) = kGusbcfgPhysel | kGusbcfgFdmod | (6u << kGusbcfgTrdtShift);
  // Transceiver on; no VBUS sensing (the controller board feeds VBUS to no pin).
  r(kGccfg) = kGccfgPwrdwn | kGccfgNovbussens;
  r(kPcgcctl) = 0;
  // 34.17.3 device initialisation: full speed, address 0, interrupts.
  r(kDcfg) = kDcfgFullSpeed;
  r(kGintsts) = 0xFFFFFFFFu;
  r(kGintmsk) = kGintUsbrst | kGintEnumdne | kGintRxflvl | kGintIepint | kGintOepint | kGintUsbsusp;
  r(kGahbcfg) = kGahbcfgGintmsk;
  cortex_m::enable_irq(irq_);
  r(kDctl) = r(kDctl) & ~kDctlSdis;  // connect: the DP pull-up on
  return true;
}

// 34.17.5 "Initialization on USB reset".
void UsbOtgFsDevice::on_reset() {
  configured_ = false;
  for (int n = 0; n < 4; ++n) r(ep(kDoepctl0, n)) = r(ep(kDoepctl0, n)) | kEpctlSnak;
  r(kDaintmsk) = (1u << 0) | (1u << 16);  // EP0 IN and OUT
  r(kDoepmsk) = kOepintStup | kEpintXfrc;
  r(kDiepmsk) = kEpintXfrc;
  r(kDcfg) = r(kDcfg) & ~kDcfgDadMask;
  r(kGrxfsiz) = kRxFifoWords;
  r(kDieptxf0) = (kTx0Words << 16) | kRxFifoWords;
  r(kDieptxf1) = (kTx1Words << 16) | (kRxFifoWords + kTx0Words);
  r(kGrstctl) = kGrstctlTxfflsh | kGrstctlTxfnumAll;
  while (r(kGrstctl) & kGrstctlTxfflsh) {
  }
  r(kGrstctl) = kGrstctlRxfflsh;
  while (r(kGrstctl) & kGrstctlRxfflsh) {
  }
  arm_ep0_out();
}

void UsbOtgFsDevice::on_enumeration_done() {
  r(kDiepctl0) = r(kDiepctl0) & ~3u;  // MPSIZ 0: 64 bytes on EP0
  r(kDctl) = r(kDctl) | kDctlCginak;
}

void UsbOtgFsDevice::arm_ep0_out() {
  r(kDoeptsiz0) = kDoeptsiz0Stupcnt3 | (1u << kTsizPktcntShift) | 3u * 8u;
  r(kDoepctl0) = r(kDoepctl0) | kEpctlEpena | kEpctlCnak;
}

void UsbOtgFsDevice::arm_ep1_out() {
  r(ep(kDoeptsiz0, 1)) = (1u << kTsizPktcntShift) | kPacketSize;
  r(ep(kDoepctl0, 1)) = r(ep(kDoepctl0, 1)) | kEpctlEpena | kEpctlCnak;
}

void UsbOtgFsDevice::write_fifo(int n, const uint8_t* data, size_t size) {
  volatile uint32_t& fifo = r(kFifo0 + 0x1000u * static_cast<uint32_t>(n));
  for (size_t i = 0; i < size; i += 4) {
    uint32_t w = 0;
    for (size_t k = 0; k < 4 && i + k < size; ++k) w |= uint32_t{data[i + k]} << (8 * k);
    fifo = w;
  }
}

void UsbOtgFsDevice::ep0_send(const uint8_t* data, size_t size, uint16_t max) {
  if (size > max) size = max;
  if (size > kPacketSize) size = kPacketSize;  // every descriptor here fits one packet
  r(kDieptsiz0) = (1u << kTsizPktcntShift) | static_cast<uint32_t>(size);
  r(kDiepctl0) = r(kDiepctl0) | kEpctlEpena | kEpctlCnak;
  write_fifo(0, data, size);
}

void UsbOtgFsDevice::ep0_stall() {
  r(kDiepctl0) = r(kDiepctl0) | kEpctlStall;
  r(kDoepctl0) = r(kDoepctl0) | kEpctlStall;
}

size_t UsbOtgFsDevice::string_descriptor(uint8_t index, uint8_t* out) const {
  if (index == 0) {  // 9.6.7: the language ids, English (US)
    out[0] = 4, out[1] = 3, out[2] = 0x09, out[3] = 0x04;
    return 4;
  }
  const char* s = index == kStringManufacturer ? kManufacturer
                  : index == kStringProduct    ? kProduct
                  : index == kStringSerial     ? serial_
                                               : nullptr;
  if (s == nullptr) return 0;
  size_t n = 2;
  for (; *s != '\0' && n + 2 <= kPacketSize; ++s) {  // UTF-16LE of ASCII
    out[n++] = static_cast<uint8_t>(*s);
    out[n++] = 0;
  }
  out[0] = static_cast<uint8_t>(n);
  out[1] = 3;
  return n;
}

void UsbOtgFsDevice::on_setup(const Setup& s) {
  uint8_t buf[kPacketSize];
  const uint8_t type = static_cast<uint8_t>(s.value >> 8);
  if (s.request_type == 0x80 && s.request == 6) {  // GET_DESCRIPTOR
    if (type == 1) return ep0_send(kDeviceDescriptor, sizeof kDeviceDescriptor, s.length);
    if (type == 2)
      return ep0_send(kConfigurationDescriptor, sizeof kConfigurationDescriptor, s.length);
    if (type == 3) {
      const size_t n = string_descriptor(static_cast<uint8_t>(s.value & 0xFF), buf);
      if (n > 0) return ep0_send(buf, n, s.length);
    }
    return ep0_stall();
  }
  if (s.request_type == 0x00 && s.request == 5) {  // SET_ADDRESS: before the status stage
    r(kDcfg) = (r(kDcfg) & ~kDcfgDadMask) | ((s.value & 0x7Fu) << kDcfgDadShift);
    return ep0_send(nullptr, 0, 0);
  }
  if (s.request_type == 0x00 && s.request == 9) {  // SET_CONFIGURATION
    if (s.value == 1) {
      // 34.17.5 "Initialization on SetConfiguration": EP1 IN on TX FIFO 1, EP1 OUT armed.
      r(ep(kDiepctl0, 1)) = kPacketSize | kEpctlUsbaep | kEpctlBulk | (1u << kEpctlTxfnumShift) |
                            kEpctlSd0pid | kEpctlSnak;
      r(ep(kDoepctl0, 1)) = kPacketSize | kEpctlUsbaep | kEpctlBulk | kEpctlSd0pid;
      r(kDaintmsk) = r(kDaintmsk) | (1u << 1) | (1u << 17);
      arm_ep1_out();
      configured_ = true;
    } else if (s.value == 0) {
      configured_ = false;
    } else {
      return ep0_stall();
    }
    return ep0_send(nullptr, 0, 0);
  }
  if (s.request_type == 0x80 && s.request == 8) {  // GET_CONFIGURATION
    buf[0] = configured_ ? 1 : 0;
    return ep0_send(buf, 1, s.length);
  }
  if ((s.request_type & 0x7F) <= 2 && s.request == 0 && (s.request_type & 0x80)) {  // GET_STATUS
    buf[0] = buf[1] = 0;
    return ep0_send(buf, 2, s.length);
  }
  ep0_stall();  // everything else, class and vendor requests included: none are used
}

void UsbOtgFsDevice::on_rx_fifo() {
  const uint32_t st = r(kGrxstsp);
  const int n = static_cast<int>(st & 0xFu);
  const uint32_t count = (st >> 4) & 0x7FFu;
  const uint32_t kind = (st >> 17) & 0xFu;
  volatile uint32_t& fifo = r(kFifo0);
  if (kind == kPktSetupData) {
    setup_words_[0] = fifo;
    setup_words_[1] = fifo;
    return;
  }
  if (kind != kPktOutData) return;  // transfer / setup completed: handled on OEPINT
  for (uint32_t i = 0; i < count; i += 4) {
    const uint32_t w = fifo;
    for (uint32_t k = 0; k < 4 && i + k < count; ++k) {
      const uint8_t b = static_cast<uint8_t>(w >> (8 * k));
      if (n == 1 && rx_head_ - rx_tail_ < kRxRing) {  // room checked before arming: always
        rx_buf_[rx_head_ % kRxRing] = b;
        rx_head_ = rx_head_ + 1;
      }
    }
  }
}

void UsbOtgFsDevice::on_interrupt() {
  const uint32_t st = r(kGintsts) & r(kGintmsk);
  if (st & kGintUsbrst) {
    r(kGintsts) = kGintUsbrst;
    on_reset();
  }
  if (st & kGintEnumdne) {
    r(kGintsts) = kGintEnumdne;
    on_enumeration_done();
  }
  if (st & kGintUsbsusp) {
    r(kGintsts) = kGintUsbsusp;
    configured_ = false;  // a suspended host reads nothing: frames are dropped and counted
  }
  while (r(kGintsts) & kGintRxflvl) on_rx_fifo();
  if (st & kGintOepint) {
    const uint32_t ep0 = r(kDoepint0);
    r(kDoepint0) = ep0;
    if (ep0 & kOepintStup) {
      const Setup s{
          static_cast<uint8_t>(setup_words_[0]), static_cast<uint8_t>(setup_words_[0] >> 8),
          static_cast<uint16_t>(setup_words_[0] >> 16), static_cast<uint16_t>(setup_words_[1]),
          static_cast<uint16_t>(setup_words_[1] >> 16)};
      on_setup(s);
      arm_ep0_out();
    } else if (ep0 & kEpintXfrc) {
      arm_ep0_out();  // a status stage (OUT) completed
    }
    const uint32_t ep1 = r(ep(kDoepint0, 1));
    r(ep(kDoepint0, 1)) = ep1;
    if (ep1 & kEpintXfrc) {
      if (rx_room() >= kPacketSize) {
        arm_ep1_out();
      } else {
        rx_full_ = true;
      }
    }
  }
  if (st & kGintIepint) {
    r(kDiepint0) = r(kDiepint0);
    r(ep(kDiepint0, 1)) = r(ep(kDiepint0, 1));
  }
}

hal::IoStatus UsbOtgFsDevice::send_frame(const uint8_t* frame, size_t size) {
  if (!configured_) return hal::IoStatus::kDisconnected;
  if (size == 0) return hal::IoStatus::kOk;
  // One frame per transfer, whole or not at all: wait (bounded) for the previous transfer, then
  // only start if the TX FIFO can take every word of it (DTXFSTS1.INEPTFSAV, in words).
  const hal::TimeUs deadline = clock_->now_us() + 2000u;
  while (r(ep(kDiepctl0, 1)) & kEpctlEpena) {
    if (!configured_) return hal::IoStatus::kDisconnected;
    if (clock_->now_us() >= deadline) return hal::IoStatus::kTimeout;
  }
  const uint32_t words = static_cast<uint32_t>((size + 3) / 4);
  if ((r(ep(kDtxfsts0, 1)) & 0xFFFFu) < words) return hal::IoStatus::kTimeout;
  const uint32_t packets = static_cast<uint32_t>((size + kPacketSize - 1) / kPacketSize);
  cortex_m::CriticalSection cs;
  r(ep(kDieptsiz0, 1)) = (packets << kTsizPktcntShift) | static_cast<uint32_t>(size);
  r(ep(kDiepctl0, 1)) = r(ep(kDiepctl0, 1)) | kEpctlEpena | kEpctlCnak;
  write_fifo(1, frame, size);
  return hal::IoStatus::kOk;
}

hal::IoResult UsbOtgFsDevice::receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  for (;;) {
    size_t n = 0;
    {
      cortex_m::CriticalSection cs;
      while (n < capacity && rx_tail_ != rx_head_) {
        dst[n++] = rx_buf_[rx_tail_ % kRxRing];
        rx_tail_ = rx_tail_ + 1;
      }
      if (rx_full_ && rx_room() >= kPacketSize) {  // room again: let the host send
        rx_full_ = false;
        arm_ep1_out();
      }
    }
    if (n > 0) return {hal::IoStatus::kOk, n};
    if (!configured_) return {hal::IoStatus::kDisconnected, 0};
    if (clock_->now_us() >= deadline) return {hal::IoStatus::kTimeout, 0};
  }
}

}  // namespace suitkf::boards::stm32
