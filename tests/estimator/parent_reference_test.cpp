// The blended parent reference (parent_reference.hpp) against its definition: the noise ratio
// against a simulated alpha-beta filter, the blend weight against a search of the error it
// models, the blend against its prior/sample form, its limits, and float and Fixed32 against
// double.
#include "suitkf/estimator/parent_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/rotation_model.hpp"

namespace suitkf {
namespace {

// The joint-angle error a reference of sample share v leaves (the header's model).
double modelled_error(double v, double k, double child_r, double parent_r, double prior) {
  return k * (child_r + v * v * parent_r) + (1 - v) * (1 - v) * prior;
}

TEST(ParentReference, NoiseRatioIsThatOfASimulatedSteadyStateAlphaBetaFilter) {
  for (double alpha : {0.05, 0.2, 0.5, 0.8}) {
    const double beta = alpha * alpha / (2 - alpha);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    double x = 0, v = 0, sum2 = 0;
    const int warmup = 2000, n = 400000;
    for (int t = 0; t < warmup + n; ++t) {
      const double predicted = x + v;
      const double residual = noise(rng) - predicted;  // the truth is 0: the input is the noise
      x = predicted + alpha * residual;
      v += beta * residual;
      if (t >= warmup) sum2 += x * x;
    }
    const double simulated = sum2 / n;
    EXPECT_NEAR(constant_velocity_noise_ratio(alpha), simulated, 0.02 * simulated) << alpha;
  }
  EXPECT_EQ(constant_velocity_noise_ratio(0.0), 0.0);
  EXPECT_EQ(constant_velocity_noise_ratio(1.0), 1.0);
}

TEST(ParentReference, SampleWeightMinimisesTheJointErrorItModels) {
  const Quat<double> q = quat_identity<double>();
  for (double prior : {1e-5, 3e-4, 2e-3})
    for (double parent_r : {1e-4, 7e-4, 7e-3})
      for (double child_prior : {1e-5, 1e-3}) {
        const double child_r = 5e-4;
        const ParentReference<double> b = blended_parent_reference(
            q, ParentSample<double>{q, prior, 0.1}, parent_r, child_prior, child_r);
        const double gain = child_prior / (child_prior + child_r + parent_r);
        const double k = constant_velocity_noise_ratio(gain);
        double best = 0, best_error = 1e30;
        for (int i = 0; i <= 100000; ++i) {
          const double v = i / 100000.0;
          const double e = modelled_error(v, k, child_r, parent_r, prior);
          if (e < best_error) best_error = e, best = v;
        }
        EXPECT_NEAR(b.sample_weight, best, 2e-5) << prior << " " << parent_r << " " << child_prior;
        // The variance it declares is the reference's error plus the child's own noise.
        const double v = b.sample_weight;
        EXPECT_NEAR(b.variance, child_r + v * v * parent_r + (1 - v) * (1 - v) * prior, 1e-12);
      }
}

TEST(ParentReference, TheBlendOfPosteriorAndSampleIsTheBlendOfPriorAndSample) {
  // The parent's prior and sample 2 degrees apart; its posterior holds its gain of the sample.
  const Quat<double> prior_q = rotation_increment<double>(Vec3<double>(0.01, -0.02, 0.015));
  const Quat<double> sample = rotation_increment<double>(Vec3<double>(-0.012, 0.005, 0.03));
  const double prior = 1e-3, parent_r = 2e-3, gain = prior / (prior + parent_r);
  const Quat<double> posterior = normalized(Quat<double>(prior_q * (1 - gain) + sample * gain));
  const ParentReference<double> b = blended_parent_reference(
      posterior, ParentSample<double>{sample, prior, gain}, parent_r, 4e-4, 5e-4);
  ASSERT_GT(b.sample_weight, gain);  // between the posterior and the sample
  ASSERT_LT(b.sample_weight, 1.0);
  const Quat<double> expected =
      normalized(Quat<double>(prior_q * (1 - b.sample_weight) + sample * b.sample_weight));
  // Equal up to the posterior's renormalisation, second order in the 2 degrees.
  EXPECT_LT(angle_between_rad(b.q_world, expected), 1e-5);
  // Either sign of the posterior is the same rotation.
  const ParentReference<double> flipped = blended_parent_reference(
      Quat<double>(-posterior), ParentSample<double>{sample, prior, gain}, parent_r, 4e-4, 5e-4);
  EXPECT_LT(angle_between_rad(flipped.q_world, b.q_world), 1e-12);
}

TEST(ParentReference, LimitsAreTheSampleAndTheEstimate) {
  const Quat<double> estimate = rotation_increment<double>(Vec3<double>(0.02, 0, 0));
  const Quat<double> sample = rotation_increment<double>(Vec3<double>(0, 0.03, 0));
  const double parent_r = 2e-3, child_r = 5e-4;
  // A parent that knows nothing before its sample: the sample, with the two sensors' variance.
  ParentReference<double> b = blended_parent_reference(
      estimate, ParentSample<double>{sample, 1e6, 0.5}, parent_r, 1e-3, child_r);
  EXPECT_LT(angle_between_rad(b.q_world, sample), 1e-6);
  EXPECT_NEAR(b.variance, child_r + parent_r, 1e-8);
  // A fresh start (gain 1): the sample.
  b = blended_parent_reference(estimate, ParentSample<double>{sample, 1e-4, 1.0}, parent_r, 1e-3,
                               child_r);
  EXPECT_LT(angle_between_rad(b.q_world, sample), 1e-12);
  EXPECT_NEAR(b.variance, child_r + parent_r, 1e-12);
  // A parent whose prediction is exact: its estimate, with the child's variance alone.
  b = blended_parent_reference(estimate, ParentSample<double>{sample, 0.0, 0.0}, parent_r, 1e-3,
                               child_r);
  EXPECT_LT(angle_between_rad(b.q_world, estimate), 1e-12);
  EXPECT_NEAR(b.variance, child_r, 1e-12);
  // No spread on either side (uncertainty 0 everywhere): the sample.
  b = blended_parent_reference(estimate, ParentSample<double>{sample, 0.0, 0.0}, 0.0, 0.0, 0.0);
  EXPECT_LT(angle_between_rad(b.q_world, sample), 1e-12);
}

template <class S>
Quat<double> to_double(const Quat<S>& q) {
  return Quat<double>(double(q[0]), double(q[1]), double(q[2]), double(q[3]));
}

template <class S>
Quat<S> from_double(const Quat<double>& q) {
  return Quat<S>(S(q[0]), S(q[1]), S(q[2]), S(q[3]));
}

TEST(ParentReference, FloatAndFixedPointMatchDouble) {
  const Quat<double> estimate = rotation_increment<double>(Vec3<double>(0.02, -0.01, 0));
  const Quat<double> sample = rotation_increment<double>(Vec3<double>(0, 0.03, 0.01));
  // The evaluation's magnitudes at 3 degrees of noise: variances of a few 1e-3.
  const double prior = 2e-3, parent_r = 6.9e-3, gain = prior / (prior + parent_r);
  const ParentReference<double> d = blended_parent_reference(
      estimate, ParentSample<double>{sample, prior, gain}, parent_r, 3e-3, 6.9e-3);
  const ParentReference<float> f = blended_parent_reference(
      from_double<float>(estimate),
      ParentSample<float>{from_double<float>(sample), float(prior), float(gain)}, float(parent_r),
      3e-3f, 6.9e-3f);
  const ParentReference<Fixed32> x = blended_parent_reference(
      from_double<Fixed32>(estimate),
      ParentSample<Fixed32>{from_double<Fixed32>(sample), Fixed32(prior), Fixed32(gain)},
      Fixed32(parent_r), Fixed32(3e-3), Fixed32(6.9e-3));
  EXPECT_LT(angle_between_rad(to_double(f.q_world), d.q_world), 1e-6);
  EXPECT_NEAR(double(f.variance), d.variance, 1e-8);
  EXPECT_NEAR(double(f.sample_weight), d.sample_weight, 1e-6);
  EXPECT_LT(angle_between_rad(to_double(x.q_world), d.q_world), 1e-5);
  EXPECT_NEAR(double(x.variance), d.variance, 2e-6);
  EXPECT_NEAR(double(x.sample_weight), d.sample_weight, 1e-3);
}

}  // namespace
}  // namespace suitkf
