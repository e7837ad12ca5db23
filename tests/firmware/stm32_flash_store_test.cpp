// The stm32f405's configuration sector driver (boards/stm32f405/flash_store.cpp) on the host,
// against a model of the flash interface: QEMU's netduinoplus2 does not model it, and no chip is
// attached here, so this model (from RM0090 3.5-3.9) is what the driver is checked against. It
// enforces what the manual requires: the KEYR sequence before CR can be written (a wrong key
// locks the interface until reset), SER/SNB/STRT for a sector erase, PG and PSIZE x32 for word
// programming, programming only erased words, and sticky error flags cleared by writing 1.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "flash_store.hpp"
#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards::stm32 {
// The model, reached from the host seam's namespace below.
inline namespace flash_model {

constexpr uint32_t kPgserr = 1u << 7, kPgperr = 1u << 6, kWrperr = 1u << 4;

struct FlashModel {
  uint32_t cr = kFlashCrLock;
  uint32_t sr = 0;
  int keys_seen = 0;
  bool locked_until_reset = false;
  bool write_protected = false;  // WRPERR on an erase of the sector
  std::vector<uint32_t> sector = std::vector<uint32_t>(kConfigSectorSize / 4, kErasedWord);
  int erases = 0, words_programmed = 0, bad_accesses = 0;

  bool unlocked() const { return (cr & kFlashCrLock) == 0; }

  void write_register(uint32_t offset, uint32_t value) {
    if (offset == kFlashKeyr) {
      if (locked_until_reset) return;
      const uint32_t expected = keys_seen == 0 ? kFlashKey1 : kFlashKey2;
      if (value != expected) {
        locked_until_reset = true;  // the manual: a bus error and locked until reset
        ++bad_accesses;
        return;
      }
      if (++keys_seen == 2) cr &= ~kFlashCrLock;
      return;
    }
    if (offset == kFlashSr) {
      sr &= ~(value & kFlashSrErrors);
      return;
    }
    if (offset != kFlashCr) return;
    if (!unlocked()) {
      ++bad_accesses;  // CR is write-protected while locked
      return;
    }
    cr = value;
    if (value & kFlashCrLock) keys_seen = 0;
    if ((value & kFlashCrStrt) && (value & kFlashCrSer)) {
      const uint32_t snb = (value >> 3) & 0xF;
      if ((value & (3u << 8)) != kFlashCrPsizeX32) {
        sr |= kPgserr;
      } else if (write_protected) {
        sr |= kWrperr;
      } else if (snb == kConfigSector) {
        sector.assign(sector.size(), kErasedWord);
        ++erases;
      } else {
        ++bad_accesses;  // the driver must never erase another sector (the image lives there)
      }
      cr &= ~kFlashCrStrt;
    }
  }

  void write_flash(uint32_t address, uint32_t value) {
    if (!unlocked() || !(cr & kFlashCrPg) || (cr & (3u << 8)) != kFlashCrPsizeX32 ||
        address % 4 != 0) {
      sr |= kPgserr;
      return;
    }
    uint32_t& word = sector[(address - kConfigSectorBase) / 4];
    if (word != kErasedWord) {
      sr |= kPgperr;  // programming a word that is not erased
      return;
    }
    word = value;
    ++words_programmed;
  }
};

FlashModel* g_flash = nullptr;

bool in_sector(uint32_t a) {
  return a >= kConfigSectorBase && a < kConfigSectorBase + kConfigSectorSize;
}

}  // namespace flash_model
}  // namespace suitkf::boards::stm32

namespace suitkf::boards::cortex_m::host {
using namespace stm32;

uint32_t read(uint32_t address) {
  FlashModel& m = *g_flash;
  if (address == kFlashInterface + kFlashSr) return m.sr;  // BSY never set: the model is instant
  if (address == kFlashInterface + kFlashCr) return m.cr;
  if (in_sector(address)) return m.sector[(address - kConfigSectorBase) / 4];
  ++m.bad_accesses;
  return 0;
}

void write(uint32_t address, uint32_t value) {
  FlashModel& m = *g_flash;
  if (address >= kFlashInterface && address < kFlashInterface + 0x20) {
    m.write_register(address - kFlashInterface, value);
  } else if (in_sector(address)) {
    m.write_flash(address, value);
  } else {
    ++m.bad_accesses;
  }
}

uint32_t primask() { return 0; }
void set_primask(uint32_t) {}
void wait_for_interrupt() {}

}  // namespace suitkf::boards::cortex_m::host

namespace suitkf::boards::stm32 {
namespace {

struct FlashStoreTest : ::testing::Test {
  FlashModel model;
  FlashSectorStore store;
  void SetUp() override { g_flash = &model; }
  void TearDown() override { g_flash = nullptr; }

  std::vector<uint8_t> load() {
    std::vector<uint8_t> out(firmware::kMaxCalibrationRecordSize);
    size_t n = 99;
    EXPECT_TRUE(store.load(out.data(), out.size(), &n));
    out.resize(n);
    return out;
  }
};

std::vector<uint8_t> bytes(size_t n, uint8_t seed) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(seed + 31 * i);
  return b;
}

TEST_F(FlashStoreTest, AnErasedSectorHoldsNothing) { EXPECT_TRUE(load().empty()); }

TEST_F(FlashStoreTest, ASaveIsReadBackAndLeavesTheInterfaceLocked) {
  const std::vector<uint8_t> record = bytes(937, 5);  // not a multiple of 4
  ASSERT_TRUE(store.save(record.data(), record.size()));
  EXPECT_EQ(load(), record);
  EXPECT_FALSE(model.unlocked());
  EXPECT_EQ(model.erases, 1);
  EXPECT_EQ(model.words_programmed, int((record.size() + 3) / 4) + 1);
  EXPECT_EQ(model.bad_accesses, 0);
  // A second save erases again (programming cannot set bits) and replaces it.
  const std::vector<uint8_t> other = bytes(100, 77);
  ASSERT_TRUE(store.save(other.data(), other.size()));
  EXPECT_EQ(load(), other);
  EXPECT_EQ(model.erases, 2);
  EXPECT_EQ(model.bad_accesses, 0);
}

TEST_F(FlashStoreTest, AFlashErrorFailsTheSaveAndStoresNothing) {
  model.write_protected = true;
  const std::vector<uint8_t> record = bytes(64, 1);
  EXPECT_FALSE(store.save(record.data(), record.size()));
  EXPECT_FALSE(model.unlocked()) << "locked again after the failure";
  model.write_protected = false;
  model.sr = 0;
  EXPECT_TRUE(load().empty());
}

TEST_F(FlashStoreTest, ALengthPastTheSectorIsHandedOnForTheDecoderToRefuse) {
  model.sector[0] = 0x00100000u;  // 1 MiB: corrupt
  const std::vector<uint8_t> got = load();
  EXPECT_EQ(got.size(), firmware::kMaxCalibrationRecordSize);
  firmware::CalibrationRecord r;
  EXPECT_NE(firmware::decode_calibration(protocol::ConstByteSpan(got.data(), got.size()), 0, &r),
            firmware::RecordStatus::kOk);
}

TEST_F(FlashStoreTest, ARecordTooLargeForTheSectorIsRefusedBeforeAnyErase) {
  std::vector<uint8_t> huge(kConfigSectorSize);
  EXPECT_FALSE(store.save(huge.data(), huge.size()));
  EXPECT_EQ(model.erases, 0);
}

}  // namespace
}  // namespace suitkf::boards::stm32
