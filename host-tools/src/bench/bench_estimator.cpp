// The estimator benchmark. Every variant runs the same input (the real 16-IMU recording on the
// 23-segment suit, 100 Hz, orientation + gyro), is warmed up by one pass that also measures its
// accuracy against SkeletonFilter<double>, and is then timed with std::chrono::steady_clock over
// whole passes (configure + every frame) repeated until at least kMinSeconds have elapsed. A
// volatile checksum of the outputs keeps the work from being optimised away.
#include "suitkf/bench/bench_estimator.hpp"

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench/dense_baseline.hpp"
#include "bench/monolithic_ekf.hpp"
#include "bench/suit_input.hpp"
#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/io/gyro_alignment.hpp"
#include "suitkf/io/suit_recording.hpp"
#include "suitkf/json/json_string.hpp"

#ifndef SUITKF_DATA_DIR
#define SUITKF_DATA_DIR "data"
#endif
#ifndef SUITKF_BUILD_TYPE
#define SUITKF_BUILD_TYPE ""
#endif

namespace suitkf::bench {
namespace {

constexpr double kMinSeconds = 0.3;
constexpr int kMonolithicFrames = 200;  // 161 states: the monolithic EKF is too slow for more
constexpr const char* kRecording = "suit/qmt_fullbody_16imu_100hz.csv";
constexpr int N = kSuitSegments;

volatile double g_sink = 0;

struct Result {
  std::string name;
  bool available = true;
  std::string reason;  // why not available
  std::string note;
  int frames = 0;  // per pass
  long long timed_frames = 0;
  double seconds = 0;
  double frames_per_s = 0;
  double rms_deg = 0, max_deg = 0;
};

// Global orientations of the sensed segments, frame-major, from SkeletonFilter<double>.
struct Reference {
  std::vector<int> sensed;
  std::vector<Quat<double>> q;  // q[frame * sensed.size() + k]
};

template <class Filter, class Frame>
void run_pass(Filter& f, const std::vector<Frame>& frames, int n) {
  f.reset_filter();
  for (int k = 0; k < n; ++k) f.step(frames[k]);
  double sum = 0;
  for (int i = 0; i < N; ++i) sum += math::to_double(f.q_world(i)[0]);
  g_sink = g_sink + sum;
}

template <class Filter, class Frame>
Result measure(const char* name, Filter& f, const std::vector<Frame>& frames, int n,
               const Reference& ref) {
  Result r;
  r.name = name;
  r.frames = n;
  // Warm-up pass, which also gives the accuracy.
  f.reset_filter();
  double sum2 = 0, max_rad = 0;
  long long count = 0;
  const size_t m = ref.sensed.size();
  for (int k = 0; k < n; ++k) {
    f.step(frames[k]);
    for (size_t a = 0; a < m; ++a) {
      const Quat<double> q = f.q_world(ref.sensed[a]).template cast<double>();
      const double e = precise_angle_rad(q, ref.q[k * m + a]);
      sum2 += e * e;
      if (e > max_rad) max_rad = e;
      ++count;
    }
  }
  const double rad2deg = 180.0 / M_PI;
  r.rms_deg = count > 0 ? std::sqrt(sum2 / double(count)) * rad2deg : 0.0;
  r.max_deg = max_rad * rad2deg;
  using clock = std::chrono::steady_clock;
  const clock::time_point t0 = clock::now();
  double elapsed = 0;
  do {
    run_pass(f, frames, n);
    r.timed_frames += n;
    elapsed = std::chrono::duration<double>(clock::now() - t0).count();
  } while (elapsed < kMinSeconds);
  r.seconds = elapsed;
  r.frames_per_s = double(r.timed_frames) / elapsed;
  return r;
}

// Adapters giving every variant the same three calls.
template <class S>
struct Hierarchical {
  const BodyModel<N>* model;
  FilterSettings settings;
  bool constrained = false;  // the model's joint constraints at their default weight (1)
  ConstraintSettings constraint_settings{};
  std::unique_ptr<SkeletonFilter<S, N>> f = std::make_unique<SkeletonFilter<S, N>>();
  std::unique_ptr<ConstraintTable<S, N>> table = std::make_unique<ConstraintTable<S, N>>();
  void reset_filter() {
    if (!constrained) {
      f->configure(model, settings);
      return;
    }
    table->configure(*model, constraint_settings);
    f->configure(model, settings, table.get());
  }
  void step(const FrameInput<S, N>& in) { f->step(in); }
  const Quat<S>& q_world(int i) const { return f->q_world_segment(i); }
};

struct Dense {
  const BodyModel<N>* model;
  FilterSettings settings;
  std::unique_ptr<DenseSkeletonFilter<float, N>> f =
      std::make_unique<DenseSkeletonFilter<float, N>>();
  void reset_filter() { f->configure(model, settings); }
  void step(const FrameInput<float, N>& in) { f->step(in); }
  const Quat<float>& q_world(int i) const { return f->q_world_segment(i); }
};

struct Monolithic {
  const BodyModel<N>* model;
  FilterSettings settings;
  MonolithicEkf f;
  void reset_filter() { f.configure(model->segments, model->count, settings); }
  void step(const FrameInput<double, N>& in) { f.step(in.sensors); }
  const Quat<double>& q_world(int i) const { return f.q_world_segment(i); }
};

// SkeletonFilter<double> on the same input: the reference each variant's accuracy is taken against.
Reference double_reference(const BodyModel<N>& model, const FilterSettings& settings,
                           bool constrained, const std::vector<FrameInput<double, N>>& in,
                           const std::vector<int>& sensed, int frames,
                           const ConstraintSettings& constraint_settings = {}) {
  Reference ref;
  ref.sensed = sensed;
  Hierarchical<double> h{&model, settings, constrained, constraint_settings};
  h.reset_filter();
  ref.q.reserve(size_t(frames) * sensed.size());
  for (int k = 0; k < frames; ++k) {
    h.step(in[k]);
    for (int i : sensed) ref.q.push_back(h.q_world(i));
  }
  return ref;
}

std::string compiler_version() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

double segment_updates_per_s(const Result& r) { return r.frames_per_s * N; }

void print_json_variant(std::FILE* out, const Result& r, bool last) {
  std::fprintf(out, "    \"%s\": ", r.name.c_str());
  if (!r.available) {
    std::fprintf(out, "null%s\n", last ? "" : ",");
    return;
  }
  const double sups = segment_updates_per_s(r);
  std::fprintf(out,
               "{\"segments\": %d, \"frames\": %d, \"timed_frames\": %lld, \"seconds\": %.4f, "
               "\"frames_per_s\": %.6g, \"segment_updates_per_s\": %.6g, "
               "\"ns_per_segment_update\": %.6g, \"rms_angle_deg_vs_double\": %.6g, "
               "\"max_angle_deg_vs_double\": %.6g",
               N, r.frames, r.timed_frames, r.seconds, r.frames_per_s, sups, 1e9 / sups, r.rms_deg,
               r.max_deg);
  if (!r.note.empty()) std::fprintf(out, ", \"note\": %s", json::json_string(r.note).c_str());
  std::fprintf(out, "}%s\n", last ? "" : ",");
}

int usage(const char* problem) {
  std::fprintf(stderr,
               "suitkf bench estimator: %s\nusage: suitkf bench estimator [--json] [--frames N] "
               "[--data DIR]\n",
               problem);
  return 2;
}

}  // namespace

int run_bench_estimator(int argc, char** argv, std::FILE* out) {
  bool json = false;
  int frames_arg = 0;
  std::string data_dir = SUITKF_DATA_DIR;
  for (int a = 0; a < argc; ++a) {
    const std::string arg = argv[a] == nullptr ? "" : argv[a];
    if (arg == "--json") {
      json = true;
    } else if (arg == "--frames" || arg == "--data") {
      if (a + 1 >= argc || argv[a + 1] == nullptr) return usage((arg + " needs a value").c_str());
      const std::string v = argv[++a];
      if (arg == "--data") {
        data_dir = v;
        continue;
      }
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n <= 0 || n > 100000000)
        return usage(("--frames needs a positive integer, got \"" + v + "\"").c_str());
      frames_arg = static_cast<int>(n);
    } else {
      return usage(("unknown argument \"" + arg + "\"").c_str());
    }
  }
  if (out == nullptr) out = stdout;

  const std::string path = data_dir + "/" + kRecording;
  io::SuitRecording rec;
  io::LoadError err;
  if (!io::load_suit_recording(path, &rec, &err)) {
    std::fprintf(stderr, "suitkf bench estimator: %s:%d: %s\n", path.c_str(), err.line,
                 err.message.c_str());
    return 1;
  }
  if (rec.row_count() < 2) {
    std::fprintf(stderr, "suitkf bench estimator: %s: too few rows\n", path.c_str());
    return 1;
  }
  // The recording's gyros are in other axes than its orientations: rotate them first.
  io::apply_gyro_alignment(io::fit_gyro_alignment(rec), &rec);
  const int frames =
      (frames_arg > 0 && frames_arg < rec.row_count()) ? frames_arg : rec.row_count();
  const int mono_frames = frames < kMonolithicFrames ? frames : kMonolithicFrames;

  const BodyModel<N> model = suit23_model_for(rec);
  const FilterSettings settings = suit_settings();
  const std::vector<FrameInput<double, N>> in_d = suit23_frames<double>(rec, frames);
  const std::vector<FrameInput<float, N>> in_f = suit23_frames<float>(rec, frames);

  const std::vector<int> sensed = sensed_segments(rec);
  const Reference ref = double_reference(model, settings, false, in_d, sensed, frames);
  // The same with the suit's joint constraints (kSuit23Joints) at weight 1, for the constrained
  // fixed-point row: each is compared with double run the same way.
  BodyModel<N> jointed = model;
  topologies::apply_joints(jointed.segments, topologies::kSuit23Joints, N);
  const Reference ref_c = double_reference(jointed, settings, true, in_d, sensed, frames);
  // The boards' worn-suit settings (device_defaults.hpp): the constraints on the published
  // estimate, adapted to the wearer.
  // (boards/common/suit_definition.hpp: kSuitSensorNoiseDeg, the Xsens sensors' 2 degrees.)
  const FilterSettings worn = worn_suit_filter_settings(2.0f, settings.rate_hz);
  const ConstraintSettings worn_constraints = worn_suit_constraint_settings();
  const Reference ref_w =
      double_reference(jointed, worn, true, in_d, sensed, frames, worn_constraints);

  std::vector<Result> results;
  {
    Hierarchical<float> h{&model, settings};
    results.push_back(measure("float", h, in_f, frames, ref));
  }
  {
    Hierarchical<double> h{&model, settings};
    results.push_back(measure("double", h, in_d, frames, ref));
  }
  {
    const std::vector<FrameInput<Fixed32, N>> in_x = suit23_frames<Fixed32>(rec, frames);
    Hierarchical<Fixed32> h{&model, settings};
    results.push_back(measure("fixed", h, in_x, frames, ref));
    results.back().note = "SkeletonFilter<Fixed32 (Q7.24), 23> on the host CPU";
    Hierarchical<float> hc{&jointed, settings, true};
    results.push_back(measure("float+joints", hc, in_f, frames, ref_c));
    results.back().note = "float, kSuit23Joints constraints at weight 1, against double with them";
    Hierarchical<Fixed32> xc{&jointed, settings, true};
    results.push_back(measure("fixed+joints", xc, in_x, frames, ref_c));
    results.back().note =
        "Fixed32, kSuit23Joints constraints at weight 1, against double with them";
    Hierarchical<float> hw{&jointed, worn, true, worn_constraints};
    results.push_back(measure("float+worn", hw, in_f, frames, ref_w));
    results.back().note =
        "float, the boards' worn-suit settings (constraints on the output), against double";
    Hierarchical<Fixed32> xw{&jointed, worn, true, worn_constraints};
    results.push_back(measure("fixed+worn", xw, in_x, frames, ref_w));
    results.back().note =
        "Fixed32, the boards' worn-suit settings (constraints on the output), against double";
  }
  {
    Dense d{&model, settings};
    results.push_back(measure("dense", d, in_f, frames, ref));
    results.back().note =
        "float; fixed-size Eigen 7x7: full F P F^T, batch update with S.inverse(), P = (I-KH)P";
  }
  {
    Monolithic m{&model, settings, {}};
    results.push_back(measure("monolithic", m, in_d, mono_frames, ref));
    results.back().note = "double; one EKF, " + std::to_string(7 * N) +
                          " states, dense covariance; global-quaternion measurements only (no "
                          "gyro); " +
                          std::to_string(mono_frames) + " frames per pass";
  }
  const Result& rf = results[0];
  const Result& rdense = results[5];
  const Result& rmono = results[6];
  const double float_over_dense = rf.frames_per_s / rdense.frames_per_s;
  const double hier_over_mono = segment_updates_per_s(rf) / segment_updates_per_s(rmono);
  const size_t bytes_f = sizeof(SkeletonFilter<float, N>);
  const size_t bytes_d = sizeof(SkeletonFilter<double, N>);
  const size_t bytes_x = sizeof(SkeletonFilter<Fixed32, N>);
#ifdef NDEBUG
  const bool ndebug = true;
#else
  const bool ndebug = false;
#endif

  if (json) {
    std::fprintf(out, "{\n  \"benchmark\": \"estimator\",\n");
    std::fprintf(out,
                 "  \"input\": {\"file\": %s, \"topology\": \"kSuit23\", \"rate_hz\": %.0f, "
                 "\"sensed_segments\": %zu, \"frames\": %d, \"flags\": \"orientation+gyro\"},\n",
                 json::json_string(kRecording).c_str(), double(kSuitRateHz), sensed.size(), frames);
    std::fprintf(out,
                 "  \"model\": \"kSuit23 with has_sensor where the recording has an IMU (L3 on, "
                 "shoulders off)\",\n");
    std::fprintf(out,
                 "  \"accuracy_reference\": \"SkeletonFilter<double, 23>, q_world_segment of "
                 "the sensed segments, every frame\",\n");
    std::fprintf(out, "  \"variants\": {\n");
    for (size_t i = 0; i < results.size(); ++i)
      print_json_variant(out, results[i], i + 1 == results.size());
    std::fprintf(out, "  },\n");
    std::fprintf(out, "  \"state_bytes_float\": %zu,\n  \"state_bytes_double\": %zu,\n", bytes_f,
                 bytes_d);
    std::fprintf(out, "  \"state_bytes_fixed\": %zu,\n", bytes_x);
    std::fprintf(out, "  \"float_over_dense\": %.4g,\n  \"hierarchical_over_monolithic\": %.4g,\n",
                 float_over_dense, hier_over_mono);
    std::fprintf(out,
                 "  \"goals\": {\"float_over_dense_ge_2\": %s, "
                 "\"hierarchical_over_monolithic_ge_100\": %s, \"state_bytes_float_le_8192\": "
                 "%s},\n",
                 float_over_dense >= 2 ? "true" : "false", hier_over_mono >= 100 ? "true" : "false",
                 bytes_f <= 8192 ? "true" : "false");
    std::fprintf(out,
                 "  \"build\": {\"compiler\": %s, \"ndebug\": %s, \"build_type\": \"%s\", "
                 "\"eigen\": \"%d.%d.%d\", \"simd\": \"%s\"},\n",
                 json::json_string(compiler_version()).c_str(), ndebug ? "true" : "false",
                 SUITKF_BUILD_TYPE, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION,
                 Eigen::SimdInstructionSetsInUse());
    std::fprintf(out, "  \"checksum\": %.17g\n}\n", double(g_sink));
    return 0;
  }

  std::fprintf(out, "suitkf bench estimator: %s, %d frames, %zu sensed of %d segments, %.0f Hz\n",
               kRecording, frames, sensed.size(), N, double(kSuitRateHz));
  std::fprintf(out, "%-13s %8s %14s %16s %12s %12s %12s\n", "variant", "frames", "frames/s",
               "seg updates/s", "ns/seg upd", "rms deg", "max deg");
  for (const Result& r : results) {
    if (!r.available) {
      std::fprintf(out, "%-13s unavailable: %s\n", r.name.c_str(), r.reason.c_str());
      continue;
    }
    const double sups = segment_updates_per_s(r);
    std::fprintf(out, "%-13s %8d %14.1f %16.1f %12.1f %12.3g %12.3g\n", r.name.c_str(), r.frames,
                 r.frames_per_s, sups, 1e9 / sups, r.rms_deg, r.max_deg);
  }
  for (const Result& r : results)
    if (!r.note.empty()) std::fprintf(out, "  %s: %s\n", r.name.c_str(), r.note.c_str());
  std::fprintf(out, "state bytes: float %zu, double %zu, fixed %zu (goal: float <= 8192: %s)\n",
               bytes_f, bytes_d, bytes_x, bytes_f <= 8192 ? "met" : "NOT met");
  std::fprintf(out, "float / dense: %.3g (goal >= 2: %s)\n", float_over_dense,
               float_over_dense >= 2 ? "met" : "NOT met");
  std::fprintf(out, "hierarchical / monolithic: %.4g (goal >= 100: %s)\n", hier_over_mono,
               hier_over_mono >= 100 ? "met" : "NOT met");
  std::fprintf(out, "build: %s, %s, %s\n", compiler_version().c_str(),
               ndebug ? "NDEBUG" : "assertions on", SUITKF_BUILD_TYPE);
  std::fprintf(out, "checksum %.17g\n", double(g_sink));
  return 0;
}

}  // namespace suitkf::bench
