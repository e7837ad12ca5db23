// What every fuzz target shares: a property check that turns a violated property into a crash
// libFuzzer reports (with the input saved as an artifact), and the chunking of a byte stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

// A violated property is a finding like a crash: print what failed and abort, so libFuzzer
// stops, prints the stack and writes the input to its artifact file.
#define FUZZ_CHECK(cond)                                                                  \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "property violated: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

namespace suitkf::fuzz {

// Sizes of the pieces a stream arrives in, the way a UART or USB driver hands the firmware
// whatever came in since its last poll: mostly 1..32 bytes, now and then up to 600. Seeded from
// the first input byte so that a finding replays exactly.
class ChunkSizes {
 public:
  explicit ChunkSizes(uint8_t seed) : state_(0x9E3779B9u ^ (static_cast<uint32_t>(seed) << 8)) {}

  size_t next(size_t remaining) {
    // xorshift32 (Marsaglia 2003): deterministic and cheap.
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    const uint32_t r = state_ >> 3;
    const size_t size = 1 + ((state_ & 7u) == 0 ? r % 600u : r % 32u);
    return size < remaining ? size : remaining;
  }

 private:
  uint32_t state_;
};

}  // namespace suitkf::fuzz
