// libFuzzer target: the BVH parser and writer, bvh::parse and bvh::write
// (host-tools/include/suitkf/bvh/bvh.hpp).
//
// Input: the text of a BVH file, given to parse() as a string_view over a heap block of exactly
// its size (AddressSanitizer sees a read past the end).
// Properties:
// - a rejection names a line of the text (1 .. the number of lines, 1 for an empty text) and
//   leaves the clip empty;
// - a parsed clip validates (the parser only produces clips the writer accepts), its joints are in
//   depth-first pre-order with first_channel the running channel count and every parent earlier,
//   and values holds frame_count rows of channel_count() values;
// - it writes, and the text parses back to the same clip: names, parents, offsets, channels,
//   end sites, frame count, frame time and every value bit for bit; writing that clip again gives
//   the same text.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "suitkf/bvh/bvh.hpp"

namespace {

using namespace suitkf::bvh;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_vector(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}

bool same_clip(const Clip& a, const Clip& b) {
  if (a.joints.size() != b.joints.size() || a.frame_count != b.frame_count ||
      !same_bits(a.frame_time_s, b.frame_time_s) || a.values.size() != b.values.size()) {
    return false;
  }
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const Joint& x = a.joints[i];
    const Joint& y = b.joints[i];
    if (x.name != y.name || x.parent != y.parent || !same_vector(x.offset, y.offset) ||
        x.channels != y.channels || x.first_channel != y.first_channel ||
        x.end_sites.size() != y.end_sites.size()) {
      return false;
    }
    for (size_t e = 0; e < x.end_sites.size(); ++e) {
      if (!same_vector(x.end_sites[e], y.end_sites[e])) return false;
    }
  }
  for (size_t k = 0; k < a.values.size(); ++k) {
    if (!same_bits(a.values[k], b.values[k])) return false;
  }
  return true;
}

// Lines as the parser counts them: LF, CRLF or a lone CR ends one; a last line without an ending
// counts too.
int line_count(std::string_view s) {
  int n = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\n' || (s[i] == '\r' && (i + 1 == s.size() || s[i + 1] != '\n'))) ++n;
  }
  if (!s.empty() && s.back() != '\n' && s.back() != '\r') ++n;
  return n;
}

void check_layout(const Clip& c) {
  FUZZ_CHECK(!c.joints.empty());
  FUZZ_CHECK(c.joints[0].parent == -1);
  int running = 0;
  for (size_t i = 0; i < c.joints.size(); ++i) {
    const Joint& j = c.joints[i];
    FUZZ_CHECK(i == 0 || (j.parent >= 0 && static_cast<size_t>(j.parent) < i));
    FUZZ_CHECK(j.first_channel == running);
    FUZZ_CHECK(j.channels.size() <= 6);
    running += static_cast<int>(j.channels.size());
  }
  FUZZ_CHECK(running == c.channel_count());
  FUZZ_CHECK(c.frame_count >= 0);
  FUZZ_CHECK(c.values.size() ==
             static_cast<size_t>(c.frame_count) * static_cast<size_t>(c.channel_count()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ParseResult r = parse(std::string_view(text.data(), text.size()));
  if (!r.ok()) {
    const int lines = line_count(text);
    FUZZ_CHECK(r.error.line >= 1 && r.error.line <= (lines < 1 ? 1 : lines));
    FUZZ_CHECK(r.clip.joints.empty() && r.clip.values.empty());
    return 0;
  }
  FUZZ_CHECK(r.error.line == 0);
  FUZZ_CHECK(validate(r.clip).empty());
  check_layout(r.clip);

  const std::string written = write(r.clip);
  FUZZ_CHECK(!written.empty());
  const ParseResult back = parse(written);
  FUZZ_CHECK(back.ok());
  FUZZ_CHECK(same_clip(back.clip, r.clip));
  FUZZ_CHECK(write(back.clip) == written);
  return 0;
}
