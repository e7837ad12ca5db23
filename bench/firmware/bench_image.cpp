// A firmware benchmark image: the 23-segment suit filter of the boards, stepped over frames of the
// real suit recording that QEMU's loader put into RAM (frame_blob.hpp), ending through
// semihosting. `suitkf bench firmware` runs it under a TCG plugin that counts executed
// instructions (plugin/insn_count.c), once with the filter step and once without, and divides
// the difference by the number of measured frames: what is left is the filter step alone.
//
// Its semihosting command line (QEMU -semihosting-config arg=...) says what to run:
//   <image> step|empty WARMUP FRAMES [quat-only] [no-constraints] [heading]
// WARMUP frames are stepped in both modes (the filter initialises on its first samples and its
// gains settle), then FRAMES frames are prepared (input converted to the scalar, exactly the
// same work in both modes) and stepped only in `step` mode. `quat-only` feeds the orientations
// without the gyro; `no-constraints` configures the filter without its joint constraints;
// `heading` with the heading alignment (heading_alignment.hpp, an experiment off on the boards).
//
// Builds (bench/firmware/CMakeLists.txt): SUITKF_BENCH_FILTER_ours with S = float (Cortex-M4F) or
// Fixed32 (Cortex-M3): firmware::Estimation, the device loop's own estimation state, set up as the
// boards set it up (board_loop_config); SUITKF_BENCH_FILTER_dense: the plain dense baseline of
// host-tools/src/bench (float, full 7x7 F P F^T, batch update with S.inverse()), quaternions only
// and no constraints whatever the command line says.
//
// Exit status: 0 done; 2 bad command line; 3 bad or missing blob; 4 configure failed; 5 a fault.
#include <cstdint>

#include "suitkf/bench_fw/frame_blob.hpp"
#include "suitkf/boards/board_loop_config.hpp"
#include "suitkf/boards/semihosting.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/firmware/estimation.hpp"
#if defined(SUITKF_BENCH_FILTER_dense)
#include "bench/dense_baseline.hpp"
#endif

namespace {

using namespace suitkf;
namespace sh = boards::semihosting;

#if defined(SUITKF_BENCH_SCALAR_fixed)
using Scalar = Fixed32;
#else
using Scalar = float;
#endif
constexpr int kN = boards::kSuitSegments;

constexpr uint32_t kSysGetCmdline = 0x15;

struct Options {
  bool step = true;
  uint32_t warmup = 0;
  uint32_t frames = 0;
  bool quat_only = false;
  bool constraints = true;
  bool heading = false;
};

bool equal(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}

bool parse_u32(const char* s, uint32_t* out) {
  if (*s == '\0') return false;
  uint32_t v = 0;
  for (; *s != '\0'; ++s) {
    if (*s < '0' || *s > '9' || v > 100000000u) return false;
    v = v * 10u + static_cast<uint32_t>(*s - '0');
  }
  *out = v;
  return true;
}

// Splits the semihosting command line in place; words[0] is the image's name.
bool read_options(Options* o) {
  static char line[256];
  struct {
    char* buf;
    uint32_t len;
  } block = {line, sizeof line};
  if (sh::call(kSysGetCmdline, &block) != 0) return false;
  char* words[8] = {};
  int n = 0;
  for (char* p = line; *p != '\0' && n < 8;) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    words[n++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  if (n < 4) return false;
  if (equal(words[1], "step")) {
    o->step = true;
  } else if (equal(words[1], "empty")) {
    o->step = false;
  } else {
    return false;
  }
  if (!parse_u32(words[2], &o->warmup) || !parse_u32(words[3], &o->frames)) return false;
  for (int i = 4; i < n; ++i) {
    if (equal(words[i], "quat-only")) {
      o->quat_only = true;
    } else if (equal(words[i], "no-constraints")) {
      o->constraints = false;
    } else if (equal(words[i], "heading")) {
      o->heading = true;
    } else {
      return false;
    }
  }
  return true;
}

const bench_fw::BlobHeader& blob() {
  return *reinterpret_cast<const bench_fw::BlobHeader*>(bench_fw::kBlobAddress);
}
const bench_fw::BlobSample* blob_frame(uint32_t f) {
  return reinterpret_cast<const bench_fw::BlobSample*>(bench_fw::kBlobAddress +
                                                       sizeof(bench_fw::BlobHeader)) +
         f * static_cast<uint32_t>(kN);
}

// The device loop's conversion of a frame's samples (sample_alignment.hpp), from the blob.
void prepare(uint32_t f, bool quat_only, FrameInput<Scalar, kN>* in) {
  const bench_fw::BlobSample* s = blob_frame(f);
  for (int i = 0; i < kN; ++i) {
    SensorSample<Scalar>& out = in->sensors[i];
    out.flags = 0;
    if (!(s[i].flags & bench_fw::kSampleOrientation)) continue;
    out.q_world_sensor = Quat<Scalar>(Scalar(s[i].q_wxyz[0]), Scalar(s[i].q_wxyz[1]),
                                      Scalar(s[i].q_wxyz[2]), Scalar(s[i].q_wxyz[3]));
    out.flags = kHasOrientation;
    if (!quat_only && (s[i].flags & bench_fw::kSampleRate)) {
      out.rate_sensor_rad_s = Vec3<Scalar>(Scalar(s[i].rate_rad_s[0]), Scalar(s[i].rate_rad_s[1]),
                                           Scalar(s[i].rate_rad_s[2]));
      out.flags |= kHasRate;
    }
  }
}

FrameInput<Scalar, kN> g_input;

#if defined(SUITKF_BENCH_FILTER_dense)
BodyModel<kN> g_model;
bench::DenseSkeletonFilter<Scalar, kN> g_filter;

bool configure(const Options&) {
  if (g_model.assign(boards::kSuit.segments, kN) != Status::kOk) return false;
  for (int i = 0; i < kN; ++i) g_model.segments[i].has_sensor = boards::kSuitSensorIds[i] != 0;
  FilterSettings settings;
  settings.rate_hz = boards::kSuitRateHz;
  return g_filter.configure(&g_model, settings, nullptr) == Status::kOk;
}
void step() { g_filter.step(g_input); }
constexpr bool kForceQuatOnly = true;
#else
firmware::Estimation<Scalar, kN> g_estimation;

bool configure(const Options& o) {
  firmware::LoopConfig c = boards::board_loop_config("bench");
  c.use_constraints = o.constraints;
  c.heading_alignment = o.heading;
  return g_estimation.configure(boards::kSuit, c) == Status::kOk;
}
void step() { g_estimation.step(g_input); }
constexpr bool kForceQuatOnly = false;
#endif

}  // namespace

int main() {
  Options o;
  if (!read_options(&o)) {
    sh::write(
        "bench: usage: <image> step|empty WARMUP FRAMES [quat-only] [no-constraints] "
        "[heading]\n");
    sh::exit(2);
  }
  const bool quat_only = o.quat_only || kForceQuatOnly;
  const bench_fw::BlobHeader& h = blob();
  if (h.magic != bench_fw::kBlobMagic || h.version != bench_fw::kBlobVersion ||
      h.segments != static_cast<uint32_t>(kN) || h.frames < o.warmup + o.frames) {
    sh::write("bench: no frame blob at 0x20200000, or too few frames in it\n");
    sh::exit(3);
  }
  if (!configure(o)) sh::exit(4);
  for (uint32_t f = 0; f < o.warmup; ++f) {
    prepare(f, quat_only, &g_input);
    step();
  }
  for (uint32_t f = o.warmup; f < o.warmup + o.frames; ++f) {
    prepare(f, quat_only, &g_input);
    // The input must be complete whether or not the step reads it.
    __asm volatile("" ::: "memory");
    if (o.step) step();
  }
  char n[11];
  sh::write(o.step ? "bench: stepped " : "bench: prepared ");
  sh::write(sh::format_u32(o.frames, n));
  sh::write(" frames\n");
  sh::exit(0);
}

extern "C" void board_irq(int) {}
extern "C" void board_systick() {}
extern "C" [[noreturn]] void board_fault() {
  sh::write("bench: fault\n");
  sh::exit(5);
}
