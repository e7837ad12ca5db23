// Feeds a byte stream into a write()/poll() decoder (xbus::Decoder, bno08x_rvc::Decoder) the way
// the firmware's UART loop does: each arriving piece is written as far as room() allows, then
// poll() runs until kNeedMore, until the piece is used up. Checks the buffering contract on the
// way: write() never takes more than it was given or than room() said, and a decoder that took
// nothing always has an event to report (a full buffer never answers kNeedMore, so the loop
// cannot stall).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/sensors/sample.hpp"

namespace suitkf::fuzz {

struct PollEvent {
  sensors::DecodeStatus status;
  sensors::OrientationSample sample;  // meaningful when status is kOk
};

// Calls on_event(const PollEvent&) right after each poll that returned something other than
// kNeedMore, while the decoder still holds that event's state (bno08x_rvc::last_frame()).
template <typename Decoder, typename OnEvent>
void feed_piece(Decoder& d, const uint8_t* p, size_t n, OnEvent&& on_event) {
  // An exactly sized copy, so AddressSanitizer catches a read past the piece.
  const std::vector<uint8_t> piece(p, p + n);
  size_t at = 0;
  do {
    const size_t room = d.room();
    const size_t taken = d.write(piece.data() + at, piece.size() - at);
    FUZZ_CHECK(taken <= piece.size() - at && taken <= room);
    FUZZ_CHECK(d.room() == room - taken);
    at += taken;
    size_t polled = 0;
    for (;;) {
      PollEvent e{sensors::DecodeStatus::kNeedMore, {}};
      e.status = d.poll(&e.sample);
      if (e.status == sensors::DecodeStatus::kNeedMore) break;
      on_event(static_cast<const PollEvent&>(e));
      ++polled;
    }
    FUZZ_CHECK(taken > 0 || polled > 0 || at == piece.size());
  } while (at < piece.size());
}

template <typename Decoder>
std::vector<PollEvent> feed_stream(Decoder& d, const std::vector<uint8_t>& stream,
                                   ChunkSizes& chunks) {
  std::vector<PollEvent> events;
  size_t at = 0;
  while (at < stream.size()) {
    const size_t n = chunks.next(stream.size() - at);
    feed_piece(d, stream.data() + at, n, [&](const PollEvent& e) { events.push_back(e); });
    at += n;
  }
  return events;
}

inline size_t count(const std::vector<PollEvent>& events, sensors::DecodeStatus s) {
  size_t n = 0;
  for (const PollEvent& e : events) n += e.status == s;
  return n;
}

}  // namespace suitkf::fuzz
