// Reset and vector table shared by the Cortex-M boards: the linker script of each board places
// .isr_vector at the start of flash and defines the symbols used here. Every external interrupt
// goes through one dispatcher that reads the active IRQ number (IPSR) and calls the board's
// board_irq(); the table is long enough for the largest of them (STM32F405: 82 IRQs).
#include <cstdint>

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void board_irq(int irq);          // defined by the board
void board_systick();             // defined by the board
[[noreturn]] void board_fault();  // defined by the board

[[noreturn]] void Reset_Handler() {
#if defined(__ARM_FP)
  // Full access to CP10 and CP11 (the FPU) before any float instruction: ARMv7-M ARM B3.2.20.
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88) |= 0xFu << 20;
  __asm volatile("dsb\n isb");
#endif
  const uint32_t* src = &_sidata;
  for (uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  for (auto* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  main();
  board_fault();  // main does not return
}

void Default_Handler() { board_fault(); }
void SysTick_Handler() { board_systick(); }
void Irq_Dispatch() {
  uint32_t ipsr = 0;
  __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  board_irq(static_cast<int>(ipsr) - 16);
}
}

namespace {

constexpr int kExternalIrqs = 96;
using Handler = void (*)();

struct VectorTable {
  const void* initial_sp;
  Handler core[15];
  Handler external[kExternalIrqs];
};

constexpr VectorTable make_table() {
  VectorTable t{&_estack, {}, {}};
  t.core[0] = Reset_Handler;                                 // 1: reset
  for (int i = 1; i < 15; ++i) t.core[i] = Default_Handler;  // NMI, faults, SVC, PendSV
  for (int i = 6; i <= 9; ++i) t.core[i] = nullptr;          // vectors 7..10 and 13 are reserved
  t.core[12] = nullptr;
  t.core[14] = SysTick_Handler;  // 15
  for (int i = 0; i < kExternalIrqs; ++i) t.external[i] = Irq_Dispatch;
  return t;
}

}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = make_table();
