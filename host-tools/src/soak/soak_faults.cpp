#include "suitkf/soak/soak_faults.hpp"

#include <cmath>

#include "suitkf/boards/suit_definition.hpp"

namespace suitkf::soak {

const char* fault_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDropSegment:
      return "dropout_segment";
    case FaultKind::kDropLimb:
      return "dropout_limb";
    case FaultKind::kDropAll:
      return "dropout_all_100ms";
    case FaultKind::kGarbage:
      return "garbage_bytes";
    case FaultKind::kTruncated:
      return "truncated_messages";
    case FaultKind::kOutlierBurst:
      return "outlier_burst";
    case FaultKind::kNonFinite:
      return "nan_samples";
    case FaultKind::kTimeJump:
      return "timestamp_jump";
    case FaultKind::kLinkLoss:
      return "link_loss";
  }
  return "?";
}

const firmware::SuitConfig& soak_suit() { return boards::kSuit; }

uint32_t sensored_segments() {
  uint32_t m = 0;
  for (int i = 0; i < boards::kSuitSegments; ++i) {
    if (boards::kSuitSensorIds[i] != 0) m |= 1u << i;
  }
  return m;
}

uint32_t limb_segments(int limb) {
  static const uint32_t kLimbs[4] = {
      (1u << 7) | (1u << 8) | (1u << 9) | (1u << 10),
      (1u << 11) | (1u << 12) | (1u << 13) | (1u << 14),
      (1u << 15) | (1u << 16) | (1u << 17),
      (1u << 19) | (1u << 20) | (1u << 21),
  };
  return kLimbs[limb & 3];
}

std::vector<FaultEpisode> make_fault_schedule(uint64_t seed, uint32_t frames, double rate_hz,
                                              double mean_gap_s, double quiet_s) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> gap(1.0 / std::max(mean_gap_s - quiet_s, 0.1));
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<int> sensored;
  for (int i = 0; i < boards::kSuitSegments; ++i) {
    if (boards::kSuitSensorIds[i] != 0) sensored.push_back(i);
  }
  auto instants = [&](double s) { return static_cast<uint32_t>(std::lround(s * rate_hz)); };
  std::vector<FaultEpisode> out;
  double t = 2.0;
  const double end_s = frames / rate_hz - quiet_s;
  while (true) {
    FaultEpisode e;
    e.kind = static_cast<FaultKind>(rng() % kFaultKinds);
    e.seed = static_cast<uint32_t>(rng());
    const uint32_t one = 1u << sensored[rng() % sensored.size()];
    double length_s = 0;
    switch (e.kind) {
      case FaultKind::kDropSegment:
        e.segment_mask = one;
        length_s = 0.05 + 0.95 * unit(rng);
        break;
      case FaultKind::kDropLimb:
        e.segment_mask = limb_segments(static_cast<int>(rng() % 4));
        length_s = 0.05 + 0.45 * unit(rng);
        break;
      case FaultKind::kDropAll:
        e.segment_mask = sensored_segments();
        length_s = 0.1;
        break;
      case FaultKind::kGarbage:
      case FaultKind::kTruncated:
        e.segment_mask = sensored_segments();  // any message may be hit
        length_s = 0.02 + 0.2 * unit(rng);
        break;
      case FaultKind::kOutlierBurst:
        e.segment_mask = one;
        length_s = 0.2;
        break;
      case FaultKind::kNonFinite:
        e.segment_mask = one;
        length_s = (1 + rng() % 10) / rate_hz;
        break;
      case FaultKind::kTimeJump: {
        e.segment_mask = one;
        length_s = 1 / rate_hz;
        // Seconds ahead or behind, or a fraction of a second ahead (not within half a period).
        const double choices[] = {-30.0, -0.5, -0.05, 0.05, 0.4, 2.0, 600.0};
        e.time_jump_us = static_cast<int64_t>(choices[rng() % 7] * 1e6);
        break;
      }
      case FaultKind::kLinkLoss:
        length_s = (1 + rng() % 24) / rate_hz;
        break;
    }
    e.first = instants(t);
    e.end = e.first + std::max<uint32_t>(1, instants(length_s));
    if (e.end / rate_hz > end_s) break;
    out.push_back(e);
    t = e.end / rate_hz + quiet_s + gap(rng);
  }
  return out;
}

}  // namespace suitkf::soak
