// libFuzzer target: the BNO08x UART-RVC streaming decoder, bno08x_rvc::Decoder
// (drivers/sensors/include/suitkf/sensors/bno08x_rvc.hpp), fed as a UART loop feeds it
// (stream_feed.hpp).
//
// Input: byte 0 seeds the piece sizes, the rest is the stream; after it the harness sends one
// valid frame (index 0xAA: a header value inside the frame).
// Properties:
// - frames, bad checksum and out of range each equal the number of polls that returned them;
//   garbage_bytes never exceeds the bytes written;
// - a sample is a unit quaternion (float rounding of the half-angle products: 1e-5) whose counter
//   is the frame index, and the frame's fields are within the documented ranges and re-encode
//   (encode_frame) to a frame that decodes to the same fields and the same quaternion bits;
// - resynchronisation: the appended frame is decoded, unless a frame that starts in the garbage
//   (0xAA 0xAA) passes the checksum and runs into it, which no receiver could tell from a real one.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "stream_feed.hpp"
#include "suitkf/sensors/bno08x_rvc.hpp"

namespace {

using namespace suitkf::sensors;
using bno08x_rvc::Frame;
using suitkf::fuzz::count;
using suitkf::fuzz::PollEvent;
using Bytes = std::vector<uint8_t>;

constexpr double kUnitBound = 1e-5;

bool same_frame(const Frame& a, const Frame& b) {
  return a.index == b.index && a.yaw_cdeg == b.yaw_cdeg && a.pitch_cdeg == b.pitch_cdeg &&
         a.roll_cdeg == b.roll_cdeg && std::memcmp(a.accel_mg, b.accel_mg, sizeof a.accel_mg) == 0;
}

void check_sample(const OrientationSample& s, const Frame& f) {
  double n2 = 0;
  for (float c : s.q_wxyz) n2 += static_cast<double>(c) * c;
  FUZZ_CHECK(std::fabs(std::sqrt(n2) - 1.0) <= kUnitBound);
  FUZZ_CHECK(s.counter == f.index);
  FUZZ_CHECK(f.yaw_cdeg >= -bno08x_rvc::kMaxYawCdeg && f.yaw_cdeg <= bno08x_rvc::kMaxYawCdeg);
  FUZZ_CHECK(f.pitch_cdeg >= -bno08x_rvc::kMaxPitchCdeg &&
             f.pitch_cdeg <= bno08x_rvc::kMaxPitchCdeg);
  FUZZ_CHECK(f.roll_cdeg >= -bno08x_rvc::kMaxRollCdeg && f.roll_cdeg <= bno08x_rvc::kMaxRollCdeg);
  uint8_t wire[bno08x_rvc::kFrameSize];
  FUZZ_CHECK(bno08x_rvc::encode_frame(f, wire, sizeof wire) == DecodeStatus::kOk);
  Frame back;
  OrientationSample again;
  FUZZ_CHECK(bno08x_rvc::decode_frame(wire, &back, &again) == DecodeStatus::kOk);
  FUZZ_CHECK(same_frame(back, f));
  FUZZ_CHECK(std::memcmp(again.q_wxyz, s.q_wxyz, sizeof s.q_wxyz) == 0);
}

// True if a frame that starts before `start` (0xAA 0xAA) passes the checksum and runs past it.
bool checksum_valid_frame_overlaps(const Bytes& s, size_t start) {
  for (size_t p = 0; p < start; ++p) {
    const size_t end = p + bno08x_rvc::kFrameSize;
    if (end <= start || end > s.size()) continue;
    if (s[p] != bno08x_rvc::kHeader || s[p + 1] != bno08x_rvc::kHeader) continue;
    uint8_t sum = 0;
    for (size_t k = p + 2; k < p + 18; ++k) sum = static_cast<uint8_t>(sum + s[k]);
    if (sum == s[p + 18]) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  suitkf::fuzz::ChunkSizes chunks(data[0]);
  const Bytes garbage(data + 1, data + size);
  Frame known;
  known.index = 0xAA;
  known.yaw_cdeg = -17999;
  known.pitch_cdeg = 4500;
  known.roll_cdeg = 2085;
  known.accel_mg[2] = 981;
  Bytes tail(bno08x_rvc::kFrameSize);
  FUZZ_CHECK(bno08x_rvc::encode_frame(known, tail.data(), tail.size()) == DecodeStatus::kOk);

  bno08x_rvc::Decoder d;
  std::vector<PollEvent> all;
  bool found = false;
  const Bytes* const parts[] = {&garbage, &tail};
  for (const Bytes* part : parts) {
    size_t at = 0;
    while (at < part->size()) {
      const size_t n = chunks.next(part->size() - at);
      suitkf::fuzz::feed_piece(d, part->data() + at, n, [&](const PollEvent& e) {
        all.push_back(e);
        if (e.status != DecodeStatus::kOk) return;
        check_sample(e.sample, d.last_frame());
        found = found || (part == &tail && same_frame(d.last_frame(), known));
      });
      at += n;
    }
  }
  const bno08x_rvc::Counters& c = d.counters();
  FUZZ_CHECK(c.frames == count(all, DecodeStatus::kOk));
  FUZZ_CHECK(c.bad_checksum == count(all, DecodeStatus::kBadChecksum));
  FUZZ_CHECK(c.out_of_range == count(all, DecodeStatus::kOutOfRange));
  FUZZ_CHECK(c.garbage_bytes <= garbage.size() + tail.size());
  Bytes stream = garbage;
  stream.insert(stream.end(), tail.begin(), tail.end());
  FUZZ_CHECK(found || checksum_valid_frame_overlaps(stream, garbage.size()));
  return 0;
}
