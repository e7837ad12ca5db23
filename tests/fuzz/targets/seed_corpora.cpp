// Writes the seed corpus of every fuzz target, from the encoders and the golden vectors of
// tests/drivers/*_test.cpp, into OUT_DIR/<target>/ (the build tree; nothing binary is
// committed). Usage: fuzz_seed_corpora OUT_DIR. Exit 0 on success, 1 if a file cannot be written
// or an encoder refuses a seed.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "can_records.hpp"
#include "seed_writer.hpp"
#include "suit_link_samples.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/protocol/suit_link.hpp"
#include "suitkf/sensors/bno08x_rvc.hpp"
#include "suitkf/sensors/suit_can.hpp"
#include "suitkf/sensors/xbus.hpp"
#include "suitkf/sensors/xsens_can.hpp"

namespace {

namespace fs = std::filesystem;
using namespace suitkf;
using Bytes = std::vector<uint8_t>;

using fuzz::Corpus;
using fuzz::fail;
using fuzz::g_ok;

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// ---- suit link

Bytes wire_frame(const protocol::Message& m) {
  Bytes out(protocol::kMaxWireFrameSize);
  const protocol::EncodeResult e =
      protocol::encode_message(m, protocol::ByteSpan(out.data(), out.size()));
  if (e.status != protocol::Status::kOk) fail("encode_message refused a seed");
  out.resize(e.size);
  return out;
}

Bytes cobs_decoded(const Bytes& wire) {
  Bytes out(wire.size());
  const protocol::CobsResult c =
      protocol::cobs_decode(protocol::ConstByteSpan(wire.data(), wire.size() - 1),
                            protocol::ByteSpan(out.data(), out.size()));
  if (c.status != protocol::CobsStatus::kOk) fail("cobs_decode refused a seed");
  out.resize(c.size);
  return out;
}

void link_corpora(const fs::path& root) {
  Corpus cobs(root, "cobs");
  Corpus frame(root, "suit_link_frame");
  Corpus stream(root, "suit_link_stream");
  // The reference examples of Cheshire and Baker, and runs around the 254-byte block size.
  const Bytes examples[] = {{0x00},
                            {0x00, 0x00},
                            {0x11, 0x22, 0x00, 0x33},
                            {0x11, 0x22, 0x33, 0x44},
                            {0x11, 0x00, 0x00, 0x00}};
  for (const Bytes& e : examples) cobs.add(e);
  for (size_t n : {253, 254, 255}) {
    Bytes run(n);
    for (size_t i = 0; i < n; ++i) run[i] = static_cast<uint8_t>(1 + i % 255);
    cobs.add(run);
  }
  Bytes all;
  for (const protocol::Message& m : test_support::sample_messages()) {
    const Bytes w = wire_frame(m);
    cobs.add(Bytes(w.begin(), w.end() - 1));
    const Bytes f = cobs_decoded(w);
    for (uint8_t mode : {0, 3}) frame.add(cat({{mode}, f}));
    all.insert(all.end(), w.begin(), w.end());
  }
  stream.add_stream(all);
  // Garbage with and without zeros before a frame, and an over-long run.
  const Bytes pose = wire_frame(test_support::pose_message(1, 23));
  stream.add_stream(
      cat({{0x13, 0x37, 0x00, 0xAA, 0x00, 0x55, 0x01, 0x02}, pose, {0x42, 0x43}, pose}));
  stream.add_stream(cat({Bytes(protocol::kMaxEncodedFrameSize + 3, 0x07), {0x00}, pose}));
}

// ---- CAN

void unit_quaternion(float angle, float q[4]) {
  const float axis[3] = {0.48f, -0.6f, 0.64f};  // unit
  q[0] = std::cos(angle / 2);
  for (int i = 0; i < 3; ++i) q[i + 1] = std::sin(angle / 2) * axis[i];
}

void can_corpora(const fs::path& root) {
  using namespace sensors;
  Corpus suit(root, "suit_can");
  Bytes records;
  CanFrame f;
  for (uint8_t counter : {0, 1, 255}) {
    if (suit_can::encode_sync(counter, &f) != DecodeStatus::kOk) fail("encode_sync");
    fuzz::append_can_record(f, records);
  }
  for (uint8_t node : {1, 23, 127}) {
    float q[4];
    unit_quaternion(0.3f * node, q);
    if (suit_can::encode_orientation(node, q, &f) != DecodeStatus::kOk) fail("encode_orientation");
    fuzz::append_can_record(f, records);
    if (suit_can::encode_heartbeat(node, suit_can::NodeState::kOperational, &f) !=
        DecodeStatus::kOk)
      fail("encode_heartbeat");
    fuzz::append_can_record(f, records);
    if (suit_can::encode_error(node, suit_can::NodeError::kBrownout, 33, &f) != DecodeStatus::kOk)
      fail("encode_error");
    fuzz::append_can_record(f, records);
  }
  suit.add(records);

  Corpus xsens(root, "xsens_can");
  Bytes group;
  for (uint32_t k = 0; k < 3; ++k) {
    CanFrame t;
    t.id = xsens_can::Ids{}.sample_time;
    t.dlc = xsens_can::kSampleTimeDlc;
    sensors::detail::store_be32(t.data, 4562336 + k);
    fuzz::append_can_record(t, group);
    float q[4];
    unit_quaternion(1.1f * k, q);
    if (xsens_can::encode_quaternion(q, &f) != DecodeStatus::kOk) fail("encode_quaternion");
    fuzz::append_can_record(f, group);
    CanFrame r;
    r.id = xsens_can::Ids{}.rate_of_turn;
    r.dlc = xsens_can::kRateDlc;
    sensors::detail::store_be16(r.data, static_cast<uint16_t>(-256));  // -0.5 rad/s
    fuzz::append_can_record(r, group);
  }
  CanFrame err;
  err.id = xsens_can::Ids{}.error;
  err.dlc = 1;
  err.data[0] = 0x01;  // output buffer overflow (mtidocs)
  fuzz::append_can_record(err, group);
  xsens.add(cat({{0x00}, group}));
  // The same with the default ids spelled out, as a custom configuration.
  const xsens_can::Ids d;
  Bytes ids;
  for (uint32_t id : {d.error, d.sample_time, d.quaternion, d.rate_of_turn}) {
    ids.push_back(static_cast<uint8_t>(id));
    ids.push_back(static_cast<uint8_t>(id >> 8));
  }
  xsens.add(cat({{0x01}, ids, group}));
}

// ---- serial sensors

void serial_corpora(const fs::path& root) {
  using namespace sensors;
  Corpus xbus_c(root, "xbus");
  // mtidocs.movella.com "MT low level communication protocol example" (no quaternion in it).
  const Bytes mtidocs = {0xFA, 0xFF, 0x36, 0x31, 0x10, 0x20, 0x02, 0xDF, 0xC5, 0x10, 0x60,
                         0x04, 0x00, 0x45, 0x9D, 0xA0, 0x40, 0x20, 0x0C, 0xBE, 0xDC, 0x9A,
                         0xFA, 0x3F, 0x54, 0x9F, 0x37, 0x41, 0x1C, 0xBB, 0x70, 0x80, 0x20,
                         0x0C, 0xBB, 0xAA, 0x5C, 0x80, 0x3B, 0x8C, 0x55, 0x01, 0xBB, 0x81,
                         0x33, 0x00, 0xE0, 0x20, 0x04, 0x00, 0x00, 0x00, 0x81, 0x45};
  Bytes samples;
  for (int k = 0; k < 3; ++k) {
    OrientationSample s;
    unit_quaternion(0.7f * k, s.q_wxyz);
    s.has_rate = k != 1;
    s.rate_rad_s[0] = 0.1f * k;
    s.rate_rad_s[1] = -2.5f;
    s.rate_rad_s[2] = 3.0f;
    s.has_timestamp = k != 2;
    s.timestamp_us = 123456700u + 100u * k;
    uint8_t buf[64];
    const xbus::EncodeResult e = xbus::encode_mtdata2(s, buf, sizeof buf, k == 1);
    if (e.status != DecodeStatus::kOk) fail("encode_mtdata2");
    samples.insert(samples.end(), buf, buf + e.size);
  }
  xbus_c.add_stream(mtidocs);
  xbus_c.add_stream(samples);
  xbus_c.add_stream(cat({{0x00, 0xFA, 0x12, 0xFA, 0xFF, 0xFA, 0x33}, mtidocs, samples}));

  Corpus rvc(root, "bno08x_rvc");
  // BNO080 datasheet (1000-3927) 1.3.5.2: index 222, yaw 0.01, pitch -1.10, roll 20.85 deg.
  const Bytes datasheet = {0xAA, 0xAA, 0xDE, 0x01, 0x00, 0x92, 0xFF, 0x25, 0x08, 0x8D,
                           0xFE, 0xEC, 0xFF, 0xD1, 0x03, 0x00, 0x00, 0x00, 0xE7};
  Bytes frames;
  for (int k = 0; k < 3; ++k) {
    bno08x_rvc::Frame f;
    f.index = static_cast<uint8_t>(0xA9 + k);  // 0xAA inside a frame
    f.yaw_cdeg = static_cast<int16_t>(-18000 + 17000 * k);
    f.pitch_cdeg = static_cast<int16_t>(9000 - 4000 * k);
    f.roll_cdeg = static_cast<int16_t>(1234 * k);
    f.accel_mg[2] = 981;
    uint8_t buf[bno08x_rvc::kFrameSize];
    if (bno08x_rvc::encode_frame(f, buf, sizeof buf) != DecodeStatus::kOk) fail("encode_frame");
    frames.insert(frames.end(), buf, buf + sizeof buf);
  }
  rvc.add_stream(datasheet);
  rvc.add_stream(frames);
  rvc.add_stream(cat({{0x01, 0xAA, 0x02, 0xAA}, datasheet, {0xAA}, frames}));
}

}  // namespace

// ---- the stored calibration: records of 1, 5 and 23 segments
void calibration_corpora(const fs::path& root) {
  Corpus corpus(root, "calibration_record");
  for (const int count : {1, 5, 23}) {
    firmware::CalibrationRecord r;
    r.topology_hash = 0x5EEDu + uint32_t(count);
    r.count = static_cast<uint8_t>(count);
    for (int i = 0; i < count; ++i) {
      r.mounting[i][0] = std::cos(0.2f * float(i));
      r.mounting[i][3] = std::sin(0.2f * float(i));
      if (i % 2) r.axes[i][0][0] = 1.0f;
    }
    Bytes bytes(firmware::kMaxCalibrationRecordSize);
    bytes.resize(firmware::encode_calibration(r, protocol::ByteSpan(bytes.data(), bytes.size())));
    if (bytes.empty()) fail("encode_calibration refused a seed");
    corpus.add(bytes);
  }
}

int main(int argc, char** argv) {
  suitkf::fuzz::g_program = "fuzz_seed_corpora";
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_corpora OUT_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  link_corpora(root);
  can_corpora(root);
  serial_corpora(root);
  calibration_corpora(root);
  return g_ok ? 0 : 1;
}
