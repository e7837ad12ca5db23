#include "flash_store.hpp"

#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards::stm32 {
namespace {

using cortex_m::reg;

// The longest operation, a 128 KiB sector erase, takes at most 2 s (datasheet t_ERASE128KB at
// x32): at 168 MHz and a few cycles per poll, 200 million polls are more than enough.
constexpr uint32_t kMaxPolls = 200000000u;

bool wait_not_busy() {
  for (uint32_t i = 0; i < kMaxPolls; ++i) {
    if ((reg(kFlashInterface + kFlashSr) & kFlashSrBsy) == 0) return true;
  }
  return false;
}

bool unlock() {
  if ((reg(kFlashInterface + kFlashCr) & kFlashCrLock) == 0) return true;
  reg(kFlashInterface + kFlashKeyr) = kFlashKey1;
  reg(kFlashInterface + kFlashKeyr) = kFlashKey2;
  return (reg(kFlashInterface + kFlashCr) & kFlashCrLock) == 0;
}

void lock() { reg(kFlashInterface + kFlashCr) = kFlashCrLock; }

// Clears the sticky error flags (write 1 to clear), then says whether an operation set one.
void clear_errors() { reg(kFlashInterface + kFlashSr) = kFlashSrErrors; }
bool no_errors() { return (reg(kFlashInterface + kFlashSr) & kFlashSrErrors) == 0; }

bool erase_sector() {
  reg(kFlashInterface + kFlashCr) = kFlashCrPsizeX32 | kFlashCrSer | (kConfigSector << 3);
  reg(kFlashInterface + kFlashCr) =
      kFlashCrPsizeX32 | kFlashCrSer | (kConfigSector << 3) | kFlashCrStrt;
  return wait_not_busy() && no_errors();
}

bool program_word(uint32_t address, uint32_t value) {
  reg(address) = value;
  return wait_not_busy() && no_errors();
}

uint32_t word_of(const uint8_t* data, size_t size, size_t offset) {
  uint32_t w = 0;
  for (size_t k = 0; k < 4; ++k) {
    const uint32_t byte = offset + k < size ? data[offset + k] : 0xFFu;  // padding stays erased
    w |= byte << (8 * k);
  }
  return w;
}

}  // namespace

bool FlashSectorStore::load(uint8_t* out, size_t capacity, size_t* size) {
  *size = 0;
  const uint32_t length = reg(kConfigSectorBase);
  if (length == kErasedWord) return true;  // nothing stored
  // A length past the sector is a corrupt sector: the bytes that fit go to the decoder, which
  // refuses them with its reason.
  size_t n = length < capacity ? length : capacity;
  if (n > kConfigSectorSize - 4) n = kConfigSectorSize - 4;
  for (size_t i = 0; i < n; i += 4) {
    const uint32_t w = reg(kConfigSectorBase + 4 + static_cast<uint32_t>(i));
    for (size_t k = 0; k < 4 && i + k < n; ++k) out[i + k] = static_cast<uint8_t>(w >> (8 * k));
  }
  *size = n;
  return true;
}

bool FlashSectorStore::save(const uint8_t* data, size_t size) {
  if (size + 4 > kConfigSectorSize) return false;
  if (!wait_not_busy() || !unlock()) return false;
  clear_errors();
  bool ok = erase_sector();
  if (ok) reg(kFlashInterface + kFlashCr) = kFlashCrPsizeX32 | kFlashCrPg;
  // The record first, its length last: a save cut short leaves an erased length (nothing
  // stored), never a length over a half-written record.
  for (size_t i = 0; ok && i < size; i += 4)
    ok = program_word(kConfigSectorBase + 4 + static_cast<uint32_t>(i), word_of(data, size, i));
  if (ok) ok = program_word(kConfigSectorBase, static_cast<uint32_t>(size));
  lock();
  for (size_t i = 0; ok && i < size; i += 4)
    ok = reg(kConfigSectorBase + 4 + static_cast<uint32_t>(i)) == word_of(data, size, i);
  return ok;
}

}  // namespace suitkf::boards::stm32
