// libFuzzer target: the suit-link message decoder, decode_frame and decode_cobs_frame
// (drivers/protocol/include/suitkf/protocol/suit_link.hpp).
//
// Input: byte 0 is a mode, the rest a COBS-decoded frame (header | payload | CRC). Mode bit 0
// rewrites the CRC and bit 1 the payload-length field to the right values, so the fuzzer gets
// past the envelope checks to the per-message field checks it could not reach by chance.
// Properties:
// - decode_cobs_frame(COBS(frame)) gives the same status and message as decode_frame(frame);
// - a decoded message re-encodes (encode_message) to exactly the same frame bytes, within
//   wire_frame_size() of its payload: nothing is accepted that the encoder would write otherwise.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "suit_link_samples.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace {

using namespace suitkf::protocol;
using Bytes = std::vector<uint8_t>;

constexpr uint8_t kFixCrc = 0x01;
constexpr uint8_t kFixLength = 0x02;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  Bytes frame(data + 1, data + size);
  if (frame.size() >= kHeaderSize + kCrcSize) {
    const size_t body = frame.size() - kCrcSize;
    if (mode & kFixLength) wire::store_u16_le(&frame[2], static_cast<uint16_t>(body - kHeaderSize));
    if (mode & kFixCrc) wire::store_u32_le(&frame[body], crc32c(ConstByteSpan(frame.data(), body)));
  }
  Message plain;
  const Status s = decode_frame(ConstByteSpan(frame.data(), frame.size()), plain);

  Bytes encoded(cobs_max_encoded_size(frame.size()));
  const CobsResult c = cobs_encode(ConstByteSpan(frame.data(), frame.size()),
                                   ByteSpan(encoded.data(), encoded.size()));
  FUZZ_CHECK(c.status == CobsStatus::kOk);
  Message via_cobs;
  const Status sc = decode_cobs_frame(ConstByteSpan(encoded.data(), c.size), via_cobs);
  FUZZ_CHECK(sc == s);
  if (s != Status::kOk) return 0;
  FUZZ_CHECK(suitkf::test_support::same_message(plain, via_cobs));

  Bytes wire(kMaxWireFrameSize);
  const EncodeResult e = encode_message(plain, ByteSpan(wire.data(), wire.size()));
  FUZZ_CHECK(e.status == Status::kOk);
  FUZZ_CHECK(e.size <= wire_frame_size(frame.size() - kHeaderSize - kCrcSize));
  FUZZ_CHECK(wire[e.size - 1] == kFrameDelimiter);
  Bytes back(kMaxFrameSize);
  const CobsResult d =
      cobs_decode(ConstByteSpan(wire.data(), e.size - 1), ByteSpan(back.data(), back.size()));
  FUZZ_CHECK(d.status == CobsStatus::kOk);
  back.resize(d.size);
  FUZZ_CHECK(back == frame);
  return 0;
}
