// suitkf bench soak: the boards' device loop built for the host (the XbusBusSource, DeviceLoop,
// suit and loop settings of boards/common, in float as on the M4F) run in simulated time, much
// faster than real time, on a 23-segment suit's Xbus stream with seeded random faults; its pose
// frames go through the real link encoder into a LinkSession and a log file, as `suitkf log`
// records them. A second loop runs on the clean stream beside it, so every fault's error is
// measured against what the same firmware makes of the same motion without the fault.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/soak/soak_faults.hpp"

namespace suitkf::soak {

struct SoakOptions {
  double seconds = 3600;  // simulated
  double rate_hz = 240;
  uint64_t seed = 1;
  double mean_gap_s = 20;  // mean time from one fault episode's start to the next
  double quiet_s = 3;      // at least this long without faults after each episode
  double recovered_deg = 1;
  bool constraints = true;  // the boards' joint constraints (off: to compare)
  std::string log_path;     // "": a temporary file, removed afterwards
  bool verify_log = true;
  bool progress = false;  // a line on stderr every simulated 5 minutes
};

struct MemoryUse {
  long rss_kb = -1;  // VmRSS
  long hwm_kb = -1;  // VmHWM
};
MemoryUse memory_use();  // from /proc/self/status

struct KindFigures {
  uint32_t episodes = 0;
  uint32_t recovered = 0;
  double max_excursion_deg = 0;
  double max_recovery_s = 0;
  double sum_recovery_s = 0;
};

struct EpisodeFigures {
  FaultKind kind;
  double start_s, length_s;
  double excursion_deg;  // the largest error during it and until the next one
  double recovery_s;     // from its end until the error stayed below the threshold
  bool recovered;
};

struct SoakReport {
  std::string error;  // empty on success
  double simulated_s = 0, wall_s = 0;
  double rate_hz = 0;
  uint64_t seed = 0;
  bool constraints = true;
  // The device: pose frames produced (sequence numbers), instants skipped, its diagnostics.
  uint64_t frames_sent = 0;
  uint64_t overruns = 0;
  double measured_rate_hz_min = 0, measured_rate_hz_max = 0;  // from the diagnostics
  uint64_t stale_segment_frames = 0;
  uint64_t bus_lost_samples = 0;
  uint64_t uart_overflow_bytes = 0;
  uint32_t garbage_bytes = 0, bad_header = 0, bad_length = 0, bad_checksum = 0, non_finite = 0;
  uint64_t dropout_frames_not_flagged = 0;  // a silent sensor's segment reported fresh
  // The host: what the session received and counted missing, and what the link lost on purpose.
  uint64_t frames_logged = 0;
  uint64_t frames_lost = 0;
  uint64_t frames_lost_on_link = 0;  // pose frames the simulated link dropped or corrupted
  uint64_t bad_frames = 0;
  uint64_t restarts = 0;
  // The log read back.
  bool log_verified = false;
  uint64_t log_bytes = 0, log_poses = 0, log_missed = 0, log_gaps = 0, log_corrupt = 0,
           log_undecodable = 0;
  // Faults.
  uint32_t episodes = 0, recovered = 0;
  double max_excursion_deg = 0;  // over the whole run, any segment, against the clean loop
  std::string max_excursion_kind;
  double max_excursion_at_s = 0;
  double max_recovery_s = 0, mean_recovery_s = 0;
  KindFigures kinds[kFaultKinds];
  std::vector<EpisodeFigures> episode_figures;  // one per episode, in order
  double error_after_1s_max_deg = 0;  // the largest error one second or more after a fault
  MemoryUse memory_start, memory_end;

  // Every frame the device produced is in the log or counted missing, and no more are missing
  // than the link lost: nothing silently lost.
  bool accounted() const;
};

SoakReport run_soak(const SoakOptions& options);
std::string format_soak_text(const SoakReport& r);
std::string format_soak_json(const SoakReport& r);

}  // namespace suitkf::soak
