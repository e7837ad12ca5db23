// libFuzzer target: the stored calibration's decoder (firmware/calibration_record.hpp), which a
// device runs at boot on whatever its configuration sector or file holds.
// - any input decodes to a status without reading outside it (the input is a heap block of its
//   exact size, so AddressSanitizer sees an overrun);
// - a record it accepts is finite and unit where the format says so, and encodes back to the
//   same bytes (the input minus anything after the record);
// - the same record for another topology is refused.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/firmware/calibration_record.hpp"

namespace {

using namespace suitkf;
using Bytes = std::vector<uint8_t>;

float norm2(const float* v, int n) {
  float s = 0;
  for (int k = 0; k < n; ++k) s += v[k] * v[k];
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Bytes input(data, data + size);
  const protocol::ConstByteSpan in(input.data(), input.size());
  // The hash the record names, so that the rest of the checks run.
  const uint32_t hash = size >= 12 ? protocol::wire::load_u32_le(input.data() + 8) : 0;
  firmware::CalibrationRecord r;
  const firmware::RecordStatus s = firmware::decode_calibration(in, hash, &r);
  if (s != firmware::RecordStatus::kOk) return 0;
  FUZZ_CHECK(r.count <= kMaxSegments);
  for (int i = 0; i < r.count; ++i) {
    FUZZ_CHECK(std::fabs(norm2(r.mounting[i], 4) - 1.0f) <= 3e-3f);
    for (const auto& axis : r.axes[i]) {
      const float n = norm2(axis, 3);
      FUZZ_CHECK(n == 0.0f || std::fabs(n - 1.0f) <= 3e-3f);
    }
  }
  Bytes back(firmware::kMaxCalibrationRecordSize);
  const size_t n = firmware::encode_calibration(r, protocol::ByteSpan(back.data(), back.size()));
  FUZZ_CHECK(n == firmware::calibration_record_size(r.count) && n <= size);
  FUZZ_CHECK(std::memcmp(back.data(), input.data(), n) == 0);
  firmware::CalibrationRecord other;
  FUZZ_CHECK(firmware::decode_calibration(in, hash ^ 1u, &other) ==
             firmware::RecordStatus::kOtherTopology);
  return 0;
}
