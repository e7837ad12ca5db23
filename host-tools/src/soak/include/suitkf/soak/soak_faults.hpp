// The soak's faults: a seeded schedule of episodes, one at a time, each followed by a quiet
// stretch in which the system must recover before the next one starts.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "suitkf/firmware/suit_config.hpp"

namespace suitkf::soak {

enum class FaultKind : uint8_t {
  kDropSegment,   // one sensor sends nothing
  kDropLimb,      // the sensors of an arm or a leg send nothing
  kDropAll,       // every sensor silent for 100 ms
  kGarbage,       // random bytes between the sensors' messages
  kTruncated,     // sensors' messages cut short
  kOutlierBurst,  // one sensor reports random orientations (valid unit quaternions)
  kNonFinite,     // one sensor reports NaN quaternions
  kTimeJump,      // one sample of one sensor stamped far from its instant
  kLinkLoss,      // pose frames lost or corrupted between the device and the host
};
inline constexpr int kFaultKinds = 9;
const char* fault_name(FaultKind kind);

struct FaultEpisode {
  FaultKind kind = FaultKind::kDropSegment;
  uint32_t first = 0;  // the instants (= pose sequence numbers) [first, end) it covers
  uint32_t end = 0;
  uint32_t segment_mask = 0;  // the segments whose sensors it touches
  int64_t time_jump_us = 0;   // kTimeJump
  uint32_t seed = 0;          // for its random bytes and orientations
};

// Episodes over `frames` instants at rate_hz: the first after 2 s, then one every
// mean_gap_s on average (at least quiet_s of quiet after each), none in the last quiet_s.
std::vector<FaultEpisode> make_fault_schedule(uint64_t seed, uint32_t frames, double rate_hz,
                                              double mean_gap_s, double quiet_s);

// boards::kSuit, from one translation unit: where the device loop is inlined, GCC 12 folds
// kSuit's pointers to the topology's internal-linkage arrays, which it places in kSuit's COMDAT
// group, and the link fails when another library's copy of that group is kept.
const firmware::SuitConfig& soak_suit();

// The sensored segments of the suit, and the limbs (sensored segments of each arm and leg).
uint32_t sensored_segments();
uint32_t limb_segments(int limb);  // limb 0..3: right arm, left arm, right leg, left leg

}  // namespace suitkf::soak
