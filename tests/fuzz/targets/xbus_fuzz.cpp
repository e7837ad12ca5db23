// libFuzzer target: the Xsens Xbus MTData2 streaming decoder, xbus::Decoder
// (drivers/sensors/include/suitkf/sensors/xbus.hpp), fed as a UART loop feeds it
// (stream_feed.hpp).
//
// Input: byte 0 seeds the piece sizes, the rest is the stream. After it the harness sends one
// valid MTData2 message and enough zeros to complete any frame the garbage announced.
// Properties:
// - every event has its counter: samples, bad header, bad length, bad checksum, unsupported,
//   missing field, not unit and non-finite each equal the number of polls that returned them;
//   garbage_bytes never exceeds the bytes written;
// - a sample has a finite quaternion within the 1 % unit tolerance and a finite rate, and
//   re-encodes (encode_mtdata2) to a message that decodes to the same bits (the timestamp to its
//   100 us tick: the encoder writes ticks = timestamp / 100);
// - resynchronisation: the appended message is decoded, unless a checksum-valid frame that starts
//   in the garbage runs into it (an 8-bit checksum cannot tell such a frame from a real one; the
//   harness looks for one before it excuses the loss).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "stream_feed.hpp"
#include "suitkf/sensors/xbus.hpp"

namespace {

using namespace suitkf::sensors;
using suitkf::fuzz::count;
using suitkf::fuzz::PollEvent;
using Bytes = std::vector<uint8_t>;

constexpr size_t kCapacity = 512;
using Decoder = xbus::Decoder<kCapacity>;

bool same_bits(const float* a, const float* b, int n) {
  return std::memcmp(a, b, sizeof(float) * n) == 0;
}

OrientationSample resync_sample() {
  OrientationSample s;
  const float q[4] = {0.5f, -0.5f, 0.5f, 0.5f};
  std::memcpy(s.q_wxyz, q, sizeof q);
  s.has_rate = true;
  s.rate_rad_s[0] = 0.25f;
  s.rate_rad_s[1] = -1.5f;
  s.rate_rad_s[2] = 3.0f;
  s.has_timestamp = true;
  s.timestamp_us = 123456700;
  return s;
}

bool same_sample(const OrientationSample& a, const OrientationSample& b) {
  return same_bits(a.q_wxyz, b.q_wxyz, 4) && a.has_rate == b.has_rate &&
         (!a.has_rate || same_bits(a.rate_rad_s, b.rate_rad_s, 3)) &&
         a.has_timestamp == b.has_timestamp &&
         (!a.has_timestamp || a.timestamp_us == b.timestamp_us);
}

void check_sample(const OrientationSample& s) {
  FUZZ_CHECK(detail::check_quaternion(s.q_wxyz) == DecodeStatus::kOk);
  if (s.has_rate) {
    for (float r : s.rate_rad_s) FUZZ_CHECK(detail::is_finite(r));
  }
  uint8_t wire[64];
  const xbus::EncodeResult e = xbus::encode_mtdata2(s, wire, sizeof wire);
  FUZZ_CHECK(e.status == DecodeStatus::kOk);
  Decoder d;
  FUZZ_CHECK(d.write(wire, e.size) == e.size);
  OrientationSample back;
  FUZZ_CHECK(d.poll(&back) == DecodeStatus::kOk);
  OrientationSample expected = s;
  expected.timestamp_us -= s.timestamp_us % xbus::kSampleTimeFineUs;
  FUZZ_CHECK(same_sample(back, expected));
}

// True if a frame that starts before `start` passes the checksum, fits the decoder and runs past
// `start`: the decoder may take it whole and the frame at `start` with it.
bool checksum_valid_frame_overlaps(const Bytes& s, size_t start) {
  for (size_t p = 0; p < start; ++p) {
    if (s[p] != xbus::kPreamble || p + 3 >= s.size() || s[p + 1] != xbus::kBusIdMaster) continue;
    size_t header = 4;
    size_t len = s[p + 3];
    if (s[p + 3] == xbus::kExtendedLength) {
      if (p + 5 >= s.size()) continue;
      header = 6;
      len = detail::load_be16(&s[p + 4]);
    }
    const size_t total = header + len + 1;
    if (total > kCapacity || p + total <= start || p + total > s.size()) continue;
    uint8_t sum = 0;
    for (size_t k = p + 1; k < p + total; ++k) sum = static_cast<uint8_t>(sum + s[k]);
    if (sum == 0) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  suitkf::fuzz::ChunkSizes chunks(data[0]);
  Bytes stream(data + 1, data + size);
  const size_t start = stream.size();
  uint8_t wire[64];
  const OrientationSample known = resync_sample();
  const xbus::EncodeResult e = xbus::encode_mtdata2(known, wire, sizeof wire);
  FUZZ_CHECK(e.status == DecodeStatus::kOk);
  stream.insert(stream.end(), wire, wire + e.size);
  stream.insert(stream.end(), kCapacity, 0x00);

  Decoder d;
  const Bytes garbage(stream.begin(), stream.begin() + start);
  const Bytes tail(stream.begin() + start, stream.end());
  const std::vector<PollEvent> before = suitkf::fuzz::feed_stream(d, garbage, chunks);
  const std::vector<PollEvent> after = suitkf::fuzz::feed_stream(d, tail, chunks);
  std::vector<PollEvent> all = before;
  all.insert(all.end(), after.begin(), after.end());

  for (const PollEvent& ev : all) {
    if (ev.status == DecodeStatus::kOk) check_sample(ev.sample);
  }
  const xbus::Counters& c = d.counters();
  FUZZ_CHECK(c.samples == count(all, DecodeStatus::kOk));
  FUZZ_CHECK(c.bad_header == count(all, DecodeStatus::kBadHeader));
  FUZZ_CHECK(c.bad_length == count(all, DecodeStatus::kBadLength));
  FUZZ_CHECK(c.bad_checksum == count(all, DecodeStatus::kBadChecksum));
  FUZZ_CHECK(c.unsupported == count(all, DecodeStatus::kUnsupported));
  FUZZ_CHECK(c.missing_field == count(all, DecodeStatus::kMissingField));
  FUZZ_CHECK(c.not_unit == count(all, DecodeStatus::kNotUnit));
  FUZZ_CHECK(c.non_finite == count(all, DecodeStatus::kNonFinite));
  FUZZ_CHECK(c.garbage_bytes <= stream.size());

  bool found = false;
  for (const PollEvent& ev : after)
    found = found || (ev.status == DecodeStatus::kOk && same_sample(ev.sample, known));
  FUZZ_CHECK(found || checksum_valid_frame_overlaps(stream, start));
  return 0;
}
