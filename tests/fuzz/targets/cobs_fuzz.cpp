// libFuzzer target: COBS (drivers/protocol/include/suitkf/protocol/cobs.hpp).
//
// The input is used twice:
// - as data: it encodes within cobs_max_encoded_size, without a 0x00, into exactly that many
//   bytes and no fewer, and decodes back to itself;
// - as an encoded frame: whatever decodes is shorter than its encoding, decodes the same in place,
//   needs exactly its size of output, and re-encodes to the input (or to the input minus the one
//   non-minimal trailing 0x01 after a 0xFF block that the decoder accepts and the encoder never
//   writes).
// Every buffer is a heap block of exactly the size the call is given, so AddressSanitizer sees
// any write or read past a span.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/protocol/cobs.hpp"

namespace {

using suitkf::protocol::ByteSpan;
using suitkf::protocol::cobs_decode;
using suitkf::protocol::cobs_encode;
using suitkf::protocol::cobs_max_encoded_size;
using suitkf::protocol::CobsResult;
using suitkf::protocol::CobsStatus;
using suitkf::protocol::ConstByteSpan;
using Bytes = std::vector<uint8_t>;

void check_encode(const Bytes& data) {
  const size_t max = cobs_max_encoded_size(data.size());
  Bytes enc(max);
  const CobsResult e =
      cobs_encode(ConstByteSpan(data.data(), data.size()), ByteSpan(enc.data(), max));
  FUZZ_CHECK(e.status == CobsStatus::kOk);
  FUZZ_CHECK(e.size >= 1 && e.size <= max);
  enc.resize(e.size);
  FUZZ_CHECK(std::memchr(enc.data(), 0, enc.size()) == nullptr);
  // One byte less than it needs is refused, not overrun.
  Bytes small(e.size - 1);
  const CobsResult s =
      cobs_encode(ConstByteSpan(data.data(), data.size()), ByteSpan(small.data(), small.size()));
  FUZZ_CHECK(s.status == CobsStatus::kOutputTooSmall && s.size == 0);
  Bytes back(data.size());
  const CobsResult d =
      cobs_decode(ConstByteSpan(enc.data(), enc.size()), ByteSpan(back.data(), back.size()));
  FUZZ_CHECK(d.status == CobsStatus::kOk && d.size == data.size());
  FUZZ_CHECK(back == data);
}

void check_decode(const Bytes& enc) {
  Bytes out(enc.size());
  const CobsResult d =
      cobs_decode(ConstByteSpan(enc.data(), enc.size()), ByteSpan(out.data(), out.size()));
  // In place gives the same answer (FrameDecoder decodes in place).
  Bytes inplace = enc;
  const CobsResult p = cobs_decode(ConstByteSpan(inplace.data(), inplace.size()),
                                   ByteSpan(inplace.data(), inplace.size()));
  FUZZ_CHECK(p.status == d.status && p.size == d.size);
  if (d.status != CobsStatus::kOk) {
    FUZZ_CHECK(d.size == 0);
    return;
  }
  FUZZ_CHECK(d.size < enc.size());  // at least one code byte more than the data
  FUZZ_CHECK(std::memcmp(inplace.data(), out.data(), d.size) == 0);
  out.resize(d.size);
  // Exactly d.size bytes of output suffice, one fewer does not.
  Bytes exact(d.size);
  FUZZ_CHECK(
      cobs_decode(ConstByteSpan(enc.data(), enc.size()), ByteSpan(exact.data(), exact.size()))
          .status == CobsStatus::kOk);
  if (d.size > 0) {
    Bytes fewer(d.size - 1);
    FUZZ_CHECK(
        cobs_decode(ConstByteSpan(enc.data(), enc.size()), ByteSpan(fewer.data(), fewer.size()))
            .status == CobsStatus::kOutputTooSmall);
  }
  Bytes re(cobs_max_encoded_size(out.size()));
  const CobsResult e =
      cobs_encode(ConstByteSpan(out.data(), out.size()), ByteSpan(re.data(), re.size()));
  FUZZ_CHECK(e.status == CobsStatus::kOk);
  re.resize(e.size);
  if (re != enc) {
    // The only other form: the minimal encoding ending in a 0xFF block, then 0x01.
    FUZZ_CHECK(enc.size() == re.size() + 1 && enc.back() == 0x01);
    FUZZ_CHECK(std::memcmp(enc.data(), re.data(), re.size()) == 0);
    FUZZ_CHECK(re.size() >= 255 && re[re.size() - 255] == 0xFF);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Bytes input(data, data + size);
  check_encode(input);
  check_decode(input);
  return 0;
}
