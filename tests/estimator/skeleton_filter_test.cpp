// The hierarchical filter over whole bodies: identity at uncertainty 0 and monotone smoothing on a
// real CMU clip (data/mocap/cmu/02_01.bvh, walk), float and fixed point against double, stale and
// rejected samples, and the conversion of global sensor data to parent-relative measurements.
#include "suitkf/estimator/skeleton_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/edit/clip_noise.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf {
namespace {

const bvh::Clip& walk() {
  static const bvh::Clip clip = [] {
    bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
    EXPECT_TRUE(r.ok()) << r.error.message;
    return r.clip;
  }();
  return clip;
}

edit::ClipRun run(const bvh::Clip& clip, const edit::ClipFilterOptions& options) {
  edit::ClipRun out;
  EXPECT_EQ(edit::run_filter_on_clip<double>(clip, options, &out), Status::kOk);
  return out;
}

TEST(SkeletonFilter, ZeroUncertaintyReproducesARealClipExactly) {
  edit::ClipFilterOptions options;
  options.settings.rate_hz = 120;
  options.settings.measurement_uncertainty = 0;
  options.settings.position_uncertainty_m2 = 0;
  const bvh::Clip& clip = walk();
  const edit::ClipRun out = run(clip, options);
  const metrics::QuatSeq in = metrics::clip_local_rotations(clip);
  double worst = 0;
  for (size_t i = 0; i < in.size(); ++i)
    worst = std::max(worst, angle_between_rad(in[i], out.q_parent_segment[i]));
  EXPECT_LT(worst, 1e-6);

  bvh::Clip written = clip;
  edit::write_run_to_clip(out, options.units, &written);
  double worst_value = 0;
  for (size_t i = 0; i < clip.values.size(); ++i)
    worst_value = std::max(worst_value, std::abs(clip.values[i] - written.values[i]));
  EXPECT_LT(worst_value, 1e-4) << "degrees or CMU units";
}

TEST(SkeletonFilter, SmoothingIsMonotoneInTheUncertainty) {
  bvh::Clip noisy = walk();
  edit::add_sensor_noise(&noisy, 1.0, 3);
  double previous = std::numeric_limits<double>::infinity();
  for (double u : {0.0, 0.001, 0.1, 0.2, 0.5}) {
    edit::ClipFilterOptions options;
    options.settings.measurement_uncertainty = float(u);
    const edit::ClipRun out = run(noisy, options);
    const double jitter =
        metrics::rms_angular_acceleration_deg_s2(out.q_parent_segment, out.joint_count, 120.0);
    EXPECT_LT(jitter, previous) << "uncertainty " << u;
    previous = jitter;
  }
}

template <class S>
double rms_vs_double_deg(const bvh::Clip& clip) {
  edit::ClipFilterOptions options;
  edit::ClipRun reference, other;
  EXPECT_EQ(edit::run_filter_on_clip<double>(clip, options, &reference), Status::kOk);
  EXPECT_EQ(edit::run_filter_on_clip<S>(clip, options, &other), Status::kOk);
  return metrics::rms_angle_deg(reference.q_world_segment, other.q_world_segment,
                                reference.joint_count);
}

TEST(SkeletonFilter, FloatMatchesDoubleOnARealClip) {
  const double rms = rms_vs_double_deg<float>(walk());
  RecordProperty("rms_deg", std::to_string(rms));
  EXPECT_LT(rms, 0.05);
}

TEST(SkeletonFilter, FixedPointMatchesDoubleOnARealClip) {
  const double rms = rms_vs_double_deg<Fixed32>(walk());
  RecordProperty("rms_deg", std::to_string(rms));
  EXPECT_LT(rms, 0.5);
}

// A root and one child, both turning at constant rates.
struct TwoSegments {
  BodyModel<4> model;
  TwoSegments() {
    const Segment s[] = {{"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                         {"child", 0, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}}};
    EXPECT_EQ(model.assign(s, 2), Status::kOk);
  }
};

FrameInput<double, 4> truth_frame(int k, double rate_hz, bool with_gyro) {
  const Vec3<double> root_rate(0.4, -0.9, 0.6), child_rate(1.1, 0.2, -0.7);  // rad/s
  const double dt = 1.0 / rate_hz;
  const Quat<double> q_w_root = rotation_increment<double>(root_rate * dt * k);
  const Quat<double> q_root_child = rotation_increment<double>(child_rate * dt * k);
  FrameInput<double, 4> in;
  in.sensors[0].q_world_sensor = q_w_root;
  in.sensors[1].q_world_sensor = multiply(q_w_root, q_root_child);
  in.sensors[0].rate_sensor_rad_s = root_rate;
  in.sensors[1].rate_sensor_rad_s = child_rate + rotate_inverse(q_root_child, root_rate);
  const uint8_t flags = kHasOrientation | (with_gyro ? kHasRate : 0);
  in.sensors[0].flags = flags;
  in.sensors[1].flags = flags;
  return in;
}

TEST(SkeletonFilter, GlobalSensorDataBecomesParentRelativeStateIncludingGyro) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  FilterSettings settings;
  settings.rate_hz = 100;
  settings.measurement_uncertainty = 1.0;  // orientations barely trusted: the gyro dominates
  settings.gyro_noise_rad_s = 1e-4f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 400; ++k) f.step(truth_frame(k, 100, true));
  EXPECT_LT((f.rate_rad_s(0) - Vec3<double>(0.4, -0.9, 0.6)).norm(), 1e-3);
  EXPECT_LT((f.rate_rad_s(1) - Vec3<double>(1.1, 0.2, -0.7)).norm(), 1e-3);
  const FrameInput<double, 4> last = truth_frame(399, 100, true);
  EXPECT_LT(angle_between_rad(f.q_world_segment(1), last.sensors[1].q_world_sensor), 1e-3);
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
}

TEST(SkeletonFilter, MissingSampleIsPredictedAndReportedStale) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  FilterSettings settings;
  settings.rate_hz = 100;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 300; ++k) f.step(truth_frame(k, 100, false));
  for (int k = 300; k < 310; ++k) {
    FrameInput<double, 4> in = truth_frame(k, 100, false);
    in.sensors[1].flags = 0;
    f.step(in);
    EXPECT_EQ(f.report(1).status, SampleStatus::kStale);
    EXPECT_EQ(f.report(1).stale_frames, k - 299);
    // Predicted along the estimated rate: still close to the truth.
    EXPECT_LT(angle_between_rad(f.q_world_segment(1), in.sensors[1].q_world_sensor), 2e-3);
  }
  f.step(truth_frame(310, 100, false));
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.report(1).stale_frames, 0);
}

TEST(SkeletonFilter, CorruptSamplesAreRejectedAndNeverTouchTheState) {
  TwoSegments body;
  SkeletonFilter<double, 4> f, twin;
  FilterSettings settings;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  ASSERT_EQ(twin.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 50; ++k) {
    f.step(truth_frame(k, 120, true));
    twin.step(truth_frame(k, 120, true));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    Quat<double> q;
    SampleStatus expected;
  } cases[] = {{Quat<double>(nan, 0, 0, 0), SampleStatus::kRejectedNonFinite},
               {Quat<double>(1, std::numeric_limits<double>::infinity(), 0, 0),
                SampleStatus::kRejectedNonFinite},
               {Quat<double>(1.5, 0, 0, 0), SampleStatus::kRejectedNotUnit},
               {Quat<double>(0, 0, 0, 0), SampleStatus::kRejectedNotUnit}};
  for (const Case& c : cases) {
    FrameInput<double, 4> bad = truth_frame(50, 120, true), none = bad;
    bad.sensors[1].q_world_sensor = c.q;
    none.sensors[1].flags = 0;
    f.step(bad);
    twin.step(none);
    EXPECT_EQ(f.report(1).status, c.expected);
    EXPECT_EQ(f.rotation_filter(1).state(), twin.rotation_filter(1).state());
    EXPECT_EQ(f.rotation_filter(1).covariance(), twin.rotation_filter(1).covariance());
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(std::isfinite(f.rotation_filter(1).state()[i]));
  }
}

// The outlier gate, in every scalar the estimator runs in: the two turning segments of
// truth_frame with the settings a 1-degree sensor gets.
template <class S>
FrameInput<S, 4> frame_as(const FrameInput<double, 4>& in) {
  FrameInput<S, 4> out;
  for (int i = 0; i < 2; ++i) {
    out.sensors[i].q_world_sensor = in.sensors[i].q_world_sensor.template cast<S>();
    out.sensors[i].rate_sensor_rad_s = in.sensors[i].rate_sensor_rad_s.template cast<S>();
    out.sensors[i].flags = in.sensors[i].flags;
  }
  return out;
}

// The sample of segment 1 turned by `deg` about a fixed oblique axis (a 25-degree spike of the
// sensor model, or a real jump).
FrameInput<double, 4> turned(FrameInput<double, 4> in, double deg) {
  const Vec3<double> axis = Vec3<double>(1, 2, -1).normalized();
  in.sensors[1].q_world_sensor =
      multiply(rotation_increment<double>(axis * (deg * 3.14159265358979 / 180)),
               in.sensors[1].q_world_sensor);
  return in;
}

// The gate's own tests take the child's measurement against the parent's estimate: against the
// parent's sample (sensor_noise_settings) the variance is the two sensors' and the gate is sqrt(2)
// wider, past the 25-degree spike at these settings.
// A root and its child swinging fast (1 rad amplitude at 2 Hz about changing axes: up to about
// 12 rad/s each), sampled at 100 Hz without orientation noise; each sensor's gyro is what a
// strapdown integration delivers, the mean rate over the step ending at the sample,
// log(q(t - dt)^-1 q(t)) / dt in the sensor's frame.
struct FastSwing {
  static Quat<double> root(double t) {
    return rotation_increment<double>(
        Vec3<double>(std::sin(12.6 * t), 0.6 * std::cos(12.6 * t), 0.3 * std::sin(6.3 * t)));
  }
  static Quat<double> joint(double t) {
    return rotation_increment<double>(
        Vec3<double>(0.4 * std::cos(12.6 * t + 1), std::sin(12.6 * t + 0.5), 0.2));
  }
  static Vec3<double> mean_rate(const Quat<double>& before, const Quat<double>& now, double dt) {
    return rotation_vector(multiply(conjugate(before), now)) / dt;
  }
  static FrameInput<double, 4> frame(int k, double dt) {
    const double t = k * dt;
    FrameInput<double, 4> in;
    const Quat<double> child = multiply(root(t), joint(t));
    const Quat<double> child_before = multiply(root(t - dt), joint(t - dt));
    in.sensors[0].q_world_sensor = root(t);
    in.sensors[1].q_world_sensor = child;
    in.sensors[0].rate_sensor_rad_s = mean_rate(root(t - dt), root(t), dt);
    in.sensors[1].rate_sensor_rad_s = mean_rate(child_before, child, dt);
    in.sensors[0].flags = in.sensors[1].flags = kHasOrientation | kHasRate;
    return in;
  }
};

// RMS error (deg) of the child's joint rotation after the first second.
template <class S>
double fast_swing_joint_error_deg(bool interval_mean) {
  TwoSegments body;
  SkeletonFilter<S, 4> f;
  FilterSettings settings = sensor_noise_settings(2.0f);
  settings.rate_hz = 100;
  settings.gyro_noise_rad_s = 0.02f;
  settings.gyro_interval_mean = interval_mean;
  EXPECT_EQ(f.configure(&body.model, settings), Status::kOk);
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    f.step(frame_as<S>(FastSwing::frame(k, 0.01)));
    if (k < 100) continue;
    const Quat<double> joint = f.q_parent_segment(1).template cast<double>();
    const double e = angle_between_rad(joint, FastSwing::joint(k * 0.01));
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / n) * 180 / 3.14159265358979;
}

TEST(SkeletonFilter, AStrapdownGyroIsTheStepsRateAndItsRotationsCompose) {
  const double instant = fast_swing_joint_error_deg<double>(false);
  const double mean = fast_swing_joint_error_deg<double>(true);
  std::printf(
      "fast swing, joint error: gyro as the instant's rate %.3f deg, as the step's "
      "mean %.3f deg\n",
      instant, mean);
  EXPECT_LT(mean, 0.05 * instant);
  EXPECT_LT(mean, 0.3);
  EXPECT_NEAR(fast_swing_joint_error_deg<float>(true), mean, 0.05);
  // Fixed point follows, less closely: with the gyro the quaternion's covariance settles within
  // a few Q7.24 steps (the precision limit of docs/results.md and issue 18): 1.36 deg. The bound
  // was a tenth of the instant-rate filter's error, 19.5 deg until a gyro segment far beyond its
  // white innovations for five frames started afresh (gate_check), 8.5 deg since; it stays 2 deg.
  const double fixed = fast_swing_joint_error_deg<Fixed32>(true);
  const double fixed_instant = fast_swing_joint_error_deg<Fixed32>(false);
  std::printf("fixed point: as the step's mean %.3f deg, as the instant's rate %.3f deg\n", fixed,
              fixed_instant);
  EXPECT_LT(fixed, 2.0);
  EXPECT_LT(fixed, 0.2 * fixed_instant);
}

FilterSettings gated_settings() {
  FilterSettings s = sensor_noise_settings(1.0f);
  s.rate_hz = 100;
  s.parent_sample_reference = false;
  return s;
}

template <class S>
class SkeletonFilterGate : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, Fixed32>;
TYPED_TEST_SUITE(SkeletonFilterGate, Scalars);

TYPED_TEST(SkeletonFilterGate, ASpikeIsRejectedAndLeavesTheStateAsAMissingSample) {
  using S = TypeParam;
  TwoSegments body;
  SkeletonFilter<S, 4> f, twin;
  ASSERT_EQ(f.configure(&body.model, gated_settings()), Status::kOk);
  ASSERT_EQ(twin.configure(&body.model, gated_settings()), Status::kOk);
  for (int k = 0; k < 200; ++k) {
    f.step(frame_as<S>(truth_frame(k, 100, false)));
    twin.step(frame_as<S>(truth_frame(k, 100, false)));
    ASSERT_EQ(f.report(1).status, SampleStatus::kUpdated) << k;
  }
  // The sensor model's 25-degree spike; fixed point's covariance comes out several times the
  // double one's at these small variances (rounding in Q7.24), which widens its gate beyond 25
  // degrees here: it gets a 35-degree spike.
  const double spike_deg = kIsFixedPoint<S> ? 35 : 25;
  FrameInput<S, 4> spike = frame_as<S>(turned(truth_frame(200, 100, false), spike_deg)),
                   none = spike;
  none.sensors[1].flags = 0;
  f.step(spike);
  twin.step(none);
  EXPECT_EQ(f.report(1).status, SampleStatus::kRejectedOutlier);
  EXPECT_EQ(f.report(1).outliers, 1);
  EXPECT_EQ(f.report(1).stale_frames, 1);
  EXPECT_EQ(f.report(0).status, SampleStatus::kUpdated);
  EXPECT_TRUE(f.rotation_filter(1).state() == twin.rotation_filter(1).state());
  f.step(frame_as<S>(truth_frame(201, 100, false)));
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.reacquisitions(), 0u);
  const Quat<double> truth = truth_frame(201, 100, false).sensors[1].q_world_sensor;
  EXPECT_LT(angle_between_rad(Quat<double>(f.q_world_segment(1).template cast<double>()), truth),
            2e-3);
}

// A capture glitch of any size (a half turn, whose quaternion is orthogonal to the truth's, so
// that neither sign is near it) held for three frames and back: rejected every frame, never
// reacquired (three frames are fewer than outlier_reacquire_frames), and the segment is on its
// samples again from the first frame after it.
TYPED_TEST(SkeletonFilterGate, AHalfTurnGlitchOfThreeFramesIsRejectedAndLeavesNoError) {
  using S = TypeParam;
  TwoSegments body;
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, gated_settings()), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(frame_as<S>(truth_frame(k, 100, false)));
  for (int k = 200; k < 203; ++k) {
    f.step(frame_as<S>(turned(truth_frame(k, 100, false), 180)));
    EXPECT_EQ(f.report(1).status, SampleStatus::kRejectedOutlier) << k;
  }
  for (int k = 203; k < 210; ++k) {
    f.step(frame_as<S>(truth_frame(k, 100, false)));
    EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated) << k;
    const Quat<double> truth = truth_frame(k, 100, false).sensors[1].q_world_sensor;
    EXPECT_LT(angle_between_rad(Quat<double>(f.q_world_segment(1).template cast<double>()), truth),
              0.01)
        << k;
  }
  EXPECT_EQ(f.reacquisitions(), 0u);
}

TYPED_TEST(SkeletonFilterGate, AStepIsReacquiredWithinTheSetNumberOfFrames) {
  using S = TypeParam;
  TwoSegments body;
  const FilterSettings settings = gated_settings();
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(frame_as<S>(truth_frame(k, 100, false)));
  // From frame 200 on the sensor reads 40 degrees off for good (a real jump, or a re-mount).
  int rejected = 0, first_accepted = -1;
  for (int k = 200; k < 260; ++k) {
    f.step(frame_as<S>(turned(truth_frame(k, 100, false), 40)));
    if (f.report(1).status == SampleStatus::kRejectedOutlier) ++rejected;
    if (first_accepted < 0 && f.report(1).status == SampleStatus::kUpdated) first_accepted = k;
  }
  // Either the re-acquisition takes it (double, float) or, in fixed point, whose covariance is
  // coarser at this small uncertainty, the gate has widened enough by then; never later.
  EXPECT_EQ(rejected, first_accepted - 200);
  EXPECT_LE(first_accepted, 200 + settings.outlier_reacquire_frames);
  EXPECT_GE(first_accepted, 201);
  if (!kIsFixedPoint<S>) EXPECT_EQ(f.reacquisitions(), 1u);
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
  const Quat<double> now = turned(truth_frame(259, 100, false), 40).sensors[1].q_world_sensor;
  EXPECT_LT(angle_between_rad(Quat<double>(f.q_world_segment(1).template cast<double>()), now),
            0.01);
}

// A burst of unrelated outliers (random orientations, a sensor's garbage) is never taken for a
// real step: no two of them follow each other as a motion can, so none starts the segment afresh
// (a rare one may pass the gate once the prediction's variance has grown); the real samples after
// the burst do, and the segment is back on them within the re-acquisition's frames.
TYPED_TEST(SkeletonFilterGate, ABurstOfUnrelatedOutliersIsNeverReacquired) {
  using S = TypeParam;
  TwoSegments body;
  const FilterSettings settings = gated_settings();
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(frame_as<S>(truth_frame(k, 100, false)));
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  int rejected = 0;
  for (int k = 200; k < 220; ++k) {  // 0.2 s of random orientations on segment 1
    FrameInput<double, 4> in = truth_frame(k, 100, false);
    in.sensors[1].q_world_sensor = Quat<double>(g(rng), g(rng), g(rng), g(rng)).normalized();
    f.step(frame_as<S>(in));
    rejected += f.report(1).status == SampleStatus::kRejectedOutlier;
  }
  EXPECT_EQ(f.reacquisitions(), 0u);
  EXPECT_GE(rejected, 15);
  const int back = 220 + settings.outlier_reacquire_frames + 1;
  for (int k = 220; k < back; ++k) f.step(frame_as<S>(truth_frame(k, 100, false)));
  EXPECT_LE(f.reacquisitions(), 1u);
  const Quat<double> truth = truth_frame(back - 1, 100, false).sensors[1].q_world_sensor;
  EXPECT_LT(angle_between_rad(Quat<double>(f.q_world_segment(1).template cast<double>()), truth),
            0.03);
}

// A chain of four segments, each turning at its own rate relative to its parent; `jump_deg` turns
// the local rotation of segment `jumped` (and so the global orientations of it and everything
// below it) by that much.
struct FourSegments {
  BodyModel<4> model;
  FourSegments() {
    const Segment s[] = {{"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                         {"a", 0, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}},
                         {"b", 1, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}},
                         {"c", 2, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}}};
    EXPECT_EQ(model.assign(s, 4), Status::kOk);
  }
  template <class S>
  static FrameInput<S, 4> frame(int k, int jumped = -1, double jump_deg = 0) {
    const Vec3<double> rates[4] = {
        {0.4, -0.9, 0.6}, {1.1, 0.2, -0.7}, {-0.5, 0.8, 0.3}, {0.2, 0.2, 1.0}};
    const Vec3<double> jump_axis = Vec3<double>(1, 2, -1).normalized();
    FrameInput<S, 4> in;
    Quat<double> world = quat_identity<double>();
    for (int i = 0; i < 4; ++i) {
      Quat<double> local = rotation_increment<double>(rates[i] * (0.01 * k));
      if (i == jumped)
        local = multiply(local, rotation_increment<double>(jump_axis * (jump_deg * M_PI / 180)));
      world = multiply(world, local);
      in.sensors[i].q_world_sensor = world.template cast<S>();
      in.sensors[i].flags = kHasOrientation;
    }
    return in;
  }
};

// A whole-body jump (segment a turned 90 degrees, so that three of the four samples move that
// much at once, as the arms do at a clip start after the CMU T-pose) is taken at once: from the
// first segment that fails its gate on, every segment starts afresh from its sample in that frame.
TYPED_TEST(SkeletonFilterGate, AWholeBodyJumpIsTakenInItsOwnFrame) {
  using S = TypeParam;
  FourSegments body;
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, gated_settings()), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(FourSegments::frame<S>(k));
  ASSERT_EQ(f.reacquisitions(), 0u);
  for (int k = 200; k < 210; ++k) {
    const FrameInput<S, 4> in = FourSegments::frame<S>(k, 1, 90);
    f.step(in);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(f.report(i).status, SampleStatus::kUpdated) << k << " " << i;
      const Quat<double> sample = in.sensors[i].q_world_sensor.template cast<double>();
      const double error =
          angle_between_rad(Quat<double>(f.q_world_segment(i).template cast<double>()), sample);
      // The jump's own frame is its samples; the constant-velocity state learns the rates anew.
      EXPECT_LT(error, k == 200 ? 2e-3 : 0.03) << k << " " << i;
    }
  }
  // One fresh start each for a, b and c; the root passed its gate before a failed.
  EXPECT_EQ(f.reacquisitions(), 3u);
}

// Two of four samples jumping is not a whole-body jump (fewer than kDiscontinuityMinSegments):
// segment b's relative sample is an outlier until the re-acquisition's frames have passed; c's
// relative rotation has not changed and passes its gate.
TYPED_TEST(SkeletonFilterGate, ATwoSegmentJumpStillWaitsForTheReacquisition) {
  using S = TypeParam;
  FourSegments body;
  const FilterSettings settings = gated_settings();
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(FourSegments::frame<S>(k));
  f.step(FourSegments::frame<S>(200, 2, 90));
  EXPECT_EQ(f.report(0).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.report(2).status, SampleStatus::kRejectedOutlier);
  EXPECT_EQ(f.reacquisitions(), 0u);
  for (int k = 201; k <= 200 + settings.outlier_reacquire_frames; ++k)
    f.step(FourSegments::frame<S>(k, 2, 90));
  EXPECT_EQ(f.report(2).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.reacquisitions(), 1u);
}

TEST(SkeletonFilter, TheDiscontinuityBoundIsItsDefinition) {
  const double s = std::sin(M_PI / 4 / 4);  // 45 degrees
  EXPECT_NEAR(kDiscontinuityQuaternionDistance2, 4 * s * s, 1e-7);
}

TEST(SkeletonFilter, TheReacquisitionStepBoundIsItsDefinition) {
  const double s = std::sin(kMaxRotationPerStepRad / 4);
  EXPECT_NEAR(kMaxStepQuaternionDistance2, 4 * s * s, 1e-7);
}

TEST(SkeletonFilter, AnOutageLongerThanTheGateAllowsIsReacquired) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  ASSERT_EQ(f.configure(&body.model, gated_settings()), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(truth_frame(k, 100, false));
  // 50 frames without segment 1's sample while it moves 20 degrees away from its constant rate.
  for (int k = 200; k < 250; ++k) {
    FrameInput<double, 4> in = truth_frame(k, 100, false);
    in.sensors[1].flags = 0;
    f.step(in);
  }
  f.step(turned(truth_frame(250, 100, false), 20));
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.report(1).stale_frames, 0);
}

TEST(SkeletonFilter, WithoutTheGateASpikeIsUsedAsBefore) {
  TwoSegments body;
  FilterSettings settings = gated_settings();
  settings.outlier_gate = 0;
  SkeletonFilter<double, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  for (int k = 0; k < 200; ++k) f.step(truth_frame(k, 100, false));
  f.step(turned(truth_frame(200, 100, false), 25));
  EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated);
  EXPECT_EQ(f.report(1).outliers, 0);
}

// A gate that passes every sample (the shipped uncertainty 0.005 makes it about 45 degrees wide)
// changes nothing, bit for bit, on the noisy walk without its T-pose frame: the gate only ever
// skips a sample, or starts the body afresh at a whole-body jump (the T-pose to the capture).
TEST(SkeletonFilter, AGateThatPassesEverySampleChangesNothing) {
  bvh::Clip noisy = walk();
  noisy.values.erase(noisy.values.begin(), noisy.values.begin() + noisy.channel_count());
  noisy.frame_count -= 1;
  edit::add_sensor_noise(&noisy, 1.0, 3);
  edit::ClipFilterOptions off, on;
  off.constraints = on.constraints = true;
  on.settings.outlier_gate = 1000;
  const edit::ClipRun a = run(noisy, off), b = run(noisy, on);
  ASSERT_EQ(a.q_world_segment.size(), b.q_world_segment.size());
  for (size_t i = 0; i < a.q_world_segment.size(); ++i)
    ASSERT_TRUE(a.q_world_segment[i] == b.q_world_segment[i]) << i;
}

TEST(SkeletonFilter, SensorNoiseSettingsUseTheNoiseVariance) {
  const FilterSettings s = sensor_noise_settings(2.0f);
  const double rad = 2.0 * 3.14159265358979 / 180;
  EXPECT_NEAR(s.measurement_uncertainty, kNoiseUncertaintyFactor * rad * rad / 4, 1e-9);
  EXPECT_GT(s.outlier_gate, 0.0f);
  EXPECT_GT(s.process_noise_speed_rad_s, 0.0f);
  EXPECT_EQ(sensor_noise_settings(0.0f).measurement_uncertainty, 0.0f);
  EXPECT_EQ(sensor_noise_settings(0.0f).outlier_gate, 0.0f);
  FilterSettings bad;
  bad.outlier_gate = -1;
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  EXPECT_EQ(f.configure(&body.model, bad), Status::kBadArgument);
}

// The optical capture's settings are the sensors' but for the blend: each joint is measured
// against its parent's sample alone.
TEST(SkeletonFilter, JointNoiseSettingsAreTheSensorsWithoutTheBlend) {
  constexpr FilterSettings sensor = sensor_noise_settings(3.0f), joint = joint_noise_settings(3.0f);
  static_assert(joint.measurement_uncertainty == sensor.measurement_uncertainty);
  EXPECT_EQ(joint.outlier_gate, sensor.outlier_gate);
  EXPECT_EQ(joint.process_noise_rate, sensor.process_noise_rate);
  EXPECT_EQ(joint.process_noise_speed_rad_s, sensor.process_noise_speed_rad_s);
  EXPECT_TRUE(joint.parent_sample_reference);
  EXPECT_TRUE(sensor.parent_reference_blend);
  EXPECT_FALSE(joint.parent_reference_blend);
}

// The speed-dependent process noise: 1 + (|rate| / speed)^2, capped at 101 (Q7.24 range), and 1
// without it; in fixed point the same factor without a square root.
template <class S>
void expect_speed_factor() {
  TwoSegments body;
  FilterSettings settings;
  SkeletonFilter<S, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  EXPECT_EQ(double(f.process_noise_factor(Vec3<S>(S(3), S(0), S(0)))), 1.0);
  settings.process_noise_speed_rad_s = 0.5f;
  ASSERT_EQ(f.configure(&body.model, settings), Status::kOk);
  EXPECT_NEAR(double(f.process_noise_factor(Vec3<S>::Zero())), 1.0, 1e-6);
  EXPECT_NEAR(double(f.process_noise_factor(Vec3<S>(S(0.6f), S(0), S(0.8f)))), 5.0, 1e-4);
  EXPECT_NEAR(double(f.process_noise_factor(Vec3<S>(S(100), S(100), S(100)))), 101.0, 1e-4);
  settings.process_noise_speed_rad_s = -1;
  EXPECT_EQ(f.configure(&body.model, settings), Status::kBadArgument);
}
TEST(SkeletonFilter, SpeedDependentProcessNoiseGrowsWithTheSquaredRateUpToItsCap) {
  expect_speed_factor<double>();
  expect_speed_factor<float>();
  expect_speed_factor<Fixed32>();
}

// parent_sample_reference: the child's measurement is conj(m_parent) m_child with the variance
// r_child + r_parent where the parent's sample was accepted, and conj(parent's estimate) m_child
// with r_child where it was not; the child's state follows a lone RotationFilter fed exactly that,
// and its global orientation is still composed from the parent's estimate.
// The reference tests' setup: the two segments at 100 Hz, root uncertainty kRParent, child
// kRChild, and the rotation noise the filter derives from the settings.
constexpr double kRParent = 2e-3, kRChild = 5e-4;

void configure_two_segments(const TwoSegments& body, const FilterSettings& settings,
                            SkeletonFilter<double, 4>* f) {
  ASSERT_EQ(f->configure(&body.model, settings), Status::kOk);
  ASSERT_EQ(f->set_measurement_uncertainty(0, kRParent), Status::kOk);
  ASSERT_EQ(f->set_measurement_uncertainty(1, kRChild), Status::kOk);
}

RotationNoise<double> rotation_noise_of(const FilterSettings& settings) {
  const float rate2 = settings.rate_hz * settings.rate_hz;
  return RotationNoise<double>{double(settings.process_noise_quat),
                               double(settings.process_noise_rate * rate2), 0.0, 0.0};
}

// Frame k with deterministic noise on both samples (so that the parent's estimate is not its
// sample) and the parent's sample missing in frames 60 to 69.
FrameInput<double, 4> noisy_frame_with_parent_gap(int k, bool* parent_missing) {
  FrameInput<double, 4> in = truth_frame(k, 100, false);
  for (int i = 0; i < 2; ++i)
    in.sensors[i].q_world_sensor = multiply(
        in.sensors[i].q_world_sensor,
        rotation_increment<double>(
            Vec3<double>(std::sin(1.3 * k + i), std::cos(0.7 * k + 2 * i), std::sin(2.1 * k - i)) *
            0.02));
  *parent_missing = k >= 60 && k < 70;
  if (*parent_missing) in.sensors[0].flags = 0;
  return in;
}

TEST(SkeletonFilter, ParentSampleReferenceMeasuresAgainstTheParentsOwnSample) {
  TwoSegments body;
  FilterSettings settings;
  settings.rate_hz = 100;
  settings.parent_sample_reference = true;
  SkeletonFilter<double, 4> f;
  configure_two_segments(body, settings, &f);
  const RotationNoise<double> noise = rotation_noise_of(settings);
  const double dt = double(1.0f / settings.rate_hz);
  const double r_parent = kRParent, r_child = kRChild;
  RotationFilter<double> lone;
  SkeletonFilter<double, 4> estimate_reference;  // the paper's hierarchy, for contrast
  settings.parent_sample_reference = false;
  configure_two_segments(body, settings, &estimate_reference);
  double largest_difference = 0;
  for (int k = 0; k < 120; ++k) {
    bool parent_missing = false;
    const FrameInput<double, 4> in = noisy_frame_with_parent_gap(k, &parent_missing);
    f.step(in);
    estimate_reference.step(in);
    const Quat<double> reference =
        parent_missing ? f.q_world_segment(0) : normalized(in.sensors[0].q_world_sensor);
    const Quat<double> z = multiply(conjugate(reference), normalized(in.sensors[1].q_world_sensor));
    const double r = parent_missing ? r_child : r_child + r_parent;
    if (k == 0) {
      lone.reset(z, r, double(settings.initial_rate_variance));
    } else {
      lone.predict(noise, dt);
      lone.update_quaternion(z, r);
    }
    ASSERT_LT(angle_between_rad(f.q_parent_segment(1), lone.quaternion()), 1e-12) << k;
    ASSERT_LT((f.rate_rad_s(1) - lone.rate()).norm(), 1e-9) << k;
    EXPECT_LT(angle_between_rad(f.q_world_segment(1),
                                multiply(f.q_world_segment(0), f.q_parent_segment(1))),
              1e-12);
    // The root has no parent: the same either way.
    EXPECT_LT(angle_between_rad(f.q_world_segment(0), estimate_reference.q_world_segment(0)),
              1e-15);
    largest_difference =
        std::max(largest_difference,
                 angle_between_rad(f.q_parent_segment(1), estimate_reference.q_parent_segment(1)));
  }
  EXPECT_GT(largest_difference, 1e-3);  // the option does change the child
  EXPECT_TRUE(sensor_noise_settings(1.0f).parent_sample_reference);
  EXPECT_FALSE(FilterSettings{}.parent_sample_reference);
}

TEST(SkeletonFilter, ParentReferenceBlendMeasuresAgainstTheBlendOfEstimateAndSample) {
  TwoSegments body;
  FilterSettings settings;
  settings.rate_hz = 100;
  settings.parent_sample_reference = true;
  settings.parent_reference_blend = true;
  SkeletonFilter<double, 4> f;
  configure_two_segments(body, settings, &f);
  const RotationNoise<double> noise = rotation_noise_of(settings);
  const double dt = double(1.0f / settings.rate_hz);
  const double r_parent = kRParent, r_child = kRChild;
  // The root is a lone filter on its sample either way; the child one fed the blend's reference.
  RotationFilter<double> root, child;
  double smallest_weight = 1;
  for (int k = 0; k < 120; ++k) {
    bool parent_missing = false;
    const FrameInput<double, 4> in = noisy_frame_with_parent_gap(k, &parent_missing);
    f.step(in);
    const Quat<double> m_parent = normalized(in.sensors[0].q_world_sensor);
    const Quat<double> m_child = normalized(in.sensors[1].q_world_sensor);
    ParentSample<double> parent{m_parent, 0.0, 1.0};
    if (k == 0) {
      root.reset(m_parent, r_parent, double(settings.initial_rate_variance));
    } else {
      root.predict(noise, dt);
      parent.prior_variance = root.quaternion_variance();
      parent.gain = parent.prior_variance / (parent.prior_variance + r_parent);
      if (!parent_missing) root.update_quaternion(m_parent, r_parent);
    }
    ASSERT_LT(angle_between_rad(f.q_world_segment(0), root.quaternion()), 1e-12) << k;
    if (k == 0) {
      // A fresh start takes the sample as its reference.
      child.reset(multiply(conjugate(m_parent), m_child), r_child + r_parent,
                  double(settings.initial_rate_variance));
    } else {
      child.predict(noise, dt);
      Quat<double> reference = root.quaternion();
      double r = r_child;
      if (!parent_missing) {
        const ParentReference<double> b = blended_parent_reference(
            root.quaternion(), parent, r_parent, child.quaternion_variance(), r_child);
        reference = b.q_world;
        r = b.variance;
        smallest_weight = std::min(smallest_weight, double(b.sample_weight));
      }
      child.update_quaternion(multiply(conjugate(reference), m_child), r);
    }
    ASSERT_LT(angle_between_rad(f.q_parent_segment(1), child.quaternion()), 1e-12) << k;
    ASSERT_LT((f.rate_rad_s(1) - child.rate()).norm(), 1e-9) << k;
  }
  EXPECT_LT(smallest_weight, 0.95);  // the blend is not the sample alone
  EXPECT_TRUE(sensor_noise_settings(1.0f).parent_reference_blend);
  EXPECT_FALSE(FilterSettings{}.parent_reference_blend);
}

TEST(SkeletonFilter, PerSegmentUncertaintyIsAKnobOfThatSegmentOnly) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  ASSERT_EQ(f.configure(&body.model, FilterSettings{}), Status::kOk);
  EXPECT_EQ(f.set_measurement_uncertainty(1, 0.5), Status::kOk);
  EXPECT_EQ(f.set_measurement_uncertainty(2, 0.5), Status::kBadArgument);
  EXPECT_EQ(f.set_measurement_uncertainty(0, -1.0), Status::kBadArgument);
}

TEST(SkeletonFilter, ConfigureRejectsAnInvalidModel) {
  TwoSegments body;
  body.model.segments[1].parent = 3;
  SkeletonFilter<double, 4> f;
  EXPECT_EQ(f.configure(&body.model, FilterSettings{}), Status::kUnknownParent);
  EXPECT_EQ(f.configure(nullptr, FilterSettings{}), Status::kBadArgument);
}

}  // namespace
}  // namespace suitkf
