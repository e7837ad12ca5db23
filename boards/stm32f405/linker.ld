/* STM32F405RG: 1 MiB flash at 0x08000000, 128 KiB SRAM1+SRAM2 at 0x20000000 (the other 64 KiB of
   the 192 are CCM at 0x10000000, not used: no DMA can reach it) (RM0090 rev 19, 2.3 and 2.4).
   The image may use sectors 0-10 (896 KiB): sector 11 (0x080E0000, the last 128 KiB) is the
   configuration sector (flash_store.hpp), so the link fails before the image could reach it. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 896K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}
STACK_SIZE = 16K;
INCLUDE cortex_m_sections.ld
