// One simulated suit's sensor bus for as long as a benchmark runs: a CMU clip's motion through
// the simulator's sensor model (simrun: the clip mapped onto the suit's 23 segments, every one of
// its 17 sensors with its own seeded model), at the board's rate, played forwards and backwards
// (so that the motion never jumps) with sample times that keep counting. Frame k is every
// sensor's Xbus message of instant k, the bytes suitkf-linux-board reads on --sensors-tcp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::logbench {

class SuitFeedSource {
 public:
  // false with *error if the clip cannot be used.
  bool load(const std::string& clip_path, double rate_hz, uint64_t seed, std::string* error);
  // Frame k's bytes, appended to *out.
  bool frame(uint64_t k, std::vector<uint8_t>* out, std::string* error) const;
  int clip_frames() const { return static_cast<int>(readings_.frames.size()); }
  int sensors() const { return sensors_; }

 private:
  simrun::SuitReadings readings_;
  double rate_hz_ = 0;
  int sensors_ = 0;
};

}  // namespace suitkf::logbench
