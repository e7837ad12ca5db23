// Faults on the sensor bus into the real Cortex-M4F image in QEMU (mps2-an386): the real suit
// recording's Xbus stream with garbage bytes between messages, messages cut short, and sensors
// silent for 100 ms (one segment, a whole leg). The image must produce every frame (contiguous
// sequence numbers, its rate kept), flag exactly the hit segments stale in those instants, leave
// the others fresh and where the clean run has them, and count the bad messages in its
// diagnostics; its frames equal the host build's on the same bytes, so the host build's runs
// below speak for the image. Every sensor silent cannot go into the QEMU image: its test build
// ends the run when no sensor byte is read for two frames (boards/common/board_main.hpp), and a
// silent bus is exactly that. Then, one dropout at a time on the host build (one segment, a leg,
// every sensor): flagged while it lasts, and how far the segments are off the clean run one
// second after it, measured (the goal, within a degree, is not met: docs/reliability.md).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "host_run/host_loop_run.hpp"
#include "host_run/suit_stream.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/protocol/pose_angle.hpp"
#include "suitkf/simrun/qemu_process.hpp"

namespace suitkf::reliability {
namespace {

constexpr int kFrames = 160;
constexpr int kFirstRow = 1000;
constexpr const char* kRecording = SUITKF_DATA_DIR "/suit/qmt_fullbody_16imu_100hz.csv";

// What the faulty stream did to each row's messages.
struct Damage {
  bool hit[kFrames][boards::kSuitSegments] = {};    // dropped or cut: must be stale
  bool maybe[kFrames][boards::kSuitSegments] = {};  // may be stale (after garbage or a cut)
  int truncated = 0;
  int garbage_bytes = 0;
};

struct Message {
  size_t begin, size;
  int row, segment;
};

// The clean stream cut into its MTData2 messages (0xFA BID MID LEN payload checksum).
std::vector<Message> split(const std::vector<uint8_t>& bytes, int sensors_per_row) {
  std::vector<Message> out;
  int segment_of_bid[64] = {};
  for (int s = 0; s < boards::kSuitSegments; ++s) segment_of_bid[boards::kSuitSensorIds[s]] = s;
  for (size_t p = 0; p + 4 < bytes.size();) {
    const size_t size = 5u + bytes[p + 3];
    out.push_back({p, size, static_cast<int>(out.size()) / sensors_per_row,
                   segment_of_bid[bytes[p + 1] & 63]});
    p += size;
  }
  return out;
}

bool in(int row, int from, int to) { return row >= from && row < to; }

// Rows 10..19 garbage before every third message, 25..34 every fourth message cut short,
// 45..54 RightForeArm silent, 60..69 the left leg silent.
std::vector<uint8_t> faulty_stream(const std::vector<uint8_t>& clean,
                                   const std::vector<Message>& msgs, Damage* d) {
  std::mt19937 rng(20261218);
  std::vector<uint8_t> out;
  for (size_t i = 0; i < msgs.size(); ++i) {
    const Message& m = msgs[i];
    const int seg = m.segment;
    const bool left_leg = seg == 19 || seg == 20 || seg == 21;
    if (in(m.row, 45, 55) && seg == 9) {
      d->hit[m.row][seg] = true;
      continue;
    }
    if (in(m.row, 60, 70) && left_leg) {
      d->hit[m.row][seg] = true;
      continue;
    }
    size_t keep = m.size;
    if (in(m.row, 10, 20) && i % 3 == 0) {
      const int n = 1 + static_cast<int>(rng() % 60);
      for (int k = 0; k < n; ++k) {
        const uint32_t x = rng();
        out.push_back(x % 6 == 0 ? 0xFA : static_cast<uint8_t>(x >> 8));
      }
      d->garbage_bytes += n;
      d->maybe[m.row][seg] = true;
    }
    if (in(m.row, 25, 35) && i % 4 == 0) {
      keep = 1 + rng() % (m.size - 2);
      d->hit[m.row][seg] = true;
      ++d->truncated;
      if (i + 1 < msgs.size()) d->maybe[msgs[i + 1].row][msgs[i + 1].segment] = true;
    }
    out.insert(out.end(), clean.begin() + m.begin, clean.begin() + m.begin + keep);
  }
  return out;
}

bool sensed(int seg) { return boards::kSuitSensorIds[seg] != 0 && seg != 7 && seg != 11; }

firmware_test::SuitStream clean_stream(int frames) {
  firmware_test::SuitStream s;
  firmware_test::SuitStreamOptions o;
  o.first_row = kFirstRow;
  o.frames = frames;
  std::string error;
  EXPECT_TRUE(firmware_test::make_suit_stream(kRecording, o, &s, &error)) << error;
  return s;
}

TEST(SensorFaultsQemu, TheImageKeepsEveryFrameFlagsTheHitSegmentsAndCountsTheBadMessages) {
  const firmware_test::SuitStream clean = clean_stream(kFrames);
  ASSERT_EQ(clean.sensors_per_frame, 15);
  const std::vector<Message> msgs = split(clean.bytes, clean.sensors_per_frame);
  ASSERT_EQ(msgs.size(), static_cast<size_t>(kFrames * clean.sensors_per_frame));
  static Damage damage;
  const std::vector<uint8_t> bytes = faulty_stream(clean.bytes, msgs, &damage);

  char work[] = "/tmp/suitkf-faultq-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  simrun::QemuRun q;
  q.machine = "mps2-an386";
  q.elf = SUITKF_IMAGE;
  q.work_dir = work;
  q.timeout_s = 100;
  q.console_path = std::string(work) + "/console.txt";
  q.sensor_bytes = bytes;
  q.sensor_bytes.insert(q.sensor_bytes.end(), firmware::kEndOfInput,
                        firmware::kEndOfInput + firmware::kEndOfInputSize);
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  start.token = 0x5354;
  uint8_t wire[protocol::kMaxWireFrameSize];
  const protocol::EncodeResult e = protocol::encode_payload(start, protocol::ByteSpan(wire));
  q.host_bytes.assign(wire, wire + e.size);
  const simrun::QemuResult r = simrun::run_qemu(q);
  ::unlink(q.console_path.c_str());
  ::unlink((std::string(work) + "/sensors.sock").c_str());
  ::unlink((std::string(work) + "/host.sock").c_str());
  ::rmdir(work);
  ASSERT_TRUE(r.started && r.error.empty()) << r.error;
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_FALSE(r.timed_out);

  protocol::FrameDecoder decoder;
  std::vector<protocol::PoseFrame> poses;
  std::vector<protocol::Diagnostics> diags;
  decoder.push(protocol::ConstByteSpan(r.host_output.data(), r.host_output.size()),
               [&](const protocol::Message& m) {
                 if (m.type == protocol::MessageType::kPoseFrame) poses.push_back(m.pose);
                 if (m.type == protocol::MessageType::kDiagnostics) diags.push_back(m.diagnostics);
               });
  EXPECT_EQ(decoder.stats().total_errors(), 0u);
  // Every frame, in order: the bytes were bad, the loop kept its grid.
  ASSERT_GE(poses.size(), static_cast<size_t>(kFrames));
  for (int f = 0; f < kFrames; ++f) ASSERT_EQ(poses[f].sequence, static_cast<uint32_t>(f));
  for (int f = 1; f < kFrames; ++f) {
    EXPECT_EQ(poses[f].timestamp_us - poses[f - 1].timestamp_us, 10000u) << "frame " << f;
  }

  const auto host_faulty = firmware_test::run_host_loop<float>(bytes, kFrames);
  const auto host_clean = firmware_test::run_host_loop<float>(clean.bytes, kFrames);
  ASSERT_EQ(host_faulty.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(host_clean.size(), static_cast<size_t>(kFrames));
  double image_vs_host = 0, untouched_vs_clean = 0;
  int stale_seen = 0, maybe_stale = 0;
  bool ever_hit[boards::kSuitSegments] = {};
  int first_differing = -1;
  auto fresh_now = [&](int f, int s) {
    return poses[f].segments[s].status == protocol::SegmentStatus::kFresh;
  };
  for (int f = 0; f < kFrames; ++f) {
    for (int s = 0; s < boards::kSuitSegments; ++s) {
      const protocol::SegmentPose& got = poses[f].segments[s];
      const double dh = protocol::segment_angle_deg(got, host_faulty[f].segments[s]);
      if (dh > 0.01 && first_differing < 0) first_differing = f;
      image_vs_host = std::max(image_vs_host, dh);
      EXPECT_EQ(got.status, host_faulty[f].segments[s].status) << "frame " << f << " seg " << s;
      if (!sensed(s)) continue;
      ever_hit[s] = ever_hit[s] || damage.hit[f][s] || (damage.maybe[f][s] && !fresh_now(f, s));
      const bool fresh = got.status == protocol::SegmentStatus::kFresh;
      if (damage.hit[f][s]) {
        EXPECT_FALSE(fresh) << "frame " << f << " segment " << s << " was hit but is fresh";
        stale_seen += !fresh;
      } else if (damage.maybe[f][s]) {
        maybe_stale += !fresh;
      } else {
        EXPECT_TRUE(fresh) << "frame " << f << " segment " << s << " was not hit but is stale";
      }
      // Through the byte-level faults (rows 0..39), a segment whose samples all came sits where
      // the clean run has it.
      if (in(f, 0, 40) && !ever_hit[s]) {
        untouched_vs_clean = std::max(untouched_vs_clean,
                                      protocol::segment_angle_deg(got, host_clean[f].segments[s]));
      }
    }
  }
  std::printf(
      "image: %zu frames, QEMU %.1f s wall; %d hit segment-frames all flagged, %d of the "
      "maybe-hit ones stale; %d garbage bytes, %d messages cut; image vs host build max %.4f deg; "
      "segments never hit vs the clean run (rows 0..39) max %.3f deg\n",
      poses.size(), r.wall_s, stale_seen, maybe_stale, damage.garbage_bytes, damage.truncated,
      image_vs_host, untouched_vs_clean);
  EXPECT_LT(image_vs_host, 0.01) << "first at frame " << first_differing;
  // Measured 1.17 deg: the joint constraints couple a segment to its neighbours that lost
  // samples.
  EXPECT_LT(untouched_vs_clean, 2.0);
  // The diagnostics (every 100 frames) count the lost samples: at least the cut messages, and
  // the stale segment-frames of the first 100 frames (the two shoulders have no sensor data).
  ASSERT_FALSE(diags.empty());
  const protocol::Diagnostics& d = diags.front();
  std::printf("diagnostics at frame 100: %.2f Hz, dropped %u, stale %u\n",
              d.frame_rate_hz_x100 / 100.0, d.dropped_samples, d.stale_samples);
  EXPECT_GE(d.dropped_samples, static_cast<uint32_t>(damage.truncated));
  int stale_100 = 0;
  for (int f = 0; f < 100; ++f) {
    for (int s = 0; s < boards::kSuitSegments; ++s) {
      stale_100 += boards::kSuitSensorIds[s] != 0 &&
                   poses[f].segments[s].status != protocol::SegmentStatus::kFresh;
    }
  }
  EXPECT_EQ(d.stale_samples, static_cast<uint32_t>(stale_100));
  EXPECT_NEAR(d.frame_rate_hz_x100 / 100.0, 100.0, 1.0);
}

// One dropout at a time (the host build, which the image equals on the same bytes), the joint
// constraints at weight 0 and at the boards' weight 1: the silent segments are predicted and
// flagged, and how far the segments are off the clean run during it and one second after.
struct DropoutOutcome {
  double during_deg = 0, after_1s_deg = 0, recovered_s = -1;
};

DropoutOutcome run_dropout(const std::vector<int>& segments, float constraint_weight) {
  constexpr int kRows = 170, kFrom = 50, kTo = 60;  // 100 ms
  const firmware_test::SuitStream clean = clean_stream(kRows);
  const std::vector<Message> msgs = split(clean.bytes, clean.sensors_per_frame);
  std::vector<protocol::Command> before;
  protocol::Command w;
  w.code = protocol::CommandCode::kSetConstraintWeight;
  w.segment = protocol::kAllSegments;
  w.value = constraint_weight;
  before.push_back(w);
  const auto host_clean = firmware_test::run_host_loop<float>(clean.bytes, kRows, before);
  auto hit_segment = [&](int seg) {
    return segments.empty() ? sensed(seg)
                            : std::find(segments.begin(), segments.end(), seg) != segments.end();
  };
  std::vector<uint8_t> bytes;
  for (const Message& m : msgs) {
    if (in(m.row, kFrom, kTo) && hit_segment(m.segment)) continue;
    bytes.insert(bytes.end(), clean.bytes.begin() + m.begin,
                 clean.bytes.begin() + m.begin + m.size);
  }
  const auto hit = firmware_test::run_host_loop<float>(bytes, kRows, before);
  DropoutOutcome out;
  EXPECT_EQ(hit.size(), static_cast<size_t>(kRows));
  if (hit.size() != static_cast<size_t>(kRows)) return out;
  int last_bad = kTo - 1;
  for (int f = kFrom; f < kRows; ++f) {
    double worst = 0;
    for (int s = 0; s < boards::kSuitSegments; ++s) {
      worst = std::max(worst,
                       protocol::segment_angle_deg(hit[f].segments[s], host_clean[f].segments[s]));
      if (in(f, kFrom, kTo) && hit_segment(s)) {
        EXPECT_NE(hit[f].segments[s].status, protocol::SegmentStatus::kFresh) << "frame " << f;
      }
    }
    out.during_deg = std::max(out.during_deg, worst);
    if (f >= kTo + 100) out.after_1s_deg = std::max(out.after_1s_deg, worst);
    if (f >= kTo && worst >= 1.0) last_bad = f;
  }
  out.recovered_s = last_bad < kRows - 1 ? (last_bad + 1 - kTo) / 100.0 : -1;
  return out;
}

TEST(SensorFaultsQemu, EachDropoutIsFlaggedAndItsRecoveryMeasured) {
  struct Case {
    const char* name;
    std::vector<int> segments;
  };
  const Case cases[] = {{"one segment (RightForeArm)", {9}},
                        {"a whole limb (the left leg)", {19, 20, 21}},
                        {"every sensor", {}}};
  for (const Case& c : cases) {
    for (float weight : {0.0f, 1.0f}) {
      const DropoutOutcome o = run_dropout(c.segments, weight);
      std::printf(
          "dropout of %s for 100 ms, constraint weight %.0f: largest error %.2f deg, "
          "within 1 deg %.2f s after it ended (-1: not within the run), %.3f deg at "
          "most from 1 s on\n",
          c.name, weight, o.during_deg, o.recovered_s, o.after_1s_deg);
      // Measured on this recording (docs/reliability.md): at weight 0 within 2.5 deg one second
      // on, at the boards' weight 1 within 30 deg. Bounded so that a regression shows.
      EXPECT_LT(o.after_1s_deg, weight == 0.0f ? 4.0 : 40.0) << c.name;
      EXPECT_LT(o.during_deg, 60.0) << c.name;
    }
  }
}

}  // namespace
}  // namespace suitkf::reliability
