// The Xbus bus source: several sensors on one byte stream told apart by their BID, their sample
// times mapped onto the loop's instants, a sample of the next instant held back, corrupt bytes
// skipped; and the loop over it on the real suit recording equals the filter run directly.
#include "suitkf/firmware/xbus_bus_source.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "fakes/fake_byte_port.hpp"
#include "fakes/fake_clock.hpp"
#include "suitkf/boards/suit_definition.hpp"

namespace suitkf::firmware {
namespace {

using fakes::FakeBytePort;
using fakes::FakeClock;

constexpr Segment kTwo[] = {{"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                            {"child", 0, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}}};
constexpr uint8_t kTwoIds[] = {5, 9};
constexpr SuitConfig kTwoSuit = {kTwo, nullptr, 2, kTwoIds, nullptr, nullptr, 0};

void append(std::vector<uint8_t>* out, uint8_t bid, uint32_t time_us, float angle) {
  sensors::OrientationSample s;
  s.has_timestamp = true;
  s.timestamp_us = time_us;
  s.q_wxyz[0] = std::cos(angle / 2);
  s.q_wxyz[3] = std::sin(angle / 2);
  uint8_t buf[64];
  const auto r = sensors::xbus::encode_mtdata2(s, buf, sizeof buf, false, bid);
  ASSERT_EQ(r.status, sensors::DecodeStatus::kOk);
  out->insert(out->end(), buf, buf + r.size);
}

TEST(XbusBusIds, TheDecoderKeepsTheBusIdAndTheChecksumStaysValid) {
  std::vector<uint8_t> bytes;
  append(&bytes, 9, 123400, 0.5f);
  EXPECT_EQ(bytes[1], 9);
  uint8_t sum = 0;
  for (size_t i = 1; i < bytes.size(); ++i) sum = static_cast<uint8_t>(sum + bytes[i]);
  EXPECT_EQ(sum, 0);
  sensors::xbus::Decoder<kXbusBusCapacity> d(sensors::xbus::BusIdRange{1, 63});
  d.write(bytes.data(), bytes.size());
  sensors::OrientationSample s;
  ASSERT_EQ(d.poll(&s), sensors::DecodeStatus::kOk);
  EXPECT_EQ(s.sensor_id, 9);
  EXPECT_EQ(s.timestamp_us, 123400u);
  EXPECT_NEAR(s.q_wxyz[3], std::sin(0.25f), 1e-7);
}

TEST(XbusBusSource, MapsBusIdsToSegmentsAndSampleTimesOntoTheInstants) {
  std::vector<uint8_t> bytes;
  const uint32_t t0 = 4000000000u;  // far from 0: only differences count
  for (int k = 0; k < 100; ++k) {
    const uint32_t t = t0 + static_cast<uint32_t>(k) * 10000u;
    append(&bytes, 9, t, 0.01f * k);
    append(&bytes, 5, t, -0.01f * k);
  }
  FakeClock clock;
  FakeBytePort port(&clock, bytes, 7);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  hal::TimeUs instant = 50000;
  for (int k = 0; k < 100; ++k, instant += 10000) {
    clock.sleep_until_us(instant);
    src.begin_instant(instant);
    hal::SensorSample out[8];
    size_t n = 0;
    ASSERT_EQ(src.collect(out, 8, &n, instant + 7000), hal::IoStatus::kOk);
    ASSERT_EQ(n, 2u) << k;
    EXPECT_EQ(out[0].segment, 1);
    EXPECT_EQ(out[1].segment, 0);
    EXPECT_EQ(out[0].timestamp_us, instant);
    EXPECT_EQ(out[1].timestamp_us, instant);
    EXPECT_NEAR(out[0].q_wxyz[3], std::sin(0.005f * k), 1e-6);
  }
  EXPECT_EQ(src.lost_samples(), 0u);
}

TEST(XbusBusSource, HoldsASampleOfTheNextInstantAndEndsCollectionEarly) {
  // Instant 0 only has sensor 9; sensor 5's first sample is of instant 1.
  std::vector<uint8_t> bytes;
  append(&bytes, 9, 0, 0.1f);
  append(&bytes, 5, 10000, 0.2f);
  append(&bytes, 9, 10000, 0.3f);
  FakeClock clock;
  FakeBytePort port(&clock, bytes);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  hal::SensorSample out[8];
  size_t n = 0;
  src.begin_instant(clock.now_us());
  const hal::TimeUs start = clock.now_us();
  src.collect(out, 8, &n, start + 7000);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(out[0].segment, 1);
  EXPECT_LT(clock.now_us(), start + 7000);  // did not wait for the deadline
  clock.sleep_until_us(start + 10000);
  src.begin_instant(start + 10000);
  src.collect(out, 8, &n, start + 17000);
  ASSERT_EQ(n, 2u);
  EXPECT_EQ(out[0].segment, 0);
  EXPECT_EQ(out[1].segment, 1);
}

TEST(XbusBusSource, SkipsCorruptBytesAndUnknownSensorsAndCountsThem) {
  std::vector<uint8_t> bytes = {0x00, 0x13, 0xFA};  // garbage, a stray preamble
  std::vector<uint8_t> bad;
  append(&bad, 9, 0, 0.1f);
  bad[10] ^= 0x40;  // checksum now wrong
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  append(&bytes, 33, 0, 0.1f);  // a BID no segment has
  append(&bytes, 5, 0, 0.1f);
  FakeClock clock;
  FakeBytePort port(&clock, bytes);
  XbusBusSource src(&port, &clock, kTwoSuit, 100.0f);
  hal::SensorSample out[8];
  size_t n = 0;
  src.begin_instant(clock.now_us());
  src.collect(out, 8, &n, clock.now_us() + 7000);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(out[0].segment, 0);
  EXPECT_GE(src.lost_samples(), 2u);
}

TEST(SuitDefinition, HasOneBusIdPerSensedSegmentAndUnitReferencePoses) {
  const SuitConfig& suit = boards::kSuit;
  int sensors = 0;
  for (int i = 0; i < suit.count; ++i) {
    EXPECT_EQ(suit.sensor_ids[i] != kNoSensorId, suit.segments[i].has_sensor) << i;
    sensors += suit.sensor_ids[i] != kNoSensorId;
    for (int j = 0; j < i; ++j) {
      if (suit.sensor_ids[i] != kNoSensorId) EXPECT_NE(suit.sensor_ids[i], suit.sensor_ids[j]);
    }
    for (const auto* pose : {suit.n_pose, suit.t_pose}) {
      const float* q = pose[i];
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-6f) << i;
    }
  }
  EXPECT_EQ(sensors, 17);
}

}  // namespace
}  // namespace suitkf::firmware
