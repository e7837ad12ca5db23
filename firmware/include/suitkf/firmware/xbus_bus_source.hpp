// A SensorSource over one UART that carries Xbus MTData2 messages from several sensors, told
// apart by their bus identifier (BID 1..N, sensors::xbus::BusIdRange). The sensors are sampled
// together by the bus master and stamp each sample with its SampleTimeFine (10 kHz ticks); this
// source maps that time onto the board Clock: the first sample after the first instant defines the
// offset, so the samples of the n-th sensor instant carry exactly the loop's n-th instant time when
// both run at the same rate. A sample stamped half a period or more after the current instant
// belongs to the next one: it is held back and collection ends, so a source that is ahead never
// smears two instants into one frame. One stamped further ahead waits aside until the next sample
// says whether the stream skipped ahead (it is held) or it was a glitch (it is dropped).
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/firmware/board_control.hpp"
#include "suitkf/firmware/suit_config.hpp"
#include "suitkf/hal/byte_port.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/sensor_source.hpp"
#include "suitkf/sensors/xbus.hpp"

namespace suitkf::firmware {

inline constexpr int kMaxBusIds = 64;  // BIDs 1..63 name sensors
// Bytes buffered from the sensor UART: an MTData2 of quaternion, rate and time is 46 bytes.
inline constexpr size_t kXbusBusCapacity = 128;

class XbusBusSource final : public hal::SensorSource, public SampleLossCounter {
 public:
  // The suit's sensor_ids say which BID each segment's sensor has; rate_hz is the sensors'
  // sampling rate (the loop's).
  XbusBusSource(hal::BytePort* port, const hal::Clock* clock, const SuitConfig& suit, float rate_hz)
      : port_(port), clock_(clock), half_period_us_(static_cast<hal::TimeUs>(5e5f / rate_hz)) {
    for (int i = 0; i < kMaxBusIds; ++i) segment_for_bid_[i] = kUnmapped;
    for (int i = 0; i < suit.count && suit.sensor_ids != nullptr; ++i) {
      const uint8_t bid = suit.sensor_ids[i];
      if (bid == kNoSensorId || bid >= kMaxBusIds) continue;
      segment_for_bid_[bid] = static_cast<uint8_t>(i);
      ++sensor_count_;
    }
  }

  hal::IoStatus begin_instant(hal::TimeUs now_us) override {
    instant_us_ = now_us;
    return hal::IoStatus::kOk;
  }

  hal::IoStatus collect(hal::SensorSample* out, size_t capacity, size_t* count,
                        hal::TimeUs deadline_us) override {
    *count = 0;
    size_t fresh = 0;
    answered_ = 0;
    while (held_count_ > 0) {
      if (held_[0].timestamp_us >= instant_us_ + half_period_us_) return hal::IoStatus::kOk;
      if (*count < capacity) out[(*count)++] = held_[0];
      count_answer(held_[0], &fresh);
      held_[0] = held_[1];
      --held_count_;
    }
    if (has_pending_ && pending_.timestamp_us < instant_us_ + half_period_us_) {
      has_pending_ = false;  // its instant came: it was no glitch, the bus had moved on
      if (*count < capacity) out[(*count)++] = pending_;
      count_answer(pending_, &fresh);
    }
    for (;;) {
      if (!drain_decoder(out, capacity, count, &fresh)) return hal::IoStatus::kOk;  // next instant
      if (fresh >= sensor_count_ || *count >= capacity) return hal::IoStatus::kOk;
      const hal::TimeUs now = clock_->now_us();
      if (now >= deadline_us) return hal::IoStatus::kOk;
      // Waits at most 1 ms (the BytePort's granularity) so that the deadline is kept to within it;
      // the loop's collection window ends well before the next instant.
      uint8_t chunk[kReadChunk];
      const size_t room = decoder_.room() < kReadChunk ? decoder_.room() : kReadChunk;
      const hal::IoResult r = port_->read(chunk, room, 1);
      if (r.bytes > 0) {
        decoder_.write(chunk, r.bytes);
        bytes_ += r.bytes;
      }
      if (r.status == hal::IoStatus::kOverflow) ++overflows_;
    }
  }

  uint32_t lost_samples() const override {
    const sensors::xbus::Counters& c = decoder_.counters();
    return c.bad_header + c.bad_length + c.bad_checksum + c.unsupported + c.missing_field +
           c.not_unit + c.non_finite + unusable_ + overflows_;
  }
  const sensors::xbus::Counters& bus_counters() const { return decoder_.counters(); }
  uint32_t bytes_received() const { return bytes_; }

 private:
  static constexpr uint8_t kUnmapped = 0xFF;
  static constexpr size_t kReadChunk = 32;
  // A sample stamped further ahead of the loop than this is not of the next instant but corrupt
  // (or the sensor clock jumped); holding it would stall the source.
  static constexpr hal::TimeUs kMaxLeadUs = 1000000;
  // No body-worn gyro measures more than 2000 deg/s (MEMS full scales top out there). A rate
  // beyond it is a corrupt message that passed the 8-bit checksum (a truncated message joined to
  // the next one's bytes, bus noise), whose quaternion cannot be trusted either; fused, such a
  // rate threw the filter tens of degrees off (docs/reliability.md, the soak).
  static constexpr float kMaxRateRadS = 34.9f;

  // Moves decoded samples of this instant to `out`; false when one of the next instant turned up
  // (it is held back).
  bool drain_decoder(hal::SensorSample* out, size_t capacity, size_t* count, size_t* fresh) {
    while (*count < capacity) {
      sensors::OrientationSample s;
      const sensors::DecodeStatus st = decoder_.poll(&s);
      if (st == sensors::DecodeStatus::kNeedMore) return true;
      if (st != sensors::DecodeStatus::kOk) continue;
      const uint8_t bid = s.sensor_id;
      if (bid >= kMaxBusIds || segment_for_bid_[bid] == kUnmapped || !plausible_rate(s)) {
        ++unusable_;
        continue;
      }
      hal::SensorSample h;
      h.segment = segment_for_bid_[bid];
      h.sensor_id = bid;
      h.status = hal::SampleStatus::kFresh;
      h.timestamp_us = to_clock(s);
      for (int k = 0; k < 4; ++k) h.q_wxyz[k] = s.q_wxyz[k];
      h.has_rate = s.has_rate;
      for (int k = 0; k < 3; ++k) h.rate_rad_s[k] = s.rate_rad_s[k];
      if (h.timestamp_us >= instant_us_ + kMaxLeadUs) {  // a corrupt time: never hold it
        ++unusable_;
        continue;
      }
      if (h.timestamp_us >= instant_us_ + half_period_us_) {
        // Ahead of this instant. The next instant's: held, collection ends. Further ahead it is
        // either the first sample after a gap in the stream (every sensor silent) or one sample
        // stamped wrong (a glitch); held, it would stall every sensor until its time, so it waits
        // aside (pending) while reading goes on, and the next sample tells which it was.
        const bool far = h.timestamp_us >= instant_us_ + 3 * half_period_us_;
        if (far && !has_pending_) {
          pending_ = h;
          has_pending_ = true;
          continue;
        }
        if (has_pending_) {
          if (h.timestamp_us + half_period_us_ <= pending_.timestamp_us) {
            ++unusable_;  // the bus's next sample comes before it: the pending one was a glitch
          } else {
            held_[held_count_++] = pending_;  // the bus did move on: both are of that instant
          }
          has_pending_ = false;
        }
        held_[held_count_++] = h;
        return false;
      }
      if (has_pending_ && h.timestamp_us + half_period_us_ >= instant_us_) {
        ++unusable_;  // a sample of this instant after it: the pending one was a glitch
        has_pending_ = false;
      }
      out[(*count)++] = h;
      count_answer(h, fresh);
    }
    return true;
  }

  // Collection ends once every sensor has answered for this instant, each counting once and only
  // with a sample of this instant: a second or a late sample of one sensor ending collection
  // before another sensor's was read would keep that sensor one instant behind, and stale (found
  // by the soak, docs/reliability.md).
  void count_answer(const hal::SensorSample& h, size_t* fresh) {
    if (h.timestamp_us + half_period_us_ < instant_us_) return;  // late: of an earlier instant
    const uint64_t bit = uint64_t{1} << (h.segment & 63);
    if ((answered_ & bit) != 0) return;
    answered_ |= bit;
    ++*fresh;
  }

  static bool plausible_rate(const sensors::OrientationSample& s) {
    if (!s.has_rate) return true;
    for (int k = 0; k < 3; ++k) {
      if (!(s.rate_rad_s[k] <= kMaxRateRadS && s.rate_rad_s[k] >= -kMaxRateRadS)) return false;
    }
    return true;
  }

  // Sensor time (32-bit microseconds, wraps every 71.6 min) unwrapped and mapped onto the Clock.
  hal::TimeUs to_clock(const sensors::OrientationSample& s) {
    if (!s.has_timestamp) return instant_us_;  // no time: take it as this instant's
    if (!synced_) {
      synced_ = true;
      last_sensor_us_ = s.timestamp_us;
      sensor_us_ = 0;
      offset_us_ = instant_us_;
    }
    sensor_us_ += static_cast<int32_t>(s.timestamp_us - last_sensor_us_);
    last_sensor_us_ = s.timestamp_us;
    return offset_us_ + static_cast<hal::TimeUs>(sensor_us_);
  }

  hal::BytePort* port_;
  const hal::Clock* clock_;
  hal::TimeUs half_period_us_;
  sensors::xbus::Decoder<kXbusBusCapacity> decoder_{sensors::xbus::BusIdRange{1, kMaxBusIds - 1}};
  uint8_t segment_for_bid_[kMaxBusIds];
  size_t sensor_count_ = 0;
  hal::TimeUs instant_us_ = 0;
  hal::SensorSample held_[2];  // ahead of the instant, in arrival order; collection waits
  size_t held_count_ = 0;
  hal::SensorSample pending_;  // far ahead, waiting to be told a gap from a glitch
  bool has_pending_ = false;
  uint64_t answered_ = 0;  // segments that have answered for this instant
  bool synced_ = false;
  uint32_t last_sensor_us_ = 0;
  int64_t sensor_us_ = 0;  // sensor time since the first sample
  hal::TimeUs offset_us_ = 0;
  uint32_t unusable_ = 0;
  uint32_t overflows_ = 0;
  uint32_t bytes_ = 0;
};

}  // namespace suitkf::firmware
