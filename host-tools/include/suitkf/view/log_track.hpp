// A suitkf log (or a live link's poses) as the view draws them: the suit's skeleton from the
// device hello's topology fingerprint (or named), one frame per pose frame received.
#pragma once

#include <cstdint>
#include <string>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/protocol/suit_link.hpp"
#include "suitkf/view/track.hpp"

namespace suitkf::view {

// Names, parents, offsets and (for the shipped suits) joint ranges of a known suit.
Skeleton skeleton_of(const log::KnownTopology& suit);

// One pose frame: world quaternions from Q14 (normalised; identity where the suit sent fewer
// segments or a zero quaternion), root position in metres, statuses and violations.
// time_s is measured from first_timestamp_us on the device clock.
TrackFrame frame_from_pose(const protocol::PoseFrame& pose, uint64_t host_time_us,
                           const Skeleton& skeleton, uint64_t first_timestamp_us);

struct LogTrackOptions {
  uint8_t source = 0;     // which suit of a multi-suit log
  std::string suit_name;  // skeleton when the log has no hello (or to override it); "" = hello
};

// False with *error (one line) when the log cannot be read, holds no pose frames from that suit,
// or its suit is unknown.
bool track_from_log(const std::string& path, const LogTrackOptions& options, Track* out,
                    std::string* error);

}  // namespace suitkf::view
