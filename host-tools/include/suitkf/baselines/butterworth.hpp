// A zero-phase Butterworth low-pass, the offline filter of animation and biomechanics tools: a
// 2nd-order section run forward and then backward over the whole sequence (filtfilt), on each
// quaternion component after the sequence's signs are made continuous (q and -q are one
// rotation; a sign flip would otherwise be a step), renormalised afterwards.
//
// Design: the bilinear transform with the cutoff prewarped, K = tan(pi fc / fs). A forward and
// backward pass squares the magnitude, so for filtfilt the analog cutoff is divided by Winter's
// correction (sqrt(2) - 1)^(1/4) = 0.802 (D. A. Winter, "Biomechanics and Motor Control of Human
// Movement", 4th ed., 2009, sec. 3.4.4.3): the combined response is then -3 dB at fc.
#pragma once

#include <vector>

#include "suitkf/baselines/orientation_filter.hpp"

namespace suitkf::baselines {

// y_n = b0 x_n + b1 x_{n-1} + b2 x_{n-2} - a1 y_{n-1} - a2 y_{n-2}
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// Single pass: -3 dB at cutoff_hz. Needs 0 < cutoff_hz < rate_hz / 2 (else the identity).
Biquad butterworth_lowpass(double cutoff_hz, double rate_hz);
// For filtfilt: the forward-backward response is -3 dB at cutoff_hz.
Biquad butterworth_lowpass_for_filtfilt(double cutoff_hz, double rate_hz);

// One causal pass, the state started at rest on x[0] (no start-up transient on a constant).
std::vector<double> filter_forward(const Biquad& f, const std::vector<double>& x);
// Forward then backward, with the ends extended by odd reflection (2 x[0] - x[k]) over `pad`
// samples so that both passes start settled.
std::vector<double> filtfilt(const Biquad& f, const std::vector<double>& x, int pad);

class ButterworthFilter : public OrientationFilter {
 public:
  explicit ButterworthFilter(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}
  std::string name() const override { return "Butterworth filtfilt"; }
  bool causal() const override { return false; }
  Status run(const OrientationTrack& in, OrientationTrack* out) const override;
  double cutoff_hz() const { return cutoff_hz_; }

 private:
  double cutoff_hz_;
};

}  // namespace suitkf::baselines
