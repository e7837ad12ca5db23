// The stored calibration's codec (firmware/calibration_record.hpp): a round trip, and every way a
// stored record can be wrong (truncated, not one, another version, corrupted, another suit's, a
// bad value) refused with its reason.
#include "suitkf/firmware/calibration_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace suitkf::firmware {
namespace {

CalibrationRecord sample_record(int count) {
  CalibrationRecord r;
  r.topology_hash = 0xC0FFEE01u;
  r.count = static_cast<uint8_t>(count);
  for (int i = 0; i < count; ++i) {
    const float a = 0.1f * float(i);
    r.mounting[i][0] = std::cos(a);
    r.mounting[i][2] = std::sin(a);
    if (i % 3 != 0) r.axes[i][0][0] = 1.0f;
    if (i % 3 == 2) r.axes[i][1][1] = 1.0f;
  }
  return r;
}

std::vector<uint8_t> encoded(const CalibrationRecord& r) {
  std::vector<uint8_t> bytes(kMaxCalibrationRecordSize);
  bytes.resize(encode_calibration(r, protocol::ByteSpan(bytes.data(), bytes.size())));
  return bytes;
}

RecordStatus decode(const std::vector<uint8_t>& bytes, uint32_t hash, CalibrationRecord* out) {
  return decode_calibration(protocol::ConstByteSpan(bytes.data(), bytes.size()), hash, out);
}

// Re-seals a record after an edit, so that only the edit is wrong.
void reseal(std::vector<uint8_t>* bytes) {
  const size_t body = bytes->size() - 4;
  protocol::wire::store_u32_le(bytes->data() + body,
                               protocol::crc32c(protocol::ConstByteSpan(bytes->data(), body)));
}

TEST(CalibrationRecord, RoundTripsEveryValueBitForBit) {
  const CalibrationRecord r = sample_record(23);
  const std::vector<uint8_t> bytes = encoded(r);
  ASSERT_EQ(bytes.size(), calibration_record_size(23));
  CalibrationRecord back;
  ASSERT_EQ(decode(bytes, r.topology_hash, &back), RecordStatus::kOk);
  EXPECT_EQ(back.count, 23);
  for (int i = 0; i < 23; ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(back.mounting[i][k], r.mounting[i][k]);
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(back.axes[i][a][k], r.axes[i][a][k]);
  }
}

TEST(CalibrationRecord, RefusesEveryKindOfBadRecordWithItsReason) {
  const CalibrationRecord r = sample_record(5);
  const std::vector<uint8_t> good = encoded(r);
  CalibrationRecord out;
  out.count = 99;  // untouched on failure
  EXPECT_EQ(decode({}, r.topology_hash, &out), RecordStatus::kEmpty);
  for (size_t n = 1; n < good.size(); ++n) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + long(n));
    const RecordStatus s = decode(cut, r.topology_hash, &out);
    EXPECT_TRUE(s == RecordStatus::kTooShort || s == RecordStatus::kBadCrc) << n;
  }
  EXPECT_EQ(decode(good, r.topology_hash + 1, &out), RecordStatus::kOtherTopology);
  std::vector<uint8_t> bad = good;
  bad[0] ^= 1;
  EXPECT_EQ(decode(bad, r.topology_hash, &out), RecordStatus::kBadMagic);
  bad = good;
  bad[4] = 2;
  EXPECT_EQ(decode(bad, r.topology_hash, &out), RecordStatus::kUnsupportedVersion);
  // Any single bit flipped after the header's version is caught by the CRC.
  for (size_t byte = 6; byte < good.size(); ++byte) {
    bad = good;
    bad[byte] ^= 0x10;
    const RecordStatus s = decode(bad, r.topology_hash, &out);
    EXPECT_NE(s, RecordStatus::kOk) << byte;
  }
  // A sealed record with a NaN or a non-unit mounting.
  CalibrationRecord nan = r;
  nan.mounting[2][1] = std::nanf("");
  EXPECT_EQ(decode(encoded(nan), r.topology_hash, &out), RecordStatus::kBadValue);
  bad = good;
  bad[kCalibrationHeaderSize + 3] ^= 0x40;  // the first mounting's w: its exponent, far from unit
  reseal(&bad);
  EXPECT_EQ(decode(bad, r.topology_hash, &out), RecordStatus::kBadValue);
  // A sealed record whose reserved byte is not 0 (fuzz_calibration_record's find: it decoded and
  // encoded back differently).
  bad = good;
  bad[7] = 0x28;
  reseal(&bad);
  EXPECT_EQ(decode(bad, r.topology_hash, &out), RecordStatus::kBadValue);
  EXPECT_EQ(out.count, 99) << "nothing written on failure";
  EXPECT_STRNE(to_string(RecordStatus::kBadCrc), "?");
}

TEST(CalibrationRecord, DoesNotEncodeIntoTooSmallABuffer) {
  const CalibrationRecord r = sample_record(3);
  std::vector<uint8_t> small(calibration_record_size(3) - 1);
  EXPECT_EQ(encode_calibration(r, protocol::ByteSpan(small.data(), small.size())), 0u);
}

}  // namespace
}  // namespace suitkf::firmware
