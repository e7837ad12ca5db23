/* MPS2+ AN386 (Cortex-M4F): code in ZBT SSRAM1 at 0x00000000 (4 MiB), data in SSRAM2/3 at
   0x20000000 (4 MiB) (Arm AN386 memory map; QEMU's mps2-an386 has the same). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
STACK_SIZE = 16K;
INCLUDE cortex_m_sections.ld
