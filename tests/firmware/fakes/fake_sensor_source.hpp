// A scripted sensor source: for each sampling instant the test's script says which samples
// arrive (and may act, e.g. queue a host command, while the frame is being collected). When the
// script delivers fewer samples than the suit has sensors, collect() waits on the fake clock
// until the deadline, as a real source would for a late sensor.
#pragma once

#include <functional>
#include <vector>

#include "fakes/fake_clock.hpp"
#include "suitkf/hal/sensor_source.hpp"

namespace suitkf::fakes {

class FakeSensorSource final : public hal::SensorSource {
 public:
  using Script =
      std::function<void(int instant, hal::TimeUs instant_us, std::vector<hal::SensorSample>* out)>;
  FakeSensorSource(FakeClock* clock, size_t sensors, Script script)
      : clock_(clock), sensors_(sensors), script_(std::move(script)) {}

  hal::IoStatus begin_instant(hal::TimeUs now_us) override {
    instant_us_ = now_us;
    ++instants_;
    return hal::IoStatus::kOk;
  }
  hal::IoStatus collect(hal::SensorSample* out, size_t capacity, size_t* count,
                        hal::TimeUs deadline_us) override {
    std::vector<hal::SensorSample> samples;
    script_(instants_ - 1, instant_us_, &samples);
    *count = 0;
    for (const auto& s : samples)
      if (*count < capacity) out[(*count)++] = s;
    clock_->advance(200);  // the bus transfer of the samples that did come
    if (samples.size() < sensors_ && clock_->now_us() < deadline_us) {
      clock_->advance(deadline_us - clock_->now_us());
    }
    return hal::IoStatus::kOk;
  }
  int instants() const { return instants_; }

 private:
  FakeClock* clock_;
  size_t sensors_;
  Script script_;
  hal::TimeUs instant_us_ = 0;
  int instants_ = 0;
};

}  // namespace suitkf::fakes
