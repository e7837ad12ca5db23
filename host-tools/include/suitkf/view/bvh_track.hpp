// A BVH clip as the view draws it, e.g. the raw (unfiltered) motion next to a filtered log.
// Lengths: a clip whose joints are those of a shipped topology (suit23, cmu31, by name and order)
// takes that topology's scale and joint ranges (the scale is the ratio of the topology's bone
// lengths in metres to the clip's); any other clip is in `metres_per_unit` and has no ranges.
#pragma once

#include <string>

#include "suitkf/view/track.hpp"

namespace suitkf::view {

struct BvhTrackOptions {
  // Length unit of a clip that is not a shipped topology; 0.01 = centimetres, what
  // `suitkf export` writes. <= 0: centimetres.
  double metres_per_unit = 0.01;
};

// False with *error (one line naming the file and line) if the clip cannot be read.
bool track_from_bvh(const std::string& path, const BvhTrackOptions& options, Track* out,
                    std::string* error);

}  // namespace suitkf::view
