// The baselines of the accuracy evaluation (issue 7), each against its own definition: One Euro
// (Casiez et al., CHI 2012), exponential SLERP smoothing, the zero-phase Butterworth low-pass,
// the raw input; and our filter behind the same interface (real data: data/mocap/cmu, CMU
// Graphics Lab Motion Capture Database).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "suitkf/baselines/butterworth.hpp"
#include "suitkf/baselines/kalman_filter.hpp"
#include "suitkf/baselines/one_euro.hpp"
#include "suitkf/baselines/orientation_filter.hpp"
#include "suitkf/baselines/quat_ops.hpp"
#include "suitkf/baselines/slerp_smoother.hpp"
#include "suitkf/bvh/bvh.hpp"

namespace suitkf::baselines {
namespace {

constexpr double kRate = 120.0;

Quat<double> axis_angle(const Vec3<double>& axis, double angle) {
  return exp_map(axis.normalized() * angle);
}

Quat<double> random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return normalized(Quat<double>(n(rng), n(rng), n(rng), n(rng)));
}

// One segment rotating about a fixed axis at `speed_rad_s`.
OrientationTrack spinning(int frames, double speed_rad_s, const Quat<double>& start) {
  OrientationTrack t;
  t.segment_count = 1;
  t.rate_hz = kRate;
  for (int f = 0; f < frames; ++f)
    t.q_world.push_back(
        multiply(start, axis_angle(Vec3<double>(0.3, 1, -0.2), speed_rad_s * f / kRate)));
  return t;
}

TEST(OneEuro, SmoothingFactorIsThePapersFirstOrderAlpha) {
  // alpha = 1 / (1 + tau / Te): one half where tau = Te, i.e. fc = rate / (2 pi).
  EXPECT_NEAR(smoothing_factor(kRate / (2 * M_PI), kRate), 0.5, 1e-15);
  const double fc = 3.0, tau = 1 / (2 * M_PI * fc);
  EXPECT_NEAR(smoothing_factor(fc, kRate), 1 / (1 + tau * kRate), 1e-15);
}

TEST(OneEuro, ConstantInputPassesUnchanged) {
  std::mt19937_64 rng(7);
  const Quat<double> q = random_quat(rng);
  OneEuroQuat f(OneEuroParams{0.5, 0.8, 1.0});
  for (int i = 0; i < 600; ++i) {
    const Quat<double> out = f.step(q, kRate);
    ASSERT_LT(angle_between_rad(out, q), 1e-12) << "sample " << i;
  }
  EXPECT_DOUBLE_EQ(f.last_cutoff_hz(), 0.5);  // no speed, the minimum cutoff
}

TEST(OneEuro, CutoffRisesWithSpeedAsThePapersFormulaSays) {
  const OneEuroParams p{1.0, 0.4, 1.0};
  double previous = 0;
  for (double speed : {0.5, 2.0, 5.0, 9.0}) {
    OneEuroQuat f(p);
    const OrientationTrack t = spinning(int(4 * kRate), speed, quat_identity<double>());
    for (int i = 0; i < t.frame_count(); ++i) f.step(t.at(i, 0), kRate);
    // fc = min_cutoff + beta |edx|, edx the 1 Hz low-pass of the raw rate, settled after 4 s.
    EXPECT_NEAR(f.speed_estimate_rad_s(), speed, 1e-6 * speed);
    EXPECT_NEAR(f.last_cutoff_hz(), p.min_cutoff_hz + p.beta * speed, 1e-6);
    EXPECT_GT(f.last_cutoff_hz(), previous);
    previous = f.last_cutoff_hz();
  }
}

TEST(OneEuro, WithBetaZeroItIsSlerpSmoothingAtTheMinimumCutoffsAlpha) {
  std::mt19937_64 rng(3);
  OrientationTrack t = spinning(300, 3.0, random_quat(rng));
  std::normal_distribution<double> n(0, 0.05);
  for (auto& q : t.q_world) q = multiply(q, exp_map(Vec3<double>(n(rng), n(rng), n(rng))));
  OrientationTrack a, b;
  ASSERT_EQ(OneEuroFilter(OneEuroParams{2.0, 0.0, 1.0}).run(t, &a), Status::kOk);
  ASSERT_EQ(SlerpFilter(smoothing_factor(2.0, kRate)).run(t, &b), Status::kOk);
  for (int f = 0; f < t.frame_count(); ++f)
    ASSERT_LT(angle_between_rad(a.at(f, 0), b.at(f, 0)), 1e-12);
}

TEST(Slerp, StepResponseDecaysGeometricallyByOneMinusAlpha) {
  const double alpha = 0.15, step = 1.2;  // rad
  const Vec3<double> axis = Vec3<double>(1, -2, 0.5).normalized();
  const Quat<double> target = axis_angle(axis, step);
  SlerpSmoother s(alpha);
  s.step(quat_identity<double>());
  for (int n = 1; n <= 40; ++n) {
    const Quat<double> out = s.step(target);
    EXPECT_NEAR(angle_between_rad(out, target), step * std::pow(1 - alpha, n), 1e-12);
    // On the geodesic: the output's rotation axis stays the step's axis.
    EXPECT_NEAR(log_map(out).normalized().dot(axis), 1.0, 1e-12);
  }
}

// Amplitude and phase of the tone at f_hz in y over [first, last), by least squares.
void fit_tone(const std::vector<double>& y, double f_hz, int first, int last, double* gain,
              double* phase) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (int n = first; n < last; ++n) {
    const double s = std::sin(2 * M_PI * f_hz * n / kRate),
                 c = std::cos(2 * M_PI * f_hz * n / kRate);
    ss += s * s, cc += c * c, sc += s * c, ys += y[n] * s, yc += y[n] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  *gain = std::hypot(a, b);
  *phase = std::atan2(b, a);  // y = gain sin(w n + phase)
}

std::vector<double> tone(double f_hz, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * M_PI * f_hz * i / kRate);
  return x;
}

TEST(Butterworth, FiltfiltIsMinus3dBAtTheCutoffWithZeroPhase) {
  const double fc = 6.0;
  const Biquad f = butterworth_lowpass_for_filtfilt(fc, kRate);
  double gain = 0, phase = 0;
  fit_tone(filtfilt(f, tone(fc, 2400), 40), fc, 600, 1800, &gain, &phase);
  EXPECT_NEAR(20 * std::log10(gain), -3.0103, 1e-3);
  EXPECT_NEAR(phase, 0.0, 1e-6);
  // A tone well inside the pass band passes; one two octaves above is attenuated (-40 dB).
  fit_tone(filtfilt(f, tone(fc / 4, 2400), 40), fc / 4, 600, 1800, &gain, &phase);
  EXPECT_GT(20 * std::log10(gain), -0.05);
  fit_tone(filtfilt(f, tone(fc * 4, 2400), 40), fc * 4, 600, 1800, &gain, &phase);
  EXPECT_LT(20 * std::log10(gain), -38.0);
}

TEST(Butterworth, OnePassIsMinus3dBAtTheCutoffAndLagsAQuarterPeriod) {
  // The design itself: a 2nd-order Butterworth is -3 dB and -90 degrees at its cutoff; the
  // backward pass of filtfilt cancels exactly this phase.
  const double fc = 10.0;
  double gain = 0, phase = 0;
  fit_tone(filter_forward(butterworth_lowpass(fc, kRate), tone(fc, 2400)), fc, 600, 1800, &gain,
           &phase);
  EXPECT_NEAR(20 * std::log10(gain), -3.0103, 1e-3);
  EXPECT_NEAR(phase, -M_PI / 2, 1e-6);
}

TEST(Butterworth, ConstantInputPassesUnchangedToTheEnds) {
  const std::vector<double> x(100, 0.37);
  const std::vector<double> y = filtfilt(butterworth_lowpass_for_filtfilt(2.0, kRate), x, 120);
  for (double v : y) ASSERT_NEAR(v, 0.37, 1e-12);
}

TEST(Butterworth, QuaternionSignFlipsInTheInputDoNotChangeTheOutput) {
  std::mt19937_64 rng(11);
  OrientationTrack t = spinning(400, 2.5, random_quat(rng)), flipped = t;
  for (int f = 0; f < t.frame_count(); f += 3) flipped.at(f, 0) = -flipped.at(f, 0);
  OrientationTrack a, b;
  const ButterworthFilter bw(4.0);
  ASSERT_EQ(bw.run(t, &a), Status::kOk);
  ASSERT_EQ(bw.run(flipped, &b), Status::kOk);
  for (int f = 0; f < t.frame_count(); ++f) {
    ASSERT_LT(angle_between_rad(a.at(f, 0), b.at(f, 0)), 1e-9);
    // A slow spin lies far inside the pass band: the output follows it (no lag, no jump).
    ASSERT_LT(angle_between_rad(a.at(f, 0), t.at(f, 0)), 1e-3) << f;
  }
}

TEST(Baselines, MissingSamplesHoldAndMalformedInputIsAnError) {
  OrientationTrack t = spinning(10, 1.0, quat_identity<double>());
  t.present.assign(10, 1);
  t.present[4] = 0;
  OrientationTrack out;
  ASSERT_EQ(RawInput().run(t, &out), Status::kOk);
  EXPECT_LT(angle_between_rad(out.at(4, 0), t.at(3, 0)), 1e-15);
  EXPECT_LT(angle_between_rad(out.at(5, 0), t.at(5, 0)), 1e-15);
  EXPECT_EQ(SlerpFilter(0.0).run(t, &out), Status::kBadArgument);
  EXPECT_EQ(ButterworthFilter(70.0).run(t, &out), Status::kBadArgument);  // above Nyquist
  EXPECT_EQ(OneEuroFilter(OneEuroParams{0.0, 0, 1}).run(t, &out), Status::kBadArgument);
  OrientationTrack bad = t;
  bad.q_world.pop_back();
  bad.segment_count = 3;
  EXPECT_EQ(RawInput().run(bad, &out), Status::kBadArgument);
  bad = t;
  bad.q_world[2][1] = std::nan("");
  EXPECT_EQ(OneEuroFilter(OneEuroParams{}).run(bad, &out), Status::kBadArgument);
}

TEST(KalmanFilterAdapter, ZeroUncertaintyReproducesARealClipThroughTheInterface) {
  const bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
  ASSERT_TRUE(r.ok());
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  ASSERT_EQ(edit::body_model_from_clip(r.clip, edit::ClipUnits{}, model.get()), Status::kOk);
  OrientationTrack t;
  t.segment_count = model->count;
  t.rate_hz = 120;
  for (const auto& frame : edit::clip_global_rotations(r.clip))
    for (const Eigen::Quaterniond& q : frame) t.q_world.emplace_back(q.w(), q.x(), q.y(), q.z());
  KalmanVariant v;
  v.settings.measurement_uncertainty = 0;
  v.constraints = false;
  OrientationTrack out;
  ASSERT_EQ(KalmanFilter(model.get(), v, "ours").run(t, &out), Status::kOk);
  double worst = 0;
  for (size_t i = 0; i < t.q_world.size(); ++i)
    worst = std::max(worst, angle_between_rad(out.q_world[i], t.q_world[i]));
  EXPECT_LT(worst, 1e-5);
  // With the default uncertainty it smooths: the output moves off the input.
  v.settings.measurement_uncertainty = 0.005f;
  ASSERT_EQ(KalmanFilter(model.get(), v, "ours").run(t, &out), Status::kOk);
  worst = 0;
  for (size_t i = 0; i < t.q_world.size(); ++i)
    worst = std::max(worst, angle_between_rad(out.q_world[i], t.q_world[i]));
  EXPECT_GT(worst, 1e-3);
}

// Only the "with the sensors' gyro" variant reads the track's rates: without it the rates change
// nothing, bit for bit; with exact rates and noisy orientations the output is closer to the truth.
TEST(KalmanFilterAdapter, TheGyroIsFusedOnlyWhenAsked) {
  const bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
  ASSERT_TRUE(r.ok());
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  ASSERT_EQ(edit::body_model_from_clip(r.clip, edit::ClipUnits{}, model.get()), Status::kOk);
  OrientationTrack truth;
  truth.segment_count = model->count;
  truth.rate_hz = 120;
  // From the capture's first frame: the rate across the converter's T-pose frame 0 and the
  // capture (a whole-body jump, 90 degrees in a frame) is no motion a gyro could measure.
  const auto frames = edit::clip_global_rotations(r.clip);
  for (size_t f = 1; f < frames.size(); ++f)
    for (const Eigen::Quaterniond& q : frames[f])
      truth.q_world.emplace_back(q.w(), q.x(), q.y(), q.z());
  const int n = truth.segment_count;
  OrientationTrack noisy = truth;
  noisy.rate_rad_s.assign(truth.q_world.size(), Vec3<double>::Zero());
  uint64_t state = 12345;
  auto uniform = [&state] {  // a small LCG: the test needs noise, not a distribution
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53) - 0.5;
  };
  for (int f = 0; f < truth.frame_count(); ++f)
    for (int j = 0; j < n; ++j) {
      const Vec3<double> e(uniform(), uniform(), uniform());
      noisy.at(f, j) = multiply(rotation_increment<double>(e * 0.1), truth.at(f, j));
      if (f > 0) {
        const Quat<double> d = multiply(conjugate(truth.at(f - 1, j)), truth.at(f, j));
        noisy.rate_rad_s[noisy.index(f, j)] = log_map(d) * 120.0;
      }
    }
  OrientationTrack no_rates = noisy;
  no_rates.rate_rad_s.clear();
  // Exact rates take off most of the squared error of the global orientations: measured 18.4 to
  // 6.7 rad^2 against the parent's estimate (the paper's hierarchy; required: half), 39.5 to 7.5
  // against the parent's sample (required: a quarter), 23.1 to 6.9 against the blend of the two
  // (sensor_noise_settings; required: a tenth). (Session 7, from the T-pose frame on, whose jump
  // dominated every figure: 53.1 to 31.9 against the sample, 28.3 to 22.3 against the blend.)
  enum Reference { kEstimate, kSample, kBlend };
  for (const Reference reference : {kEstimate, kSample, kBlend}) {
    KalmanVariant v;
    v.settings = sensor_noise_settings(3.0f);
    v.settings.parent_sample_reference = reference != kEstimate;
    v.settings.parent_reference_blend = reference == kBlend;
    v.constraints = false;
    OrientationTrack a, b, c;
    ASSERT_EQ(KalmanFilter(model.get(), v, "ours").run(noisy, &a), Status::kOk);
    ASSERT_EQ(KalmanFilter(model.get(), v, "ours").run(no_rates, &b), Status::kOk);
    EXPECT_TRUE(a.q_world == b.q_world);
    v.gyro = true;
    ASSERT_EQ(KalmanFilter(model.get(), v, "ours").run(noisy, &c), Status::kOk);
    double without = 0, with = 0;
    for (size_t i = 0; i < truth.q_world.size(); ++i) {
      without += std::pow(angle_between_rad(a.q_world[i], truth.q_world[i]), 2);
      with += std::pow(angle_between_rad(c.q_world[i], truth.q_world[i]), 2);
    }
    std::printf("reference %d: squared error %.2f rad^2 without the gyro, %.2f with it\n",
                int(reference), without, with);
    const double required[] = {0.5, 0.75, 0.9};
    EXPECT_LT(with, required[reference] * without) << reference << ": " << with << " " << without;
  }
}

}  // namespace
}  // namespace suitkf::baselines
