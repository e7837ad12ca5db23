// libFuzzer target: the suit-link streaming decoder, FrameDecoder
// (drivers/protocol/include/suitkf/protocol/suit_link.hpp), fed as the host's link reader and
// the controller's command reader feed it: a byte stream in pieces of random size.
//
// Input: byte 0 seeds the piece sizes (fuzz_check.hpp), the rest is the stream. After it the
// harness sends what a transmitter sends when it starts, a lone 0x00, and one valid pose frame.
// Properties:
// - push() returns the number of callbacks it made, never more than the 0x00 bytes it was given,
//   and bytes_received counts every byte;
// - the streaming decoder (in-place COBS, discard mode, pieces) agrees exactly with a reference
//   that splits the whole stream at 0x00 and calls the pure decode_cobs_frame on each piece:
//   the same messages in the same order, the same count of every error status;
// - resynchronisation: the valid frame sent after the garbage is the last message delivered.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "suit_link_samples.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace {

using namespace suitkf::protocol;
using suitkf::test_support::same_message;
using Bytes = std::vector<uint8_t>;

struct Expected {
  std::vector<Message> messages;
  uint32_t errors[kStatusCount] = {};
};

// The reference: every non-empty run between 0x00 bytes is one frame for decode_cobs_frame; a
// run longer than any valid encoding is kFrameTooLong (the streaming decoder reports it as soon as
// the run outgrows its buffer, before the 0x00 arrives).
Expected reference(const Bytes& stream) {
  Expected x;
  size_t start = 0;
  for (size_t i = 0; i <= stream.size(); ++i) {
    const bool end = i == stream.size();
    if (!end && stream[i] != kFrameDelimiter) continue;
    const size_t len = i - start;
    if (len > kMaxEncodedFrameSize) {
      ++x.errors[static_cast<size_t>(Status::kFrameTooLong)];
    } else if (len > 0 && !end) {
      Message m;
      const Status s = decode_cobs_frame(ConstByteSpan(stream.data() + start, len), m);
      if (s == Status::kOk) {
        x.messages.push_back(m);
      } else {
        ++x.errors[static_cast<size_t>(s)];
      }
    }
    start = i + 1;
  }
  return x;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  suitkf::fuzz::ChunkSizes chunks(data[0]);
  Bytes stream(data + 1, data + size);
  const Message resync = suitkf::test_support::pose_message(0xC0FFEE, 17);
  stream.push_back(kFrameDelimiter);
  {
    Bytes wire(kMaxWireFrameSize);
    const EncodeResult e = encode_message(resync, ByteSpan(wire.data(), wire.size()));
    FUZZ_CHECK(e.status == Status::kOk);
    stream.insert(stream.end(), wire.begin(), wire.begin() + e.size);
  }

  FrameDecoder decoder;
  std::vector<Message> got;
  size_t at = 0;
  while (at < stream.size()) {
    const size_t n = chunks.next(stream.size() - at);
    // An exactly sized copy, so AddressSanitizer catches a read past the piece.
    const Bytes piece(stream.begin() + at, stream.begin() + at + n);
    size_t zeros = 0;
    for (uint8_t b : piece) zeros += b == kFrameDelimiter;
    size_t calls = 0;
    const size_t delivered =
        decoder.push(ConstByteSpan(piece.data(), piece.size()), [&](const Message& m) {
          ++calls;
          got.push_back(m);
        });
    FUZZ_CHECK(delivered == calls);
    FUZZ_CHECK(delivered <= zeros);
    at += n;
  }
  const DecoderStats& st = decoder.stats();
  FUZZ_CHECK(st.bytes_received == static_cast<uint32_t>(stream.size()));
  FUZZ_CHECK(st.errors[0] == 0);
  FUZZ_CHECK(st.frames_ok == got.size());

  const Expected x = reference(stream);
  FUZZ_CHECK(got.size() == x.messages.size());
  for (size_t i = 0; i < got.size(); ++i) FUZZ_CHECK(same_message(got[i], x.messages[i]));
  for (size_t s = 0; s < kStatusCount; ++s) FUZZ_CHECK(st.errors[s] == x.errors[s]);

  FUZZ_CHECK(!got.empty() && same_message(got.back(), resync));
  return 0;
}
