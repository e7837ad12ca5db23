// The MPS2 boards' sensor UART driver (boards/common CmsdkUart, paced as in the QEMU test
// images) against a model of the CMSDK APB UART as QEMU 7.2 has it (hw/char/cmsdk-apb-uart.c):
// one receive buffer, the sender waits while it is full, and the RX interrupt status is set when
// a byte is received with the interrupt enabled, never by enabling it later. The model delivers
// a byte between any two register accesses, as QEMU's I/O thread may, so that the driver's races
// show deterministically instead of once in a while under load (issue 8).
#include "suitkf/boards/cmsdk_uart.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "suitkf/boards/cortex_m.hpp"
#include "suitkf/boards/systick_clock.hpp"
#include "suitkf/firmware/end_of_input.hpp"

namespace suitkf::boards {
namespace {

constexpr uint32_t kBase = 0x40004000;
constexpr uint32_t kData = kBase + 0x00, kState = kBase + 0x04, kCtrl = kBase + 0x08,
                   kIntClear = kBase + 0x0C;
constexpr uint32_t kRxFull = 1u << 1, kRxEnable = 1u << 1, kRxIntEnable = 1u << 3, kRxInt = 1u << 1;

// When the model's sender puts the next byte into the UART.
enum class Arrival {
  kRightAfterAnEmptyState,  // just after the driver read STATE and saw no byte: the worst time
  kRandom,                  // after any access, with some probability
};

struct UartModel {
  std::vector<uint8_t> stream;
  size_t sent = 0;
  uint32_t ctrl = 0, state = 0, intstatus = 0, rxbuf = 0;
  uint32_t primask = 0;
  bool pending = false;  // the NVIC's pending bit for the UART's RX interrupt
  bool in_handler = false;
  Arrival arrival = Arrival::kRightAfterAnEmptyState;
  std::mt19937 rng{1};
  double probability = 0.3;
  CmsdkUart* uart = nullptr;

  bool can_receive() const {
    return (ctrl & kRxEnable) != 0 && (state & kRxFull) == 0 && sent < stream.size();
  }
  void receive() {
    rxbuf = stream[sent++];
    state |= kRxFull;
    if ((ctrl & kRxIntEnable) != 0) intstatus |= kRxInt;
  }
  bool line() const { return (intstatus & (ctrl >> 2) & kRxInt) != 0; }
  // Takes the interrupt when it is pending and PRIMASK lets it (never nested in itself).
  void take_interrupts() {
    if (line()) pending = true;
    while (pending && primask == 0 && !in_handler) {
      pending = false;
      in_handler = true;
      uart->on_rx_interrupt();
      in_handler = false;
      if (line()) pending = true;
    }
  }
  // The loop busy elsewhere (the filter, the host link, before Start): up to `bytes` arrive.
  void run_sender(size_t bytes) {
    for (size_t i = 0; i < bytes && can_receive(); ++i) {
      receive();
      take_interrupts();
    }
  }
  void after_access(bool saw_empty_state) {
    const bool arrive = arrival == Arrival::kRightAfterAnEmptyState
                            ? saw_empty_state
                            : std::bernoulli_distribution(probability)(rng);
    if (arrive && can_receive()) receive();
    take_interrupts();
  }
};

UartModel* g_model = nullptr;

}  // namespace

namespace cortex_m::host {

uint32_t read(uint32_t address) {
  UartModel& m = *g_model;
  uint32_t v = 0;
  switch (address) {
    case kData:
      v = m.rxbuf;
      m.state &= ~kRxFull;
      break;
    case kState:
      v = m.state;
      break;
    case kCtrl:
      v = m.ctrl;
      break;
    default:
      break;  // SysTick and ICSR read 0: the paced clock only adds what thaw() is told
  }
  m.after_access(address == kState && (v & kRxFull) == 0);
  return v;
}

void write(uint32_t address, uint32_t value) {
  UartModel& m = *g_model;
  if (address == kCtrl) m.ctrl = value & 0x7f;
  if (address == kIntClear) m.intstatus &= ~value;
  m.after_access(false);
}

uint32_t primask() { return g_model->primask; }

void set_primask(uint32_t value) {
  g_model->primask = value;
  g_model->take_interrupts();
}

void wait_for_interrupt() {
  UartModel& m = *g_model;
  if (m.line()) m.pending = true;
  if (m.pending) return;
  if (m.can_receive()) {  // idle: the sender gets its turn
    m.receive();
    if (m.line()) m.pending = true;
    return;
  }
  // Nothing pending and nothing that could come: on QEMU the image sleeps here for good (SysTick
  // wakes it, but the paced wait only sleeps again).
  throw std::runtime_error("deadlock: WFI with no interrupt to come, UART holding " +
                           std::string((m.state & kRxFull) != 0 ? "a byte" : "none") + ", " +
                           std::to_string(m.stream.size() - m.sent) + " bytes unsent");
}

}  // namespace cortex_m::host

namespace {

std::vector<uint8_t> stream_of(size_t size) {
  std::vector<uint8_t> s;
  for (size_t i = 0; i < size; ++i) s.push_back(static_cast<uint8_t>(i * 7 + i / 251));
  for (uint8_t b : firmware::kEndOfInput) s.push_back(b);
  return s;
}

// Reads the paced UART as the loop does (32 bytes, 1 ms) until the input has ended; first the
// sender fills the ring (the image does not read its sensors before the host's Start), and
// between reads it sends up to busy_max bytes.
std::vector<uint8_t> read_all(UartModel* m, size_t busy_max) {
  g_model = m;
  SysTickClock clock;
  clock.start(25000000);
  CmsdkUart uart(kBase, 0);
  m->uart = &uart;
  uart.set_paced(&clock);
  uart.start(16, &clock);
  m->run_sender(2 * CmsdkUart::kRxRing);
  std::vector<uint8_t> got;
  for (;;) {
    uint8_t chunk[32];
    const hal::IoResult r = uart.read(chunk, sizeof chunk, 1);
    if (busy_max > 0) m->run_sender(std::uniform_int_distribution<size_t>(0, busy_max)(m->rng));
    got.insert(got.end(), chunk, chunk + r.bytes);
    if (r.status == hal::IoStatus::kTimeout && r.bytes == 0) break;
    EXPECT_NE(r.status, hal::IoStatus::kOverflow);
  }
  EXPECT_EQ(uart.bytes_received(), got.size());
  g_model = nullptr;
  return got;
}

// More than the ring holds arrives before the loop reads (as before the host's Start): the ring
// fills and the interrupt is masked. The first read unmasks it; a byte arriving just before that
// raised no interrupt and, held in the UART, kept every later byte out: the image waited in WFI
// with its clock frozen for good.
TEST(CmsdkUart, AByteArrivingWhileTheFullRingIsUnmaskedIsNotLost) {
  UartModel m;
  m.stream = stream_of(3 * CmsdkUart::kRxRing);
  m.arrival = Arrival::kRightAfterAnEmptyState;
  std::vector<uint8_t> got;
  ASSERT_NO_THROW(got = read_all(&m, 0));
  EXPECT_EQ(got, m.stream);
}

// Bytes arriving at random points between the driver's register accesses: every byte is read,
// in order, and the read ends only at the end marker.
TEST(CmsdkUart, EveryByteIsReadInOrderWhateverTheArrivalTimes) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    UartModel m;
    m.stream = stream_of(2 * CmsdkUart::kRxRing + seed * 37);
    m.arrival = Arrival::kRandom;
    m.rng.seed(seed);
    m.probability = seed % 2 == 0 ? 0.9 : 0.2;
    std::vector<uint8_t> got;
    ASSERT_NO_THROW(got = read_all(&m, 64)) << "seed " << seed;
    EXPECT_EQ(got, m.stream) << "seed " << seed;
  }
}

}  // namespace
}  // namespace suitkf::boards
