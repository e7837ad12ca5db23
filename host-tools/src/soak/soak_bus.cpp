#include "suitkf/soak/soak_bus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/sensors/xbus.hpp"

namespace suitkf::soak {

SensorBus::SensorBus(const SuitMotion* motion, uint32_t period_us, uint32_t sensor_clock_start_us,
                     const std::vector<FaultEpisode>* faults)
    : motion_(motion),
      period_us_(period_us),
      clock_start_us_(sensor_clock_start_us),
      faults_(faults) {}

const SensorBus::Instant& SensorBus::readings(uint32_t j) {
  Instant& c = cache_[j % 4];
  if (c.j != j) {
    c.j = j;
    const double t = static_cast<double>(j) * period_us_ * 1e-6;
    for (int s = 0; s < boards::kSuitSegments; ++s) {
      if (boards::kSuitSensorIds[s] != 0) c.readings[s] = motion_->read(s, t);
    }
  }
  return c;
}

const FaultEpisode* SensorBus::episode_at(uint32_t j) {
  if (faults_ == nullptr) return nullptr;
  while (next_fault_ < faults_->size() && (*faults_)[next_fault_].end <= j) ++next_fault_;
  if (next_fault_ < faults_->size() && (*faults_)[next_fault_].first <= j) {
    return &(*faults_)[next_fault_];
  }
  return nullptr;
}

void SensorBus::append_instant(uint32_t j, bool faulted, std::vector<uint8_t>* out) {
  const Instant& in = readings(j);
  const FaultEpisode* e = faulted ? episode_at(j) : nullptr;
  std::mt19937 rng(e != nullptr ? e->seed + j : 0);
  for (int s = 0; s < boards::kSuitSegments; ++s) {
    const uint8_t bid = boards::kSuitSensorIds[s];
    if (bid == 0) continue;
    sensors::OrientationSample o;
    const SensorReading& r = in.readings[s];
    for (int k = 0; k < 4; ++k) o.q_wxyz[k] = r.q_wxyz[k];
    o.has_rate = true;
    for (int k = 0; k < 3; ++k) o.rate_rad_s[k] = r.rate_rad_s[k];
    o.has_timestamp = true;
    o.timestamp_us = clock_start_us_ + static_cast<uint32_t>(uint64_t{j} * period_us_);
    const bool hit = e != nullptr && (e->segment_mask >> s & 1u) != 0;
    size_t keep = SIZE_MAX;  // bytes of the message that go out
    if (hit) {
      switch (e->kind) {
        case FaultKind::kDropSegment:
        case FaultKind::kDropLimb:
        case FaultKind::kDropAll:
          continue;
        case FaultKind::kGarbage:
          if (rng() % 4 == 0) {  // a burst before a quarter of the messages
            const size_t n = 1 + rng() % 120;
            for (size_t i = 0; i < n; ++i) {
              // Preambles and bus ids among the noise, so that false starts are common.
              const uint32_t x = rng();
              out->push_back(x % 8 == 0 ? 0xFA : x % 8 == 1 ? 0xFF : static_cast<uint8_t>(x >> 8));
            }
          }
          break;
        case FaultKind::kTruncated:
          if (rng() % 3 == 0) keep = 1 + rng() % 40;
          break;
        case FaultKind::kOutlierBurst: {
          std::normal_distribution<float> n(0, 1);
          float q[4], norm = 0;
          for (float& x : q) {
            x = n(rng);
            norm += x * x;
          }
          norm = std::sqrt(norm);
          for (int k = 0; k < 4; ++k) o.q_wxyz[k] = q[k] / norm;
          break;
        }
        case FaultKind::kNonFinite:
          o.q_wxyz[rng() % 4] = std::numeric_limits<float>::quiet_NaN();
          break;
        case FaultKind::kTimeJump:
          o.timestamp_us += static_cast<uint32_t>(e->time_jump_us);
          break;
        case FaultKind::kLinkLoss:
          break;
      }
    }
    uint8_t buf[64];
    const auto enc = sensors::xbus::encode_mtdata2(o, buf, sizeof buf, false, bid);
    if (enc.status != sensors::DecodeStatus::kOk) continue;
    out->insert(out->end(), buf, buf + std::min(keep, enc.size));
  }
}

PacedSensorPort::PacedSensorPort(VirtualClock* clock, SensorBus* bus, bool faulted,
                                 hal::TimeUs first_instant_us, uint32_t period_us, size_t capacity)
    : clock_(clock),
      bus_(bus),
      faulted_(faulted),
      first_us_(first_instant_us),
      period_us_(period_us),
      capacity_(capacity) {}

hal::TimeUs PacedSensorPort::arrival(uint32_t j) const {
  // 300 us after the instant: the sensors' sampling and the bytes' time on the wire.
  return first_us_ + hal::TimeUs{j} * period_us_ + 300;
}

void PacedSensorPort::deliver_until(hal::TimeUs now) {
  while (arrival(next_j_) <= now) {
    scratch_.clear();
    bus_->append_instant(next_j_++, faulted_, &scratch_);
    for (uint8_t b : scratch_) {
      if (rx_.size() >= capacity_) {
        overflowed_ = true;
        ++overflow_bytes_;
        continue;
      }
      rx_.push_back(b);
    }
  }
}

hal::IoResult PacedSensorPort::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  deliver_until(clock_->now_us());
  if (rx_.empty()) {
    const hal::TimeUs until = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000;
    if (arrival(next_j_) > until) {
      clock_->advance_to(until);
      return {hal::IoStatus::kTimeout, 0};
    }
    clock_->advance_to(arrival(next_j_));
    deliver_until(clock_->now_us());
  }
  // At most 32 bytes per read, as a flooded UART's interrupt would hand over.
  size_t n = std::min({capacity, rx_.size(), size_t{32}});
  for (size_t i = 0; i < n; ++i) {
    dst[i] = rx_.front();
    rx_.pop_front();
  }
  const hal::IoStatus st = overflowed_ ? hal::IoStatus::kOverflow : hal::IoStatus::kOk;
  overflowed_ = false;
  return {st, n};
}

}  // namespace suitkf::soak
