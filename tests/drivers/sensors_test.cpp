// Tests of the sensor wire-format decoders: round trips, each rejection with its own status,
// resynchronisation after garbage and truncated frames, and seeded random bytes.
// Golden vectors: the MTData2 example of mtidocs.movella.com "MT low level communication
// protocol example", and the UART-RVC example of the BNO080 datasheet (1000-3927), 1.3.5.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "suitkf/sensors/bno08x_rvc.hpp"
#include "suitkf/sensors/sample.hpp"
#include "suitkf/sensors/suit_can.hpp"
#include "suitkf/sensors/xbus.hpp"
#include "suitkf/sensors/xsens_can.hpp"

namespace suitkf {
namespace sensors {
namespace {

void normalise(float q[4]) {
  const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

// Feeds all bytes and collects every poll() result except kNeedMore.
template <typename Decoder>
std::vector<DecodeStatus> feed_all(Decoder& d, const std::vector<uint8_t>& bytes,
                                   std::vector<OrientationSample>* samples) {
  std::vector<DecodeStatus> events;
  size_t i = 0;
  for (;;) {
    OrientationSample s;
    const DecodeStatus st = d.poll(&s);
    if (st == DecodeStatus::kOk && samples) samples->push_back(s);
    if (st != DecodeStatus::kNeedMore) {
      events.push_back(st);
      continue;
    }
    if (i == bytes.size()) break;
    i += d.write(bytes.data() + i, bytes.size() - i);
  }
  return events;
}

// ------------------------------------------------------------------ suit CAN

TEST(SuitCan, OrientationRoundTripIsWithinQ14Resolution) {
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  for (int k = 0; k < 1000; ++k) {
    float q[4] = {g(rng), g(rng), g(rng), g(rng)};
    normalise(q);
    const uint8_t node = static_cast<uint8_t>(1 + k % 127);
    CanFrame f;
    ASSERT_EQ(suit_can::encode_orientation(node, q, &f), DecodeStatus::kOk);
    EXPECT_EQ(f.id, 0x180u + node);
    EXPECT_EQ(f.dlc, 8);
    OrientationSample s;
    ASSERT_EQ(suit_can::decode_orientation(f, 42, &s), DecodeStatus::kOk);
    EXPECT_EQ(s.sensor_id, node);
    EXPECT_EQ(s.counter, 42);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.q_wxyz[i], q[i], 1.0f / 16384.0f);
  }
}

TEST(SuitCan, SyncHeartbeatAndErrorRoundTrip) {
  CanFrame f;
  suit_can::Message m;
  ASSERT_EQ(suit_can::encode_sync(200, &f), DecodeStatus::kOk);
  EXPECT_EQ(f.id, 0x080u);
  ASSERT_EQ(suit_can::decode(f, &m), DecodeStatus::kOk);
  EXPECT_EQ(m.kind, suit_can::MessageKind::kSync);
  EXPECT_EQ(m.sync_counter, 200);

  ASSERT_EQ(suit_can::encode_heartbeat(23, suit_can::NodeState::kOperational, &f),
            DecodeStatus::kOk);
  EXPECT_EQ(f.id, 0x700u + 23);
  ASSERT_EQ(suit_can::decode(f, &m), DecodeStatus::kOk);
  EXPECT_EQ(m.kind, suit_can::MessageKind::kHeartbeat);
  EXPECT_EQ(m.node_id, 23);
  EXPECT_EQ(m.state, suit_can::NodeState::kOperational);

  ASSERT_EQ(suit_can::encode_error(5, suit_can::NodeError::kBrownout, 31, &f), DecodeStatus::kOk);
  EXPECT_EQ(f.id, 0x085u);
  ASSERT_EQ(suit_can::decode(f, &m), DecodeStatus::kOk);
  EXPECT_EQ(m.kind, suit_can::MessageKind::kError);
  EXPECT_EQ(m.node_id, 5);
  EXPECT_EQ(m.error, suit_can::NodeError::kBrownout);
  EXPECT_EQ(m.error_detail, 31);
}

TEST(SuitCan, EachRejectionHasItsOwnStatus) {
  const float q[4] = {1, 0, 0, 0};
  CanFrame good;
  ASSERT_EQ(suit_can::encode_orientation(3, q, &good), DecodeStatus::kOk);
  suit_can::Message m;

  CanFrame f = good;
  f.dlc = 7;
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kBadDlc);
  f.dlc = 9;
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kBadDlc);
  f = good;
  f.extended = true;
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kBadId);
  f = good;
  f.id = 0x180;  // node 0
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kBadId);
  f.id = 0x200;  // outside every range
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kBadId);
  f = good;
  f.rtr = true;
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kUnsupported);
  f = good;
  f.data[0] = 0x00;
  f.data[1] = 0x20;  // w = 0.5, |q| = 0.5
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kNotUnit);
  // 1 % tolerance: w = 1.009 passes, w = 1.02 fails.
  detail::store_le16(f.data, static_cast<uint16_t>(std::lround(1.009 * 16384)));
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kOk);
  detail::store_le16(f.data, static_cast<uint16_t>(std::lround(1.02 * 16384)));
  EXPECT_EQ(suit_can::decode(f, &m), DecodeStatus::kNotUnit);

  CanFrame hb;
  ASSERT_EQ(suit_can::encode_heartbeat(3, suit_can::NodeState::kStopped, &hb), DecodeStatus::kOk);
  hb.data[0] = 0x06;
  EXPECT_EQ(suit_can::decode(hb, &m), DecodeStatus::kOutOfRange);
  CanFrame er;
  ASSERT_EQ(suit_can::encode_error(3, suit_can::NodeError::kTxOverrun, 0, &er), DecodeStatus::kOk);
  er.data[0] = 0;
  EXPECT_EQ(suit_can::decode(er, &m), DecodeStatus::kOutOfRange);
  CanFrame sy;
  ASSERT_EQ(suit_can::encode_sync(1, &sy), DecodeStatus::kOk);
  sy.dlc = 0;
  EXPECT_EQ(suit_can::decode(sy, &m), DecodeStatus::kBadDlc);

  // Encoders refuse bad input too.
  EXPECT_EQ(suit_can::encode_orientation(0, q, &f), DecodeStatus::kBadId);
  EXPECT_EQ(suit_can::encode_orientation(128, q, &f), DecodeStatus::kBadId);
  const float half[4] = {0.5f, 0, 0, 0};
  EXPECT_EQ(suit_can::encode_orientation(1, half, &f), DecodeStatus::kNotUnit);
  const float nan[4] = {NAN, 0, 0, 0};
  EXPECT_EQ(suit_can::encode_orientation(1, nan, &f), DecodeStatus::kNonFinite);
  EXPECT_EQ(suit_can::encode_heartbeat(1, static_cast<suit_can::NodeState>(9), &f),
            DecodeStatus::kOutOfRange);
  EXPECT_EQ(suit_can::encode_error(1, static_cast<suit_can::NodeError>(0), 0, &f),
            DecodeStatus::kOutOfRange);
}

TEST(SuitCan, BusLoadMatchesTheDocumentedArithmetic) {
  EXPECT_EQ(suit_can::classic_frame_bits(8, false), 111u);
  EXPECT_EQ(suit_can::classic_frame_bits(8, true), 135u);
  EXPECT_EQ(suit_can::classic_frame_bits(1, false), 55u);
  EXPECT_EQ(suit_can::classic_frame_bits(1, true), 65u);
  EXPECT_EQ(suit_can::suit_bus_bits_per_s(23, 240, 10, true), 775750u);
  EXPECT_EQ(suit_can::suit_bus_bits_per_s(23, 240, 10, false), 638570u);
}

TEST(SuitCan, RandomFramesNeverCrash) {
  std::mt19937 rng(12345);
  for (int k = 0; k < 100000; ++k) {
    CanFrame f;
    f.id = rng() & 0x7FF;
    f.dlc = static_cast<uint8_t>(rng() % 10);
    for (auto& b : f.data) b = static_cast<uint8_t>(rng());
    f.extended = (rng() % 16) == 0;
    f.rtr = (rng() % 16) == 0;
    suit_can::Message m;
    const DecodeStatus s = suit_can::decode(f, &m);
    if (s == DecodeStatus::kOk && m.kind == suit_can::MessageKind::kOrientation) {
      const float* q = m.q_wxyz;
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-3f);
    }
  }
}

// ------------------------------------------------------------------ Xbus

std::vector<uint8_t> mtdata2_bytes(const OrientationSample& s, bool extended = false) {
  uint8_t buf[128];
  const xbus::EncodeResult r = xbus::encode_mtdata2(s, buf, sizeof buf, extended);
  EXPECT_EQ(r.status, DecodeStatus::kOk);
  return std::vector<uint8_t>(buf, buf + r.size);
}

OrientationSample make_sample(float angle) {
  OrientationSample s;
  s.q_wxyz[0] = std::cos(angle / 2);
  s.q_wxyz[1] = 0;
  s.q_wxyz[2] = std::sin(angle / 2);
  s.q_wxyz[3] = 0;
  s.has_rate = true;
  s.rate_rad_s[0] = 0.1f;
  s.rate_rad_s[1] = -2.5f;
  s.rate_rad_s[2] = 3.0f;
  s.has_timestamp = true;
  s.timestamp_us = 123456700;
  return s;
}

TEST(Xbus, GoldenExampleFromMtidocsDecodesRateAndTime) {
  // mtidocs.movella.com, "MT low level communication protocol example" (no quaternion in it).
  const std::vector<uint8_t> m = {0xFA, 0xFF, 0x36, 0x31, 0x10, 0x20, 0x02, 0xDF, 0xC5, 0x10, 0x60,
                                  0x04, 0x00, 0x45, 0x9D, 0xA0, 0x40, 0x20, 0x0C, 0xBE, 0xDC, 0x9A,
                                  0xFA, 0x3F, 0x54, 0x9F, 0x37, 0x41, 0x1C, 0xBB, 0x70, 0x80, 0x20,
                                  0x0C, 0xBB, 0xAA, 0x5C, 0x80, 0x3B, 0x8C, 0x55, 0x01, 0xBB, 0x81,
                                  0x33, 0x00, 0xE0, 0x20, 0x04, 0x00, 0x00, 0x00, 0x81, 0x45};
  OrientationSample s;
  EXPECT_EQ(xbus::parse_mtdata2(m.data() + 4, m[3], &s), DecodeStatus::kMissingField);
  EXPECT_TRUE(s.has_rate);
  EXPECT_NEAR(s.rate_rad_s[0], -0.005199f, 1e-6f);
  EXPECT_NEAR(s.rate_rad_s[1], 0.004283f, 1e-6f);
  EXPECT_NEAR(s.rate_rad_s[2], -0.003943f, 1e-6f);
  EXPECT_TRUE(s.has_timestamp);
  EXPECT_EQ(s.timestamp_us, 4562336u * 100u);
  xbus::Decoder<> d;
  EXPECT_EQ(feed_all(d, m, nullptr), std::vector<DecodeStatus>{DecodeStatus::kMissingField});
  EXPECT_EQ(d.counters().missing_field, 1u);
}

TEST(Xbus, RoundTripStandardAndExtendedLength) {
  for (bool ext : {false, true}) {
    const OrientationSample in = make_sample(0.7f);
    const std::vector<uint8_t> bytes = mtdata2_bytes(in, ext);
    EXPECT_EQ(bytes[3] == 0xFF, ext);
    xbus::Decoder<> d;
    std::vector<OrientationSample> out;
    EXPECT_EQ(feed_all(d, bytes, &out), std::vector<DecodeStatus>{DecodeStatus::kOk});
    ASSERT_EQ(out.size(), 1u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(out[0].q_wxyz[i], in.q_wxyz[i]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[0].rate_rad_s[i], in.rate_rad_s[i]);
    EXPECT_EQ(out[0].timestamp_us, in.timestamp_us);
    EXPECT_EQ(out[0].status, 0);  // ENU
  }
}

TEST(Xbus, ByteAtATimeFeedingGivesTheSameSamples) {
  std::vector<uint8_t> bytes;
  for (int k = 0; k < 5; ++k) {
    const auto m = mtdata2_bytes(make_sample(0.1f * k));
    bytes.insert(bytes.end(), m.begin(), m.end());
  }
  xbus::Decoder<64> d;
  int n = 0;
  for (uint8_t b : bytes) {
    ASSERT_EQ(d.write(&b, 1), 1u);
    OrientationSample s;
    for (DecodeStatus st; (st = d.poll(&s)) != DecodeStatus::kNeedMore;) {
      ASSERT_EQ(st, DecodeStatus::kOk);
      EXPECT_NEAR(s.q_wxyz[2], std::sin(0.05f * n), 1e-6f);
      ++n;
    }
  }
  EXPECT_EQ(n, 5);
}

TEST(Xbus, EachRejectionHasItsOwnStatus) {
  const std::vector<uint8_t> good = mtdata2_bytes(make_sample(0.3f));
  {  // checksum
    auto b = good;
    b.back() ^= 0x01;
    xbus::Decoder<> d;
    const auto ev = feed_all(d, b, nullptr);
    ASSERT_FALSE(ev.empty());
    EXPECT_EQ(ev[0], DecodeStatus::kBadChecksum);
    EXPECT_EQ(d.counters().bad_checksum, 1u);
    EXPECT_EQ(d.counters().samples, 0u);
  }
  {  // bus id
    auto b = good;
    b[1] = 0x01;
    xbus::Decoder<> d;
    const auto ev = feed_all(d, b, nullptr);
    ASSERT_FALSE(ev.empty());
    EXPECT_EQ(ev[0], DecodeStatus::kBadHeader);
  }
  {  // length beyond capacity
    uint8_t payload[100] = {};
    uint8_t buf[128];
    const auto r = xbus::encode_message(0x36, payload, sizeof payload, buf, sizeof buf);
    ASSERT_EQ(r.status, DecodeStatus::kOk);
    xbus::Decoder<64> d;
    const auto ev = feed_all(d, std::vector<uint8_t>(buf, buf + r.size), nullptr);
    ASSERT_FALSE(ev.empty());
    EXPECT_EQ(ev[0], DecodeStatus::kBadLength);
  }
  {  // malformed item list: item size runs past the payload
    const uint8_t payload[] = {0x20, 0x10, 0x20, 0, 0, 0};
    uint8_t buf[32];
    const auto r = xbus::encode_message(0x36, payload, sizeof payload, buf, sizeof buf);
    xbus::Decoder<> d;
    EXPECT_EQ(feed_all(d, std::vector<uint8_t>(buf, buf + r.size), nullptr),
              std::vector<DecodeStatus>{DecodeStatus::kBadLength});
  }
  {  // fixed-point quaternion
    uint8_t payload[19] = {0x20, 0x11, 16};
    uint8_t buf[32];
    const auto r = xbus::encode_message(0x36, payload, sizeof payload, buf, sizeof buf);
    xbus::Decoder<> d;
    EXPECT_EQ(feed_all(d, std::vector<uint8_t>(buf, buf + r.size), nullptr),
              std::vector<DecodeStatus>{DecodeStatus::kUnsupported});
  }
  {  // non-unit and non-finite quaternions
    OrientationSample s = make_sample(0.3f);
    s.q_wxyz[0] = 2.0f;
    xbus::Decoder<> d;
    EXPECT_EQ(feed_all(d, mtdata2_bytes(s), nullptr),
              std::vector<DecodeStatus>{DecodeStatus::kNotUnit});
    s.q_wxyz[0] = NAN;
    EXPECT_EQ(feed_all(d, mtdata2_bytes(s), nullptr),
              std::vector<DecodeStatus>{DecodeStatus::kNonFinite});
    EXPECT_EQ(d.counters().not_unit, 1u);
    EXPECT_EQ(d.counters().non_finite, 1u);
  }
  {  // other messages are skipped silently
    uint8_t buf[8];
    const auto r = xbus::encode_message(0x31, nullptr, 0, buf, sizeof buf);  // GoToConfigAck
    ASSERT_EQ(r.size, 5u);
    EXPECT_EQ(buf[4], 0xD0);  // FA FF 31 00 D0, as in the mtidocs example
    std::vector<uint8_t> b(buf, buf + r.size);
    b.insert(b.end(), good.begin(), good.end());
    xbus::Decoder<> d;
    EXPECT_EQ(feed_all(d, b, nullptr), std::vector<DecodeStatus>{DecodeStatus::kOk});
    EXPECT_EQ(d.counters().ignored_messages, 1u);
  }
  {  // encoder capacity
    uint8_t small[10];
    EXPECT_EQ(xbus::encode_mtdata2(make_sample(0), small, sizeof small).status,
              DecodeStatus::kBufferTooSmall);
  }
}

TEST(Xbus, ResynchronisesAfterGarbage) {
  std::vector<uint8_t> b = {0x00, 0xFA, 0x12, 0xFA, 0xFF, 0xFA, 0x33, 0x44, 0xFF, 0xFF};
  const auto m = mtdata2_bytes(make_sample(0.2f));
  b.insert(b.end(), m.begin(), m.end());
  b.insert(b.end(), m.begin(), m.end());
  xbus::Decoder<> d;
  std::vector<OrientationSample> out;
  feed_all(d, b, &out);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(d.counters().samples, 2u);
}

TEST(Xbus, ResynchronisesAfterATruncatedFrame) {
  const auto m = mtdata2_bytes(make_sample(0.4f));
  std::vector<uint8_t> b(m.begin(), m.begin() + 20);  // cut mid-payload
  b.insert(b.end(), m.begin(), m.end());
  b.insert(b.end(), m.begin(), m.end());
  xbus::Decoder<> d;
  std::vector<OrientationSample> out;
  const auto ev = feed_all(d, b, &out);
  EXPECT_EQ(out.size(), 2u);  // both whole frames survive the truncated one
  EXPECT_GE(d.counters().bad_checksum, 1u);
  EXPECT_EQ(ev.back(), DecodeStatus::kOk);
}

TEST(Xbus, RandomBytesNeverCrashAndFramesAmongThemAreFound) {
  std::mt19937 rng(2024);
  xbus::Decoder<256> d;
  const auto m = mtdata2_bytes(make_sample(0.5f));
  std::vector<uint8_t> bytes;
  bytes.reserve(100000 + 100 * m.size());
  for (int k = 0; k < 100000; ++k) {
    bytes.push_back(static_cast<uint8_t>(rng()));
    if (k % 1000 == 999) bytes.insert(bytes.end(), m.begin(), m.end());
  }
  std::vector<OrientationSample> out;
  feed_all(d, bytes, &out);
  // A random header can swallow a following frame, so not all 100 need to survive.
  EXPECT_GE(out.size(), 80u);
  for (const auto& s : out) EXPECT_NEAR(s.q_wxyz[2], std::sin(0.25f), 1e-3f);
}

// ------------------------------------------------------------------ BNO08x UART-RVC

const std::vector<uint8_t> kRvcExample = {0xAA, 0xAA, 0xDE, 0x01, 0x00, 0x92, 0xFF,
                                          0x25, 0x08, 0x8D, 0xFE, 0xEC, 0xFF, 0xD1,
                                          0x03, 0x00, 0x00, 0x00, 0xE7};

TEST(Bno08xRvc, DatasheetExampleDecodes) {
  bno08x_rvc::Decoder d;
  std::vector<OrientationSample> out;
  EXPECT_EQ(feed_all(d, kRvcExample, &out), std::vector<DecodeStatus>{DecodeStatus::kOk});
  const auto& f = d.last_frame();
  EXPECT_EQ(f.index, 222);
  EXPECT_EQ(f.yaw_cdeg, 1);
  EXPECT_EQ(f.pitch_cdeg, -110);
  EXPECT_EQ(f.roll_cdeg, 2085);
  EXPECT_EQ(f.accel_mg[0], -371);
  EXPECT_EQ(f.accel_mg[1], -20);
  EXPECT_EQ(f.accel_mg[2], 977);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].counter, 222);
}

TEST(Bno08xRvc, EulerConventionIsZYXIntrinsic) {
  // Pure yaw of 90 deg rotates the sensor x axis onto world y: q = (cos45, 0, 0, sin45).
  float q[4];
  bno08x_rvc::euler_zyx_to_quaternion(static_cast<float>(M_PI / 2), 0, 0, q);
  EXPECT_NEAR(q[0], std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(q[3], std::sqrt(0.5f), 1e-6f);
  // yaw then pitch: qz(a) * qy(b), compared against the Hamilton product.
  const float a = 0.3f, b = -0.2f, c = 0.9f;
  bno08x_rvc::euler_zyx_to_quaternion(a, b, c, q);
  const float z[4] = {std::cos(a / 2), 0, 0, std::sin(a / 2)};
  const float y[4] = {std::cos(b / 2), 0, std::sin(b / 2), 0};
  const float x[4] = {std::cos(c / 2), std::sin(c / 2), 0, 0};
  auto mul = [](const float p[4], const float r[4], float o[4]) {
    o[0] = p[0] * r[0] - p[1] * r[1] - p[2] * r[2] - p[3] * r[3];
    o[1] = p[0] * r[1] + p[1] * r[0] + p[2] * r[3] - p[3] * r[2];
    o[2] = p[0] * r[2] - p[1] * r[3] + p[2] * r[0] + p[3] * r[1];
    o[3] = p[0] * r[3] + p[1] * r[2] - p[2] * r[1] + p[3] * r[0];
  };
  float zy[4], zyx[4];
  mul(z, y, zy);
  mul(zy, x, zyx);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(q[i], zyx[i], 1e-6f);
}

TEST(Bno08xRvc, RoundTripAndRejections) {
  bno08x_rvc::Frame f;
  f.index = 0xAA;  // a header byte value inside the frame
  f.yaw_cdeg = -17999;
  f.pitch_cdeg = 9000;
  f.roll_cdeg = 0x00AA;
  f.accel_mg[2] = 1000;
  uint8_t buf[19];
  ASSERT_EQ(bno08x_rvc::encode_frame(f, buf, sizeof buf), DecodeStatus::kOk);
  std::vector<uint8_t> good(buf, buf + 19);
  bno08x_rvc::Decoder d;
  EXPECT_EQ(feed_all(d, good, nullptr), std::vector<DecodeStatus>{DecodeStatus::kOk});
  EXPECT_EQ(d.last_frame().yaw_cdeg, -17999);
  EXPECT_EQ(d.last_frame().roll_cdeg, 0x00AA);

  auto bad = good;
  bad[18] ^= 0x80;
  const auto ev = feed_all(d, bad, nullptr);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev[0], DecodeStatus::kBadChecksum);

  // A frame with a good checksum but pitch beyond 90 deg.
  uint8_t oor[19];
  std::copy(good.begin(), good.end(), oor);
  detail::store_le16(oor + 5, static_cast<uint16_t>(9001));
  uint8_t sum = 0;
  for (int k = 2; k < 18; ++k) sum = static_cast<uint8_t>(sum + oor[k]);
  oor[18] = sum;
  bno08x_rvc::Decoder d2;
  EXPECT_EQ(feed_all(d2, std::vector<uint8_t>(oor, oor + 19), nullptr),
            std::vector<DecodeStatus>{DecodeStatus::kOutOfRange});
  f.pitch_cdeg = 9001;
  EXPECT_EQ(bno08x_rvc::encode_frame(f, buf, sizeof buf), DecodeStatus::kOutOfRange);
  EXPECT_EQ(bno08x_rvc::encode_frame(f, buf, 18), DecodeStatus::kBufferTooSmall);
  uint8_t hdr[19];
  std::copy(kRvcExample.begin(), kRvcExample.end(), hdr);
  hdr[1] = 0xAB;
  bno08x_rvc::Frame fr;
  OrientationSample s;
  EXPECT_EQ(bno08x_rvc::decode_frame(hdr, &fr, &s), DecodeStatus::kBadHeader);
}

TEST(Bno08xRvc, ResynchronisesAfterGarbageAndTruncation) {
  std::vector<uint8_t> b = {0x01, 0xAA, 0x02, 0xAA};
  b.insert(b.end(), kRvcExample.begin(), kRvcExample.begin() + 11);  // truncated
  b.insert(b.end(), kRvcExample.begin(), kRvcExample.end());
  b.push_back(0xAA);
  b.insert(b.end(), kRvcExample.begin(), kRvcExample.end());
  bno08x_rvc::Decoder d;
  std::vector<OrientationSample> out;
  feed_all(d, b, &out);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_GE(d.counters().bad_checksum, 1u);
}

TEST(Bno08xRvc, RandomBytesNeverCrash) {
  std::mt19937 rng(99);
  std::vector<uint8_t> bytes;
  for (int k = 0; k < 100000; ++k) {
    // Bias toward 0xAA so header paths are exercised.
    bytes.push_back(rng() % 4 == 0 ? 0xAA : static_cast<uint8_t>(rng()));
    if (k % 1000 == 999) bytes.insert(bytes.end(), kRvcExample.begin(), kRvcExample.end());
  }
  bno08x_rvc::Decoder d;
  std::vector<OrientationSample> out;
  feed_all(d, bytes, &out);
  EXPECT_GE(out.size(), 50u);
  for (const auto& s : out) {
    const float* q = s.q_wxyz;
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-5f);
  }
}

// ------------------------------------------------------------------ Xsens CAN

TEST(XsensCan, QuaternionRoundTripAndIdentityNearOne) {
  const float id[4] = {1, 0, 0, 0};
  CanFrame f;
  ASSERT_EQ(xsens_can::encode_quaternion(id, &f), DecodeStatus::kOk);
  EXPECT_EQ(f.id, 0x021u);
  EXPECT_EQ(f.data[0], 0x7F);  // saturated at 32767
  EXPECT_EQ(f.data[1], 0xFF);
  float q[4];
  ASSERT_EQ(xsens_can::decode_quaternion(f, q), DecodeStatus::kOk);
  EXPECT_NEAR(q[0], 1.0f, 1e-6f);
  std::mt19937 rng(3);
  std::normal_distribution<float> g;
  for (int k = 0; k < 1000; ++k) {
    float in[4] = {g(rng), g(rng), g(rng), g(rng)};
    normalise(in);
    ASSERT_EQ(xsens_can::encode_quaternion(in, &f), DecodeStatus::kOk);
    ASSERT_EQ(xsens_can::decode_quaternion(f, q), DecodeStatus::kOk);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(q[i], in[i], 1e-4f);
  }
}

TEST(XsensCan, RejectionsAndAssembler) {
  const float id[4] = {1, 0, 0, 0};
  CanFrame f;
  ASSERT_EQ(xsens_can::encode_quaternion(id, &f), DecodeStatus::kOk);
  float q[4];
  CanFrame b = f;
  b.dlc = 6;
  EXPECT_EQ(xsens_can::decode_quaternion(b, q), DecodeStatus::kBadDlc);
  b = f;
  b.id = 0x022;
  EXPECT_EQ(xsens_can::decode_quaternion(b, q), DecodeStatus::kBadId);
  b = f;
  b.data[0] = 0x20;  // w = 0.25
  EXPECT_EQ(xsens_can::decode_quaternion(b, q), DecodeStatus::kNotUnit);

  CanFrame t;
  t.id = 0x005;
  t.dlc = 4;
  detail::store_be32(t.data, 4562336);
  CanFrame r;
  r.id = 0x032;
  r.dlc = 6;
  detail::store_be16(r.data, static_cast<uint16_t>(-256));  // -0.5 rad/s
  xsens_can::Assembler a;
  OrientationSample s;
  EXPECT_EQ(a.push(t, &s), DecodeStatus::kNeedMore);
  EXPECT_EQ(a.push(f, &s), DecodeStatus::kNeedMore);
  EXPECT_EQ(a.push(r, &s), DecodeStatus::kNeedMore);
  EXPECT_EQ(a.push(t, &s), DecodeStatus::kOk);
  EXPECT_EQ(s.timestamp_us, 456233600u);
  EXPECT_TRUE(s.has_rate);
  EXPECT_FLOAT_EQ(s.rate_rad_s[0], -0.5f);
  EXPECT_NEAR(s.q_wxyz[0], 1.0f, 1e-6f);
}

}  // namespace
}  // namespace sensors
}  // namespace suitkf

namespace suitkf::sensors {
namespace {

// A bus of several sensors: only the accepted bus ids pass, and each sample names its sender.
TEST(Xbus, ABusIdRangeAcceptsItsSensorsAndReportsWhichOneSent) {
  OrientationSample s;
  s.q_wxyz[0] = 1.0f;
  uint8_t bytes[3 * 64];
  size_t n = 0;
  for (uint8_t bid : {uint8_t{3}, uint8_t{0xFF}, uint8_t{7}}) {
    const xbus::EncodeResult e = xbus::encode_mtdata2(s, bytes + n, sizeof(bytes) - n, false, bid);
    ASSERT_EQ(e.status, DecodeStatus::kOk);
    n += e.size;
  }
  xbus::Decoder<> bus(xbus::BusIdRange{1, 63});
  ASSERT_EQ(bus.write(bytes, n), n);
  OrientationSample out;
  ASSERT_EQ(bus.poll(&out), DecodeStatus::kOk);
  EXPECT_EQ(out.sensor_id, 3);
  DecodeStatus st;
  while ((st = bus.poll(&out)) == DecodeStatus::kBadHeader) {
  }
  ASSERT_EQ(st, DecodeStatus::kOk);  // the master's message is skipped byte by byte
  EXPECT_EQ(out.sensor_id, 7);
  EXPECT_GE(bus.counters().bad_header, 1u);

  xbus::Decoder<> lone;  // the default: one sensor talking as the master
  lone.write(bytes, n);
  int ok = 0;
  while ((st = lone.poll(&out)) != DecodeStatus::kNeedMore) ok += st == DecodeStatus::kOk;
  EXPECT_EQ(ok, 1);
  EXPECT_EQ(out.sensor_id, xbus::kBusIdMaster);
}

}  // namespace
}  // namespace suitkf::sensors
