// The stm32f405's configuration sector: the calibration record (firmware/calibration_record.hpp)
// kept in flash sector 11 (0x080E0000, 128 KiB; RM0090 3.3, table 5), programmed through the
// flash interface (RM0090 3.5-3.9): unlock with the KEYR sequence, erase the sector (SER, SNB 11,
// STRT), program 32-bit words (PG, PSIZE x32), lock. Layout: word 0 the record's length in bytes
// (0xFFFFFFFF: erased, nothing stored), then the record, little-endian words.
//
// A save erases the sector first: 1-2 s (RM0090 / the datasheet's t_ERASE128KB) during which the
// core stalls on every flash fetch, so the loop misses those frames; it happens once, when a
// calibration's hold ends. QEMU's netduinoplus2 does not model the flash interface: the driver
// runs on the host against a model of it (tests/firmware/stm32_flash_store_test.cpp), and only the
// hardware image uses it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/firmware/calibration_record.hpp"

namespace suitkf::boards::stm32 {

inline constexpr uint32_t kFlashInterface = 0x40023C00;
inline constexpr uint32_t kFlashKeyr = 0x04, kFlashSr = 0x0C, kFlashCr = 0x10;
inline constexpr uint32_t kFlashKey1 = 0x45670123u, kFlashKey2 = 0xCDEF89ABu;
inline constexpr uint32_t kFlashSrBsy = 1u << 16;
inline constexpr uint32_t kFlashSrErrors = 0xF2u;  // PGSERR, PGPERR, PGAERR, WRPERR, OPERR
inline constexpr uint32_t kFlashCrPg = 1u << 0, kFlashCrSer = 1u << 1, kFlashCrStrt = 1u << 16,
                          kFlashCrLock = 1u << 31;
inline constexpr uint32_t kFlashCrPsizeX32 = 2u << 8;
inline constexpr uint32_t kConfigSector = 11;
inline constexpr uint32_t kConfigSectorBase = 0x080E0000u;
inline constexpr uint32_t kConfigSectorSize = 128u * 1024u;
inline constexpr uint32_t kErasedWord = 0xFFFFFFFFu;

class FlashSectorStore final : public firmware::ConfigStore {
 public:
  bool load(uint8_t* out, size_t capacity, size_t* size) override;
  // Erases the sector, programs the length and the record, locks, and reads it back; false on a
  // flash error, a timeout or a mismatch (the sector then holds no valid record).
  bool save(const uint8_t* data, size_t size) override;
};

}  // namespace suitkf::boards::stm32
