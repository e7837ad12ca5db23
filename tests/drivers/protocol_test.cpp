// Tests of the suit-link wire format: CRC-32C, COBS, message round trips and the streaming
// decoder's error handling and resynchronisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <tuple>
#include <vector>

#include "suit_link_samples.hpp"
#include "suitkf/protocol/calibration_reassembly.hpp"
#include "suitkf/protocol/cobs.hpp"
#include "suitkf/protocol/crc.hpp"
#include "suitkf/protocol/span.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::protocol {
namespace {

using Bytes = std::vector<uint8_t>;

ConstByteSpan view(const Bytes& b) { return ConstByteSpan(b.data(), b.size()); }

Bytes encode(const Message& m) {
  Bytes out(kMaxWireFrameSize);
  const EncodeResult r = encode_message(m, ByteSpan(out.data(), out.size()));
  EXPECT_EQ(r.status, Status::kOk) << to_string(r.status);
  out.resize(r.size);
  return out;
}

Bytes cobs_enc(const Bytes& in) {
  Bytes out(cobs_max_encoded_size(in.size()));
  const CobsResult r = cobs_encode(view(in), ByteSpan(out.data(), out.size()));
  EXPECT_EQ(r.status, CobsStatus::kOk);
  out.resize(r.size);
  return out;
}

Bytes cobs_dec(const Bytes& in, CobsStatus expected = CobsStatus::kOk) {
  Bytes out(in.size() + 1);
  const CobsResult r = cobs_decode(view(in), ByteSpan(out.data(), out.size()));
  EXPECT_EQ(r.status, expected);
  out.resize(r.size);
  return out;
}

// A raw frame with any header, payload and (optionally correct) CRC, COBS-encoded and delimited:
// for the errors encode_message refuses to produce.
Bytes raw_frame(uint8_t version, uint8_t type, uint16_t length_field, const Bytes& payload,
                bool good_crc = true) {
  Bytes f = {version, type, static_cast<uint8_t>(length_field),
             static_cast<uint8_t>(length_field >> 8)};
  f.insert(f.end(), payload.begin(), payload.end());
  uint32_t crc = crc32c(view(f));
  if (!good_crc) crc ^= 1u;
  for (int i = 0; i < 4; ++i) f.push_back(static_cast<uint8_t>(crc >> (8 * i)));
  Bytes w = cobs_enc(f);
  w.push_back(0);
  return w;
}

using test_support::same_message;
using test_support::sample_messages;

Message sample_pose(uint32_t sequence, uint8_t segments = 23) {
  return test_support::pose_message(sequence, segments);
}

struct Collector {
  FrameDecoder decoder;
  std::vector<Message> got;
  void push(const Bytes& b) {
    decoder.push(view(b), [this](const Message& m) { got.push_back(m); });
  }
};

// --- CRC ---------------------------------------------------------------------------------------

TEST(Crc32c, MatchesTheStandardCheckValue) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32c(ConstByteSpan(check)), kCrc32cCheck);
  EXPECT_EQ(kCrc32cCheck, 0xE3069283u);
  static_assert(crc32c(ConstByteSpan()) == 0u, "empty input");
}

TEST(Crc32c, IncrementalUpdateEqualsOneShot) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  uint32_t reg = crc32c_update(kCrc32cInit, ConstByteSpan(check, 4));
  reg = crc32c_update(reg, ConstByteSpan(check + 4, 5));
  EXPECT_EQ(reg ^ kCrc32cXorOut, kCrc32cCheck);
}

// --- COBS --------------------------------------------------------------------------------------

TEST(Cobs, EncodesTheReferenceExamples) {
  EXPECT_EQ(cobs_enc({}), (Bytes{0x01}));
  EXPECT_EQ(cobs_enc({0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(cobs_enc({0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs_enc({0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs_enc({0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
}

TEST(Cobs, HandlesRunsOf254And255NonZeroBytes) {
  Bytes run254(254), run255(255);
  for (int i = 0; i < 254; ++i) run254[i] = static_cast<uint8_t>(i + 1);  // 01..FE
  for (int i = 0; i < 255; ++i) run255[i] = static_cast<uint8_t>(i + 1);  // 01..FF
  Bytes e254 = {0xFF};
  e254.insert(e254.end(), run254.begin(), run254.end());
  EXPECT_EQ(cobs_enc(run254), e254);  // minimal form: no trailing 0x01
  Bytes e255 = e254;
  e255.push_back(0x02);
  e255.push_back(0xFF);
  EXPECT_EQ(cobs_enc(run255), e255);
  Bytes z254 = {0x00};  // 00 01..FE
  z254.insert(z254.end(), run254.begin(), run254.end());
  Bytes ez = {0x01};
  ez.insert(ez.end(), e254.begin(), e254.end());
  EXPECT_EQ(cobs_enc(z254), ez);
  EXPECT_LE(cobs_enc(run254).size(), cobs_max_encoded_size(254));
  // The non-minimal form (a trailing 0x01 after a final 0xFF block) decodes the same.
  Bytes nonminimal = e254;
  nonminimal.push_back(0x01);
  EXPECT_EQ(cobs_dec(nonminimal), run254);
}

TEST(Cobs, RoundTripsEveryLengthAndZeroPattern) {
  std::mt19937 rng(1234);
  for (size_t n = 0; n <= 1100; ++n) {
    for (int pattern = 0; pattern < 4; ++pattern) {
      Bytes in(n);
      for (size_t i = 0; i < n; ++i) {
        const uint32_t r = rng();
        in[i] = pattern == 0   ? 0
                : pattern == 1 ? static_cast<uint8_t>(r | 1)
                               : static_cast<uint8_t>(r % (pattern == 2 ? 3 : 256));
      }
      const Bytes e = cobs_enc(in);
      ASSERT_LE(e.size(), cobs_max_encoded_size(n));
      for (uint8_t b : e) ASSERT_NE(b, 0);
      ASSERT_EQ(cobs_dec(e), in) << "n=" << n << " pattern=" << pattern;
      // In place.
      Bytes inplace = e;
      const CobsResult r = cobs_decode(view(inplace), ByteSpan(inplace.data(), inplace.size()));
      ASSERT_EQ(r.status, CobsStatus::kOk);
      inplace.resize(r.size);
      ASSERT_EQ(inplace, in);
    }
  }
}

TEST(Cobs, ReportsEachErrorDistinctly) {
  cobs_dec({}, CobsStatus::kTruncated);
  cobs_dec({0x03, 0x11}, CobsStatus::kTruncated);
  cobs_dec({0x03, 0x11, 0x00}, CobsStatus::kZeroInFrame);
  cobs_dec({0x02, 0x11, 0x00, 0x01}, CobsStatus::kZeroInFrame);
  uint8_t small[2];
  const uint8_t enc[] = {0x04, 0x11, 0x22, 0x33};
  EXPECT_EQ(cobs_decode(ConstByteSpan(enc), ByteSpan(small)).status, CobsStatus::kOutputTooSmall);
  const uint8_t data[] = {0x11, 0x22, 0x33};
  uint8_t out3[3];
  EXPECT_EQ(cobs_encode(ConstByteSpan(data), ByteSpan(out3)).status, CobsStatus::kOutputTooSmall);
  uint8_t out4[4];
  EXPECT_EQ(cobs_encode(ConstByteSpan(data), ByteSpan(out4)).status, CobsStatus::kOk);
  EXPECT_EQ(cobs_encode(ConstByteSpan(data), ByteSpan()).status, CobsStatus::kOutputTooSmall);
}

// --- Messages ----------------------------------------------------------------------------------

TEST(SuitLink, EveryMessageRoundTrips) {
  for (const Message& m : sample_messages()) {
    const Bytes w = encode(m);
    ASSERT_GE(w.size(), 2u);
    EXPECT_EQ(w.back(), 0);
    for (size_t i = 0; i + 1 < w.size(); ++i) ASSERT_NE(w[i], 0);
    Message out;
    ASSERT_EQ(decode_cobs_frame(view(w).first(w.size() - 1), out), Status::kOk);
    EXPECT_TRUE(same_message(m, out)) << static_cast<int>(m.type);
    Collector c;
    c.push(w);
    ASSERT_EQ(c.got.size(), 1u);
    EXPECT_TRUE(same_message(m, c.got[0]));
  }
}

TEST(SuitLink, PoseFrameOf23SegmentsIs243BytesOnTheWire) {
  const Bytes w = encode(sample_pose(1, 23));
  EXPECT_EQ(pose_payload_size(23), 233u);
  EXPECT_EQ(w.size(), 243u);
  EXPECT_EQ(wire_frame_size(pose_payload_size(23)), 243u);
  EXPECT_LE(encode(sample_pose(1, kMaxSegments)).size(), kMaxWireFrameSize);
  EXPECT_EQ(kMaxWireFrameSize, 325u);
}

TEST(SuitLink, LayoutIsLittleEndianAsDocumented) {
  Message m;
  m.type = MessageType::kAck;
  m.ack = {0x1234, CommandCode::kStop, AckResult::kBusy};
  const Bytes w = encode(m);
  const Bytes f = cobs_dec(Bytes(w.begin(), w.end() - 1));
  ASSERT_EQ(f.size(), 12u);
  EXPECT_EQ(Bytes(f.begin(), f.begin() + 8),
            (Bytes{kProtocolVersion, 0x11, 0x04, 0x00, 0x34, 0x12, 0x02, 0x02}));
  const uint32_t crc = crc32c(ConstByteSpan(f.data(), 8));
  EXPECT_EQ(f[8] | (f[9] << 8) | (f[10] << 16) | (uint32_t{f[11]} << 24), crc);
}

TEST(SuitLink, Q14KeepsOrientationWithinAHundredthOfADegree) {
  EXPECT_EQ(to_q14(1.0f), kQ14One);
  EXPECT_EQ(to_q14(-1.0f), -kQ14One);
  EXPECT_EQ(to_q14(3.0f), 32767);
  EXPECT_EQ(to_q14(-3.0f), -32768);
  EXPECT_EQ(to_q14(0.0f / 0.0f), 0);
  // Worst case: each component off by half a step; the rotation error is 2 * |dq|.
  const double half_step = 0.5 / 16384.0;
  const double angle_deg = 2.0 * std::sqrt(4.0) * half_step * 180.0 / 3.14159265358979;
  EXPECT_LT(angle_deg, 0.01);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    double q[4];
    double norm = 0;
    for (double& c : q) {
      c = n(rng);
      norm += c * c;
    }
    double r[4];
    double rnorm = 0;
    for (int i = 0; i < 4; ++i) {
      q[i] /= std::sqrt(norm);
      r[i] = from_q14(to_q14(static_cast<float>(q[i])));
      rnorm += r[i] * r[i];
    }
    double diff2 = 0;  // |q - r| = 2 sin(angle / 4) for unit q, r
    for (int i = 0; i < 4; ++i)
      diff2 += (q[i] - r[i] / std::sqrt(rnorm)) * (q[i] - r[i] / std::sqrt(rnorm));
    const double angle = 4.0 * std::asin(std::sqrt(diff2) / 2.0) * 180.0 / 3.14159265358979;
    ASSERT_LT(angle, 0.01);
  }
}

TEST(SuitLink, EncoderRejectsOutOfRangeFieldsAndSmallBuffers) {
  Bytes out(kMaxWireFrameSize);
  const ByteSpan span(out.data(), out.size());
  Message m = sample_pose(1);
  m.pose.segment_count = kMaxSegments + 1;
  EXPECT_EQ(encode_message(m, span).status, Status::kBadField);
  m = sample_pose(1);
  m.pose.flags = 0x80;
  EXPECT_EQ(encode_message(m, span).status, Status::kBadField);
  m = sample_pose(1);
  EXPECT_EQ(encode_message(m, ByteSpan(out.data(), 242)).status, Status::kOutputTooSmall);
  EXPECT_EQ(encode_message(m, ByteSpan(out.data(), 243)).status, Status::kOk);
  Message c;
  c.type = MessageType::kCommand;
  c.command = {1, CommandCode::kSetUncertainty, 3, -1.0f};
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField);
  c.command.value = 1.0f / 0.0f;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField);
  c.command = {1, CommandCode::kSetUncertainty, kMaxSegments, 1.0f};
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField);
  c.command = {1, CommandCode::kRebootToBootloader};  // no magic
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField);
  c.command.code = static_cast<CommandCode>(99);
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField);
  // A joint axis: one named joint, axis 0 or 1, a finite unit vector.
  c.command = Command{};
  c.command.code = CommandCode::kSetJointAxis;
  c.command.segment = 3;
  c.command.vector[0] = 1.0f;
  EXPECT_EQ(encode_message(c, span).status, Status::kOk);
  c.command.vector[0] = 1.01f;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "not unit";
  c.command.vector[0] = 0.0f / 0.0f;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "not finite";
  c.command.vector[0] = 1.0f;
  c.command.axis = 2;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "a joint has two axes";
  c.command.axis = 0;
  c.command.segment = kAllSegments;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "one joint at a time";
  // A mounting: one named segment, a finite unit quaternion.
  c.command = Command{};
  c.command.code = CommandCode::kSetMounting;
  c.command.segment = 4;
  EXPECT_EQ(encode_message(c, span).status, Status::kOk);
  c.command.quaternion[1] = 0.1f;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "not unit";
  c.command.quaternion[1] = 0.0f;
  c.command.segment = kAllSegments;
  EXPECT_EQ(encode_message(c, span).status, Status::kBadField) << "one segment at a time";
  // A facing: finite, within half a turn either way.
  c.command = Command{};
  c.command.code = CommandCode::kSetFacing;
  for (const float ok : {0.0f, -3.14159265f, 3.14159265f, 1.5f})
    EXPECT_EQ((c.command.value = ok, encode_message(c, span).status), Status::kOk) << ok;
  for (const float bad : {3.2f, -4.0f, 1.0f / 0.0f, 0.0f / 0.0f})
    EXPECT_EQ((c.command.value = bad, encode_message(c, span).status), Status::kBadField) << bad;
}

// A calibration chunk holds 1 to 128 bytes of a record of at most 2048, inside it.
TEST(SuitLink, CalibrationChunksStayInsideTheirRecord) {
  Bytes out(kMaxWireFrameSize);
  const ByteSpan span(out.data(), out.size());
  Message m;
  m.type = MessageType::kCalibrationChunk;
  m.calibration.total = 936;
  for (const auto& [offset, size, total, ok] :
       {std::tuple<uint16_t, uint8_t, uint16_t, bool>{0, 128, 936, true},
        {896, 40, 936, true},
        {0, 1, 1, true},
        {0, 0, 936, false},       // no bytes
        {0, 129, 936, false},     // more than a chunk holds
        {900, 40, 936, false},    // past the record's end
        {936, 1, 936, false},     // starts at its end
        {0, 10, 0, false},        // an empty record
        {0, 10, 2049, false}}) {  // larger than any record
    m.calibration.offset = offset;
    m.calibration.size = size;
    m.calibration.total = total;
    EXPECT_EQ(encode_message(m, span).status == Status::kOk, ok) << offset << " " << int(size);
  }
  // The decoder: a payload of the fixed part alone has no bytes; one past the record's end.
  Message got;
  const auto decode = [&got](const Bytes& w) {
    return decode_cobs_frame(ConstByteSpan(w.data(), w.size() - 1), got);
  };
  const uint8_t type = static_cast<uint8_t>(MessageType::kCalibrationChunk);
  EXPECT_EQ(decode(raw_frame(kProtocolVersion, type, 4, {0, 0, 10, 0})), Status::kBadLength);
  EXPECT_EQ(decode(raw_frame(kProtocolVersion, type, 6, {9, 0, 10, 0, 1, 2})), Status::kBadField);
  EXPECT_EQ(decode(raw_frame(kProtocolVersion, type, 6, {8, 0, 10, 0, 1, 2})), Status::kOk);
  EXPECT_EQ(got.calibration.size, 2);
  EXPECT_EQ(got.calibration.bytes[1], 2);
}

// Chunks join into a record in order; a lost one abandons that record, never mixes two.
TEST(CalibrationReassembly, JoinsInOrderAndDropsARecordThatLostAChunk) {
  auto chunk = [](uint16_t offset, uint8_t size, uint16_t total, uint8_t fill) {
    CalibrationChunk c;
    c.offset = offset;
    c.size = size;
    c.total = total;
    std::memset(c.bytes, fill, size);
    return c;
  };
  CalibrationReassembly r;
  EXPECT_FALSE(r.add(chunk(128, 72, 200, 1))) << "no start seen";
  EXPECT_FALSE(r.add(chunk(0, 128, 200, 2)));
  EXPECT_FALSE(r.complete());
  EXPECT_TRUE(r.add(chunk(128, 72, 200, 3)));
  ASSERT_EQ(r.record_size(), 200u);
  EXPECT_EQ(r.record()[0], 2);
  EXPECT_EQ(r.record()[199], 3);
  // The next report loses its middle chunk: abandoned, and the next one is whole again.
  EXPECT_FALSE(r.add(chunk(0, 100, 300, 4)));
  EXPECT_FALSE(r.add(chunk(200, 100, 300, 5)));
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.abandoned(), 1u);
  EXPECT_FALSE(r.add(chunk(0, 100, 300, 6)));
  EXPECT_FALSE(r.add(chunk(100, 100, 250, 7))) << "another total: another record";
  EXPECT_FALSE(r.add(chunk(0, 128, 130, 8)));
  EXPECT_TRUE(r.add(chunk(128, 2, 130, 9)));
  EXPECT_EQ(r.records(), 2u);
  EXPECT_EQ(r.record()[129], 9);
}

// --- Streaming decoder: resynchronisation and errors ---------------------------------------------

TEST(FrameDecoder, SkipsGarbageBeforeAndBetweenFrames) {
  Collector c;
  const Bytes f1 = encode(sample_pose(1)), f2 = encode(sample_pose(2)), f3 = encode(sample_pose(3));
  c.push({0x00, 0x13, 0x37, 0x00, 0x00});  // garbage closed by a 0x00 (as after link start)
  c.push(f1);
  c.push({0xAA, 0x00, 0x55, 0x01, 0x02, 0x00});  // garbage with zeros between frames
  c.push(f2);
  ASSERT_EQ(c.got.size(), 2u);
  EXPECT_EQ(c.got[0].pose.sequence, 1u);
  EXPECT_EQ(c.got[1].pose.sequence, 2u);
  // Garbage with no 0x00 runs into the next frame: that frame is lost, the one after decodes.
  c.push({0x42, 0x43});
  c.push(f3);
  c.push(f1);
  ASSERT_EQ(c.got.size(), 3u);
  EXPECT_EQ(c.got[2].pose.sequence, 1u);
  EXPECT_EQ(c.decoder.stats().frames_ok, 3u);
  EXPECT_EQ(c.decoder.stats().total_errors(), 4u);  // 13 37 | AA | 55 01 02 | 42 43 + f3
}

TEST(FrameDecoder, DeliversFramesSplitAcrossPushesByteByByte) {
  Collector c;
  Bytes stream;
  for (const Message& m : sample_messages()) {
    const Bytes w = encode(m);
    stream.insert(stream.end(), w.begin(), w.end());
  }
  for (uint8_t b : stream) c.push({b});
  const auto all = sample_messages();
  ASSERT_EQ(c.got.size(), all.size());
  for (size_t i = 0; i < all.size(); ++i) EXPECT_TRUE(same_message(all[i], c.got[i]));
  EXPECT_EQ(c.decoder.stats().bytes_received, stream.size());
}

// Each bad frame gives its own status, is counted once, and the next good frame still decodes.
TEST(FrameDecoder, EachFaultHasItsOwnErrorAndTheDecoderContinues) {
  const Bytes good = encode(sample_pose(42));
  Bytes pose_payload;
  {
    const Bytes f = cobs_dec(Bytes(good.begin(), good.end() - 1));
    pose_payload.assign(f.begin() + kHeaderSize, f.end() - kCrcSize);
  }
  Bytes truncated(good.begin(), good.end() - 6);  // lost bytes at the end of the last block
  truncated.push_back(0);
  Bytes flipped = good;
  flipped[100] ^= 0x10;  // a data byte (not a code byte) of the first block: CRC error
  Bytes too_long(kMaxEncodedFrameSize + 10, 0x07);
  too_long.push_back(0);
  const Bytes tiny = {0x03, 0x01, 0x02, 0x00};  // 2 bytes: no room for header and CRC
  const auto n = static_cast<uint16_t>(pose_payload.size());
  Bytes short_payload(pose_payload.begin(), pose_payload.end() - 9);  // count says 23, 22 sent
  struct Case {
    const char* name;
    Bytes frame;
    Status expected;
  };
  const Case cases[] = {
      {"truncated", truncated, Status::kCobsTruncated},
      {"flipped bit", flipped, Status::kBadCrc},
      {"length field", raw_frame(kProtocolVersion, 0x02, n + 1, pose_payload), Status::kBadLength},
      {"pose count", raw_frame(kProtocolVersion, 0x02, n - 9, short_payload), Status::kBadLength},
      {"unknown type", raw_frame(kProtocolVersion, 0x7E, n, pose_payload), Status::kUnknownType},
      {"version", raw_frame(kProtocolVersion + 1, 0x02, n, pose_payload),
       Status::kUnsupportedVersion},
      {"too long", too_long, Status::kFrameTooLong},
      {"too short", tiny, Status::kFrameTooShort},
      {"bad field", raw_frame(kProtocolVersion, 0x11, 4, {1, 0, 99, 0}), Status::kBadField},
      {"bad crc raw", raw_frame(kProtocolVersion, 0x02, n, pose_payload, false), Status::kBadCrc},
  };
  Collector c;
  uint32_t expected_errors = 0;
  for (const Case& k : cases) {
    const uint32_t before = c.decoder.stats().error_count(k.expected);
    c.push(k.frame);
    EXPECT_EQ(c.decoder.last_error(), k.expected)
        << k.name << ": " << to_string(k.expected) << " vs " << to_string(c.decoder.last_error());
    EXPECT_EQ(c.decoder.stats().error_count(k.expected), before + 1) << k.name;
    EXPECT_EQ(c.decoder.stats().total_errors(), ++expected_errors) << k.name;
    const size_t got = c.got.size();
    c.push(good);
    ASSERT_EQ(c.got.size(), got + 1) << "no recovery after " << k.name;
    EXPECT_EQ(c.got.back().pose.sequence, 42u);
  }
  // The pure decoder agrees, and a zero inside a frame is its own error.
  Message out;
  const Bytes zero_inside = {0x05, 0x01, 0x00, 0x02, 0x03};
  EXPECT_EQ(decode_cobs_frame(view(zero_inside), out), Status::kCobsZeroInFrame);
}

TEST(FrameDecoder, RandomBytesNeverCrashAndGoodFramesStillDecodeAfterward) {
  std::mt19937 rng(20240601);
  Collector c;
  Bytes noise(100000);
  for (uint8_t& b : noise) {
    const uint32_t r = rng();
    b = (r & 0x3F) == 0 ? 0 : static_cast<uint8_t>(r >> 8);  // zeros now and then: many frames
  }
  size_t i = 0;
  while (i < noise.size()) {
    const size_t len = std::min<size_t>(1 + rng() % 700, noise.size() - i);
    c.push(Bytes(noise.begin() + i, noise.begin() + i + len));
    i += len;
  }
  Bytes allzero(100000);
  for (uint8_t& b : allzero) b = static_cast<uint8_t>(rng() | 1);  // no delimiter at all
  c.push(allzero);
  EXPECT_GT(c.decoder.stats().total_errors(), 100u);
  const size_t accepted = c.got.size();  // a random frame passing CRC-32C: ~2^-32 each
  EXPECT_EQ(accepted, 0u);
  c.push({0x00});
  c.push(encode(sample_pose(5)));
  ASSERT_EQ(c.got.size(), accepted + 1);
  EXPECT_EQ(c.got.back().pose.sequence, 5u);
  // Mutated good frames through the pure decoder: random bit flips, cuts and insertions.
  const Bytes good = encode(sample_pose(6));
  for (int k = 0; k < 20000; ++k) {
    Bytes f(good.begin(), good.end() - 1);
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !f.empty(); ++e) {
      const size_t at = rng() % f.size();
      switch (rng() % 3) {
        case 0:
          f[at] ^= static_cast<uint8_t>(1u << (rng() % 8));
          break;
        case 1:
          f.erase(f.begin() + at);
          break;
        default:
          f.insert(f.begin() + at, static_cast<uint8_t>(rng()));
      }
    }
    Message out;
    const Status s = decode_cobs_frame(view(f), out);
    if (s == Status::kOk) ASSERT_EQ(out.pose.sequence, 6u);  // an edit that cancelled out
  }
}

// Found by fuzz_suit_link_stream (tests/fuzz): 323 bytes of complete COBS blocks (decoding to 323
// bytes, one more than a frame can hold) and then a code byte that announces bytes that never
// come. COBS framing is checked first (suit_link.hpp), so both decoders must call it truncated;
// decode_cobs_frame used to run out of its 322-byte buffer first and say kFrameTooLong.
TEST(FrameDecoder, PureAndStreamingDecodersAgreeOnATruncatedOverlongFrame) {
  Bytes piece;
  for (int block = 0; block < 4; ++block) {
    piece.push_back(0x41);  // 64 data bytes and an implied zero
    piece.insert(piece.end(), 64, 0x5A);
  }
  piece.push_back(0x3F);  // 62 data bytes and an implied zero
  piece.insert(piece.end(), 62, 0x5A);
  piece.push_back(0x05);  // announces 4 bytes; none follow
  ASSERT_EQ(piece.size(), kMaxEncodedFrameSize);
  Message out;
  EXPECT_EQ(decode_cobs_frame(view(piece), out), Status::kCobsTruncated);
  Collector c;
  Bytes wire = piece;
  wire.push_back(0);
  c.push(wire);
  EXPECT_EQ(c.decoder.last_error(), Status::kCobsTruncated);
  EXPECT_EQ(c.decoder.stats().error_count(Status::kCobsTruncated), 1u);
}

}  // namespace
}  // namespace suitkf::protocol
