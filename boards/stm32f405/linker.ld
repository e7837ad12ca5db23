/* STM32F405RG: 1 MiB flash at 0x08000000, 128 KiB SRAM1+SRAM2 at 0x20000000 (the other 64 KiB of
   the 192 are CCM at 0x10000000, not used: no DMA can reach it) (RM0090 rev 19, 2.3 and 2.4). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}
STACK_SIZE = 16K;
INCLUDE cortex_m_sections.ld
