// The view's JSON API bodies (docs/view.md lists them): a track's skeleton, a range of its
// frames, and the pieces they are built of.
#pragma once

#include <cstddef>
#include <string>

#include "suitkf/json/json_string.hpp"
#include "suitkf/view/track.hpp"

namespace suitkf::view {

// "..." with JSON escapes (control characters as \u00XX; bytes >= 0x80 passed through as UTF-8).
using json::json_string;

// {"label", "source", "summary", "skeleton", "frames", "duration_s", "joints": [{"name", "parent",
// "offset_m": [x, y, z], "ranges": bool}]}
std::string skeleton_json(const Track& track);

// One frame: {"i": index, "seq", "t", "host_us", "root": [x, y, z] (m), "q": [w x y z per joint],
// "st": [status per joint], "v": [[joint, excess_deg], ...]}
void append_frame_json(const TrackFrame& frame, size_t index, std::string* out);

// {"from": from, "total": frame count, "frames": [...]}: frames [from, from + count) clipped to
// the track.
std::string frames_json(const Track& track, size_t from, size_t count);

}  // namespace suitkf::view
