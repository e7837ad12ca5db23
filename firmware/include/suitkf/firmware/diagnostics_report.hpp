// The loop's counters and timings, turned into a suit-link Diagnostics message every N frames:
// counters since start, the frame rate and the filter time over the last interval.
#pragma once

#include <cstdint>

#include "suitkf/hal/clock.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::firmware {

class DiagnosticsReport {
 public:
  void start(hal::TimeUs now_us) {
    interval_start_us_ = now_us;
    interval_frames_ = 0;
    filter_time_sum_us_ = 0;
    filter_time_max_us_ = 0;
  }
  void add_frame(uint32_t filter_time_us) {
    ++interval_frames_;
    filter_time_sum_us_ += filter_time_us;
    if (filter_time_us > filter_time_max_us_) filter_time_max_us_ = filter_time_us;
  }
  void add_dropped(uint32_t n) { dropped_ += n; }
  void add_stale(uint32_t n) { stale_ += n; }
  void add_link_drop() { ++link_dropped_; }
  uint32_t dropped() const { return dropped_; }
  uint32_t stale() const { return stale_; }
  uint32_t link_dropped() const { return link_dropped_; }

  // The report for the interval since start() or the last report, then a new interval.
  protocol::Diagnostics report(hal::TimeUs now_us, uint32_t bus_lost, uint32_t link_rx_errors) {
    protocol::Diagnostics d;
    d.timestamp_us = now_us;
    const hal::TimeUs elapsed = now_us - interval_start_us_;
    if (elapsed > 0) {
      const uint64_t x100 = (uint64_t{interval_frames_} * 100000000u + elapsed / 2) / elapsed;
      d.frame_rate_hz_x100 = static_cast<uint16_t>(x100 > 0xFFFF ? 0xFFFF : x100);
    }
    d.dropped_samples = dropped_ + bus_lost;
    d.stale_samples = stale_;
    if (interval_frames_ > 0) {
      d.filter_time_mean_us = saturate16(filter_time_sum_us_ / interval_frames_);
    }
    d.filter_time_max_us = saturate16(filter_time_max_us_);
    d.link_frames_dropped = link_dropped_;
    d.link_rx_errors = link_rx_errors;
    start(now_us);
    return d;
  }

 private:
  static uint16_t saturate16(uint64_t v) { return static_cast<uint16_t>(v > 0xFFFF ? 0xFFFF : v); }

  hal::TimeUs interval_start_us_ = 0;
  uint32_t interval_frames_ = 0;
  uint64_t filter_time_sum_us_ = 0;
  uint32_t filter_time_max_us_ = 0;
  uint32_t dropped_ = 0;
  uint32_t stale_ = 0;
  uint32_t link_dropped_ = 0;
};

}  // namespace suitkf::firmware
