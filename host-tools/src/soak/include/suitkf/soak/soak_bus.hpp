// The soak's sensor bus: the suit motion as the Xbus MTData2 messages of the suit's sensors (one
// per sensor and instant, tagged with its BID, stamped with SampleTimeFine), clean or with the
// sensor faults of the schedule applied; and a UART that delivers each instant's bytes on the
// loop's virtual clock, as the wire would, into a bounded receive buffer.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/soak/soak_faults.hpp"
#include "suitkf/soak/soak_motion.hpp"

namespace suitkf::soak {

class SensorBus {
 public:
  // Instant j is sampled at j * period_us of sensor time; the sensors' 32-bit microsecond clock
  // starts at sensor_clock_start_us (so that it wraps within a long run).
  SensorBus(const SuitMotion* motion, uint32_t period_us, uint32_t sensor_clock_start_us,
            const std::vector<FaultEpisode>* faults);
  // Appends instant j's bytes. Faulted: with the schedule's sensor faults. j never decreases
  // between calls with the same `faulted`.
  void append_instant(uint32_t j, bool faulted, std::vector<uint8_t>* out);
  // The episode covering instant j, or null.
  const FaultEpisode* episode_at(uint32_t j);

 private:
  struct Instant {
    uint32_t j = UINT32_MAX;
    SensorReading readings[32];
  };
  const Instant& readings(uint32_t j);

  const SuitMotion* motion_;
  uint32_t period_us_;
  uint32_t clock_start_us_;
  const std::vector<FaultEpisode>* faults_;
  size_t next_fault_ = 0;
  Instant cache_[4];
};

class VirtualClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override { return now_; }
  void sleep_until_us(hal::TimeUs t) override {
    if (t > now_) now_ = t;
  }
  void advance_to(hal::TimeUs t) { sleep_until_us(t); }

 private:
  hal::TimeUs now_ = 1000;
};

// The sensor UART: instant j's bytes arrive at first_instant_us + j * period_us + delay, into a
// receive buffer of `capacity` bytes (more is lost and reported once as kOverflow, as a UART's
// overrun flag would). A read waits on the virtual clock for the next bytes, up to its timeout.
class PacedSensorPort final : public hal::BytePort {
 public:
  PacedSensorPort(VirtualClock* clock, SensorBus* bus, bool faulted, hal::TimeUs first_instant_us,
                  uint32_t period_us, size_t capacity);
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  hal::IoResult write(const uint8_t*, size_t size, uint32_t) override {
    return {hal::IoStatus::kOk, size};
  }
  uint64_t overflow_bytes() const { return overflow_bytes_; }

 private:
  hal::TimeUs arrival(uint32_t j) const;
  void deliver_until(hal::TimeUs now);

  VirtualClock* clock_;
  SensorBus* bus_;
  bool faulted_;
  hal::TimeUs first_us_;
  uint32_t period_us_;
  size_t capacity_;
  uint32_t next_j_ = 0;
  std::deque<uint8_t> rx_;
  std::vector<uint8_t> scratch_;
  bool overflowed_ = false;
  uint64_t overflow_bytes_ = 0;
};

}  // namespace suitkf::soak
