// The angle between two segments' world orientations as a pose frame carries them (Q14), for host
// code that compares frames (tests, the soak). Q14 quaternions are unit only to a step, so both
// are normalised: equal ones would otherwise read as a degree apart. Not for the firmware (double,
// acos).
#pragma once

#include <algorithm>
#include <cmath>

#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::protocol {

inline double segment_angle_deg(const SegmentPose& a, const SegmentPose& b) {
  double d = 0, na = 0, nb = 0;
  for (int k = 0; k < 4; ++k) {
    const double x = from_q14(a.q_world_segment_q14[k]);
    const double y = from_q14(b.q_world_segment_q14[k]);
    d += x * y;
    na += x * x;
    nb += y * y;
  }
  return 2.0 * std::acos(std::min(1.0, std::fabs(d) / std::sqrt(na * nb))) * 180.0 / M_PI;
}

}  // namespace suitkf::protocol
