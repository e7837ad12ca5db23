// The soak's suit motion: every joint of the suit swings smoothly inside its anatomical range
// (suit23_joints.hpp), about its allowed axes only, by sinusoids of 0.1 to 1 Hz, while the whole
// body turns slowly about the vertical, for as long as the soak runs. The sensors read their
// segment's world orientation and its body-frame rate of turn (from the orientation's own
// derivative), so the stream is consistent and never repeats within an hour.
#pragma once

#include <cstdint>

namespace suitkf::soak {

struct SensorReading {
  float q_wxyz[4];
  float rate_rad_s[3];  // sensor (= segment) frame
};

class SuitMotion {
 public:
  explicit SuitMotion(uint64_t seed);
  // The reading of segment `seg` at time t_s.
  SensorReading read(int seg, double t_s) const;

 private:
  void world(int seg, double t_s, double q[4]) const;

  struct Wave {
    double amplitude[3];  // share of the joint's half range
    double freq_hz[3], phase[3];
  };
  Wave waves_[32];
};

}  // namespace suitkf::soak
