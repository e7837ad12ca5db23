// What the soak found in the Xbus bus source (docs/reliability.md), pinned: a late or repeated
// sample no longer ends an instant's collection before the last sensor's real sample is read
// (which kept that sensor one instant behind, and stale, for good), a sample whose rate no gyro
// can measure (a corrupt message that passed the 8-bit checksum) is not used, and one sample
// stamped far ahead no longer stalls every sensor until its time (a gap in the stream still
// waits for its instant).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fakes/fake_byte_port.hpp"
#include "fakes/fake_clock.hpp"
#include "suitkf/firmware/xbus_bus_source.hpp"

namespace suitkf::firmware {
namespace {

using fakes::FakeBytePort;
using fakes::FakeClock;

constexpr Segment kTwo[] = {{"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                            {"child", 0, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}}};
constexpr uint8_t kTwoIds[] = {5, 9};
constexpr SuitConfig kTwoSuit = {kTwo, nullptr, 2, kTwoIds, nullptr, nullptr, 0};

void append(std::vector<uint8_t>* out, uint8_t bid, uint32_t time_us, float rate = 0) {
  sensors::OrientationSample s;
  s.has_timestamp = true;
  s.timestamp_us = time_us;
  s.has_rate = true;
  s.rate_rad_s[1] = rate;
  uint8_t buf[64];
  const auto r = sensors::xbus::encode_mtdata2(s, buf, sizeof buf, false, bid);
  ASSERT_EQ(r.status, sensors::DecodeStatus::kOk);
  out->insert(out->end(), buf, buf + r.size);
}

struct Collected {
  size_t count = 0;
  int per_segment[2] = {0, 0};
  hal::TimeUs time[2] = {0, 0};
};

Collected collect_at(XbusBusSource* src, FakeClock* clock, hal::TimeUs instant) {
  clock->sleep_until_us(instant);
  src->begin_instant(instant);
  hal::SensorSample out[8];
  Collected c;
  src->collect(out, 8, &c.count, instant + 7000);
  for (size_t i = 0; i < c.count; ++i) {
    ++c.per_segment[out[i].segment];
    c.time[out[i].segment] = out[i].timestamp_us;
  }
  return c;
}

TEST(XbusSourceFaults, ALateSampleDoesNotEndTheInstantBeforeEverySensorAnswered) {
  // Instant 0: both sensors. Instant 1: sensor 9's sample of instant 0 again (a delayed copy),
  // then both sensors' samples of instant 1. Instant 2: both.
  std::vector<uint8_t> bytes;
  append(&bytes, 5, 0);
  append(&bytes, 9, 0);
  append(&bytes, 9, 0);
  append(&bytes, 5, 10000);
  append(&bytes, 9, 10000);
  append(&bytes, 5, 20000);
  append(&bytes, 9, 20000);
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 64);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  const hal::TimeUs t0 = clock.now_us();
  EXPECT_EQ(collect_at(&src, &clock, t0).count, 2u);
  const Collected one = collect_at(&src, &clock, t0 + 10000);
  // The late copy is handed over (alignment drops it) and both real samples follow it.
  EXPECT_EQ(one.count, 3u);
  EXPECT_EQ(one.time[0], t0 + 10000);
  EXPECT_EQ(one.time[1], t0 + 10000);
  const Collected two = collect_at(&src, &clock, t0 + 20000);
  EXPECT_EQ(two.count, 2u);
  EXPECT_EQ(two.time[1], t0 + 20000);  // not a sample behind
}

TEST(XbusSourceFaults, ASecondSampleOfOneSensorDoesNotCountAsTheOtherOnesAnswer) {
  std::vector<uint8_t> bytes;
  append(&bytes, 9, 0);
  append(&bytes, 9, 0);  // a duplicate
  append(&bytes, 5, 0);
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 64);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  const Collected c = collect_at(&src, &clock, clock.now_us());
  EXPECT_EQ(c.per_segment[0], 1);  // sensor 5 was read in this instant
  EXPECT_EQ(c.per_segment[1], 2);
}

TEST(XbusSourceFaults, ARateNoGyroMeasuresMarksTheSampleCorrupt) {
  std::vector<uint8_t> bytes;
  append(&bytes, 5, 0, 30.0f);  // 1700 deg/s: a hard swing, kept
  append(&bytes, 9, 0, -6.6e35f);
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 64);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  const Collected c = collect_at(&src, &clock, clock.now_us());
  EXPECT_EQ(c.per_segment[0], 1);
  EXPECT_EQ(c.per_segment[1], 0);
  EXPECT_EQ(src.lost_samples(), 1u);
}

TEST(XbusSourceFaults, OneSampleStampedFarAheadDoesNotStallTheOtherSensors) {
  // At instant 1 sensor 9's sample is stamped 0.4 s ahead (a glitch); held as the next instant's
  // it would have kept every sensor waiting for 40 instants.
  std::vector<uint8_t> bytes;
  for (uint32_t k = 0; k < 5; ++k) {
    append(&bytes, 9, k == 1 ? 400000 + k * 10000 : k * 10000);
    append(&bytes, 5, k * 10000);
  }
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 64);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  const hal::TimeUs t0 = clock.now_us();
  EXPECT_EQ(collect_at(&src, &clock, t0).count, 2u);
  const Collected one = collect_at(&src, &clock, t0 + 10000);
  EXPECT_EQ(one.per_segment[0], 1);  // sensor 5 in its instant
  EXPECT_EQ(one.per_segment[1], 0);  // the glitch: not used
  EXPECT_EQ(src.lost_samples(), 1u);
  for (int k = 2; k < 5; ++k) {
    const Collected c = collect_at(&src, &clock, t0 + 10000 * k);
    EXPECT_EQ(c.per_segment[0], 1) << "instant " << k;
    EXPECT_EQ(c.per_segment[1], 1) << "instant " << k;
    EXPECT_EQ(c.time[1], t0 + 10000 * k);
  }
}

TEST(XbusSourceFaults, AGapInTheStreamIsStillHeldUntilItsInstant) {
  // Both sensors at instant 0, nothing for instants 1..4, both again at 5.
  std::vector<uint8_t> bytes;
  append(&bytes, 5, 0);
  append(&bytes, 9, 0);
  append(&bytes, 5, 50000);
  append(&bytes, 9, 50000);
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 64);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  const hal::TimeUs t0 = clock.now_us();
  EXPECT_EQ(collect_at(&src, &clock, t0).count, 2u);
  for (int k = 1; k < 5; ++k) EXPECT_EQ(collect_at(&src, &clock, t0 + 10000 * k).count, 0u) << k;
  const Collected five = collect_at(&src, &clock, t0 + 50000);
  EXPECT_EQ(five.count, 2u);
  EXPECT_EQ(five.time[0], t0 + 50000);
  EXPECT_EQ(five.time[1], t0 + 50000);
  EXPECT_EQ(src.lost_samples(), 0u);
}

}  // namespace
}  // namespace suitkf::firmware
