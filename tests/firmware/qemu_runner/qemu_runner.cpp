// firmware_qemu_runner: runs an MCU board image in qemu-system-arm on the real suit recording and
// compares its pose frames with the host build of the same device loop on the same bytes.
//
//   firmware_qemu_runner --machine mps2-an386 [--board NAME] --elf suitkf-mps2-an386.elf --scalar
//   float
//                        --data data/suit/qmt_fullbody_16imu_100hz.csv [--frames 300]
//                        [--first-row R] [--work DIR] [--timeout-s 60] [--constraint-weight W]
//                        [--host-delay-ms D]
//
// The input: rows [R, R+frames) of the 16-IMU recording as Xbus MTData2 messages, one per sensor
// and row, on the image's sensor UART (host_run/suit_stream.hpp); the host sends Start on the
// host-link UART, followed by SetConstraintWeight(all segments, W) if --constraint-weight is
// given (both are served at the first frame boundary, before any sampling). The output: the
// suit-link frames the image sends back, decoded with the FrameDecoder. Checks, each a failure on
// its own:
//   - QEMU exits 0 (the image ends itself through semihosting when its input ends), a hello with
//     the board's name arrives and Start is acked kOk;
//   - frames 0..frames-1 are all there and their segment statuses equal the host run's;
//   - float images: every segment's orientation within kFloatToleranceDeg of the host float run;
//   - fixed-point images: identical (to the Q14 bit) to the host Fixed32 run, and within
//     kFixedVsDoubleRmsDeg RMS of the host double run.
// Exit status: 0 all checks pass, 1 a check failed, 2 bad usage or unreadable input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "host_run/host_loop_run.hpp"
#include "host_run/suit_stream.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/protocol/pose_angle.hpp"
#include "suitkf/simrun/qemu_process.hpp"

namespace suitkf::firmware_test {
namespace {

using simrun::QemuResult;
using simrun::QemuRun;
using simrun::run_qemu;

// Float on the M4F against float on the host: the same C++ under -std=c++17 (no FMA contraction
// by default: GCC's -ffp-contract=off in ISO mode) differs only where newlib's and glibc's sqrtf,
// sinf, cosf or atan2f round differently, by an ulp (1e-7 rad) now and then, fed through a stable
// filter. The Q14 output quantises each side to 0.007 deg (suit_link.hpp). 0.01 deg is above both
// and a hundred times below the filter's own error (about a degree).
constexpr double kFloatToleranceDeg = 0.01;
// Fixed point against double: the estimator's own bound for Fixed32 on a real clip
// (SkeletonFilter.FixedPointMatchesDoubleOnARealClip, 0.5 deg RMS; docs/results.md). It holds on
// this recording with the joint constraints at weight 0 (measured: 0.15 deg RMS, 1.0 deg max
// over 300 frames); at weight 1 the recording's unknown mountings put its joint angles outside
// the anatomical ranges and Fixed32 then departs from double by 14 deg RMS (an estimator
// matter, docs/firmware.md), so the M3 test sends --constraint-weight 0.
constexpr double kFixedVsDoubleRmsDeg = 0.5;

struct Args {
  std::string machine, board, elf, scalar, data, work = ".", qemu = "qemu-system-arm";
  int frames = 300, first_row = 0, timeout_s = 60, host_delay_ms = 0;
  float constraint_weight = -1;  // < 0: leave the board's default
};

bool parse(int argc, char** argv, Args* a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--machine")
      a->machine = v;
    else if (k == "--board")
      a->board = v;
    else if (k == "--elf")
      a->elf = v;
    else if (k == "--scalar")
      a->scalar = v;
    else if (k == "--data")
      a->data = v;
    else if (k == "--work")
      a->work = v;
    else if (k == "--qemu")
      a->qemu = v;
    else if (k == "--frames")
      a->frames = std::atoi(v.c_str());
    else if (k == "--first-row")
      a->first_row = std::atoi(v.c_str());
    else if (k == "--timeout-s")
      a->timeout_s = std::atoi(v.c_str());
    else if (k == "--host-delay-ms")
      a->host_delay_ms = std::atoi(v.c_str());
    else if (k == "--constraint-weight")
      a->constraint_weight = std::strtof(v.c_str(), nullptr);
    else
      return false;
  }
  if (a->board.empty()) a->board = a->machine;
  return argc % 2 == 1 && !a->machine.empty() && !a->elf.empty() && !a->data.empty() &&
         (a->scalar == "float" || a->scalar == "fixed") && a->frames > 0;
}

struct Comparison {
  double max_deg = 0, rms_deg = 0;
  int status_mismatches = 0, bit_mismatches = 0;
  double segment_rms_deg[protocol::kMaxSegments] = {};
};

Comparison compare(const std::vector<const protocol::PoseFrame*>& device,
                   const std::vector<protocol::PoseFrame>& host, int frames) {
  Comparison c;
  double sum2 = 0;
  long n = 0;
  double seg2[protocol::kMaxSegments] = {};
  for (int r = 0; r < frames; ++r) {
    const protocol::PoseFrame& d = *device[r];
    const protocol::PoseFrame& h = host[r];
    for (int i = 0; i < d.segment_count; ++i) {
      if (d.segments[i].status != h.segments[i].status && c.status_mismatches < 5) {
        // Which frame and segment: a load-dependent difference is otherwise hard to place.
        std::printf("  status mismatch: frame %d segment %d: device %d, host %d\n", r, i,
                    static_cast<int>(d.segments[i].status), static_cast<int>(h.segments[i].status));
      }
      c.status_mismatches += d.segments[i].status != h.segments[i].status;
      c.bit_mismatches += !(d.segments[i] == h.segments[i]);
      const double a = protocol::segment_angle_deg(d.segments[i], h.segments[i]);
      c.max_deg = std::max(c.max_deg, a);
      sum2 += a * a;
      seg2[i] += a * a;
      ++n;
    }
  }
  c.rms_deg = n > 0 ? std::sqrt(sum2 / n) : 0;
  for (size_t i = 0; i < protocol::kMaxSegments && frames > 0; ++i) {
    c.segment_rms_deg[i] = std::sqrt(seg2[i] / frames);
  }
  return c;
}

int run(const Args& a) {
  SuitStream stream;
  std::string error;
  SuitStreamOptions options;
  options.first_row = a.first_row;
  options.frames = a.frames;
  if (!make_suit_stream(a.data, options, &stream, &error)) {
    std::fprintf(stderr, "firmware_qemu_runner: %s\n", error.c_str());
    return 2;
  }
  QemuRun q;
  q.qemu = a.qemu;
  q.machine = a.machine;
  q.elf = a.elf;
  q.work_dir = a.work;
  q.timeout_s = a.timeout_s;
  q.host_delay_ms = a.host_delay_ms;
  q.sensor_bytes = stream.bytes;
  // The explicit end of the stream: the paced image waits for bytes as long as they take.
  q.sensor_bytes.insert(q.sensor_bytes.end(), firmware::kEndOfInput,
                        firmware::kEndOfInput + firmware::kEndOfInputSize);
  // Settings go before Start: the image reads host bytes whenever QEMU delivers them, so only
  // commands it takes while idle apply from frame 0 on, as in the host run, whatever the timing.
  uint8_t wire[protocol::kMaxWireFrameSize];
  std::vector<protocol::Command> before_start;
  if (a.constraint_weight >= 0) {
    protocol::Command w;
    w.code = protocol::CommandCode::kSetConstraintWeight;
    w.token = 0x5743;
    w.segment = protocol::kAllSegments;
    w.value = a.constraint_weight;
    before_start.push_back(w);
    const protocol::EncodeResult we = protocol::encode_payload(w, protocol::ByteSpan(wire));
    q.host_bytes.insert(q.host_bytes.end(), wire, wire + we.size);
  }
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  start.token = 0x5354;
  const protocol::EncodeResult e = protocol::encode_payload(start, protocol::ByteSpan(wire));
  q.host_bytes.insert(q.host_bytes.end(), wire, wire + e.size);
  const QemuResult r = run_qemu(q);
  if (!r.started || !r.error.empty()) {
    std::fprintf(stderr, "firmware_qemu_runner: %s\n", r.error.c_str());
    return 1;
  }

  protocol::FrameDecoder decoder;
  std::vector<protocol::Message> messages;
  decoder.push(protocol::ConstByteSpan(r.host_output.data(), r.host_output.size()),
               [&](const protocol::Message& m) { messages.push_back(m); });
  std::vector<const protocol::PoseFrame*> poses(a.frames, nullptr);
  bool hello = false, acked = false;
  size_t acks_ok = 0;
  const protocol::Diagnostics* diag = nullptr;
  int pose_count = 0;
  for (const auto& m : messages) {
    if (m.type == protocol::MessageType::kDeviceHello) {
      hello = std::strncmp(m.hello.board_name, a.board.c_str(), protocol::kBoardNameCapacity) == 0;
    } else if (m.type == protocol::MessageType::kAck) {
      acked = acked || (m.ack.token == start.token && m.ack.result == protocol::AckResult::kOk);
      acks_ok += m.ack.result == protocol::AckResult::kOk;
    } else if (m.type == protocol::MessageType::kDiagnostics) {
      diag = &m.diagnostics;
    } else if (m.type == protocol::MessageType::kPoseFrame) {
      ++pose_count;
      if (m.pose.sequence < static_cast<uint32_t>(a.frames)) poses[m.pose.sequence] = &m.pose;
    }
  }
  int missing = 0;
  for (const auto* p : poses) missing += p == nullptr;
  std::printf(
      "%s: QEMU exit %d%s, %.2f s wall, %zu bytes from the host link (%u bad frames), "
      "%d pose frames, %.0f frames/s\n",
      a.machine.c_str(), r.exit_status, r.timed_out ? " (timed out)" : "", r.wall_s,
      r.host_output.size(), decoder.stats().total_errors(), pose_count, pose_count / r.wall_s);
  if (diag != nullptr) {
    std::printf(
        "  device diagnostics: %.2f Hz, filter %u us mean / %u us max per frame "
        "(virtual time, -icount shift=0: 1 us = 1000 instructions), stale %u, dropped %u\n",
        diag->frame_rate_hz_x100 / 100.0, diag->filter_time_mean_us, diag->filter_time_max_us,
        diag->stale_samples, diag->dropped_samples);
  }
  bool ok = r.exit_status == 0 && !r.timed_out;
  if (!hello) std::printf("  FAIL: no hello naming %s\n", a.board.c_str());
  if (!acked) std::printf("  FAIL: Start not acked kOk\n");
  if (missing > 0) std::printf("  FAIL: %d of frames 0..%d missing\n", missing, a.frames - 1);
  ok = ok && hello && acked && missing == 0;
  if (missing > 0) return 1;

  if (a.scalar == "float") {
    const auto host = run_host_loop<float>(stream.bytes, a.frames, before_start);
    const Comparison c = compare(poses, host, a.frames);
    std::printf(
        "  vs host float: max %.5f deg, RMS %.6f deg, %d Q14 values differ, %d status "
        "mismatches (tolerance: max %.3f deg, statuses equal)\n",
        c.max_deg, c.rms_deg, c.bit_mismatches, c.status_mismatches, kFloatToleranceDeg);
    ok = ok && c.max_deg <= kFloatToleranceDeg && c.status_mismatches == 0;
  } else {
    const auto host_fixed = run_host_loop<Fixed32>(stream.bytes, a.frames, before_start);
    const Comparison f = compare(poses, host_fixed, a.frames);
    std::printf("  vs host Fixed32: %d Q14 values differ, max %.5f deg (tolerance: identical)\n",
                f.bit_mismatches, f.max_deg);
    // Fixed point runs without the heading alignment (estimation.hpp): so does its reference.
    const auto host_double = run_host_loop<double>(stream.bytes, a.frames, before_start, 32, false);
    const Comparison d = compare(poses, host_double, a.frames);
    std::printf(
        "  vs host double: RMS %.4f deg, max %.3f deg, %d status mismatches (tolerance: "
        "RMS %.2f deg, statuses equal)\n",
        d.rms_deg, d.max_deg, d.status_mismatches, kFixedVsDoubleRmsDeg);
    std::printf("  per segment RMS vs double (deg):");
    for (int i = 0; i < poses[0]->segment_count; ++i) std::printf(" %.2f", d.segment_rms_deg[i]);
    std::printf("\n");
    ok = ok && f.bit_mismatches == 0 && d.rms_deg <= kFixedVsDoubleRmsDeg &&
         d.status_mismatches == 0;
  }
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace suitkf::firmware_test

int main(int argc, char** argv) {
  suitkf::firmware_test::Args a;
  if (!suitkf::firmware_test::parse(argc, argv, &a)) {
    std::fprintf(stderr,
                 "usage: firmware_qemu_runner --machine M --elf IMAGE --scalar float|fixed "
                 "--data CSV [--frames N] [--first-row R] [--work DIR] [--timeout-s S] "
                 "[--host-delay-ms D]\n");
    return 2;
  }
  return suitkf::firmware_test::run(a);
}
