#include "suitkf/baselines/butterworth.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::baselines {
namespace {

// Winter's correction for a 2nd-order filter run twice: |H|^4 = 1/2 where
// (f / fc_design)^4 = sqrt(2) - 1.
const double kFiltfiltCorrection = std::pow(std::sqrt(2.0) - 1.0, 0.25);

// The bilinear-transform Butterworth section for the prewarped analog cutoff K = tan(pi fc/fs).
Biquad from_prewarped(double k) {
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad f;
  f.b0 = k * k * norm;
  f.b1 = 2.0 * f.b0;
  f.b2 = f.b0;
  f.a1 = 2.0 * (k * k - 1.0) * norm;
  f.a2 = (1.0 - std::sqrt(2.0) * k + k * k) * norm;
  return f;
}

bool valid(double cutoff_hz, double rate_hz) {
  return cutoff_hz > 0 && rate_hz > 0 && cutoff_hz < 0.5 * rate_hz;
}

}  // namespace

Biquad butterworth_lowpass(double cutoff_hz, double rate_hz) {
  if (!valid(cutoff_hz, rate_hz)) return Biquad{};
  return from_prewarped(std::tan(M_PI * cutoff_hz / rate_hz));
}

Biquad butterworth_lowpass_for_filtfilt(double cutoff_hz, double rate_hz) {
  if (!valid(cutoff_hz, rate_hz)) return Biquad{};
  return from_prewarped(std::tan(M_PI * cutoff_hz / rate_hz) / kFiltfiltCorrection);
}

std::vector<double> filter_forward(const Biquad& f, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  if (x.empty()) return y;
  // Transposed direct form II at rest on x[0]: the DC gain is 1, so y = x = x[0] throughout.
  double z1 = (1.0 - f.b0) * x[0], z2 = (f.b2 - f.a2) * x[0];
  for (size_t n = 0; n < x.size(); ++n) {
    y[n] = f.b0 * x[n] + z1;
    z1 = f.b1 * x[n] - f.a1 * y[n] + z2;
    z2 = f.b2 * x[n] - f.a2 * y[n];
  }
  return y;
}

std::vector<double> filtfilt(const Biquad& f, const std::vector<double>& x, int pad) {
  const int n = static_cast<int>(x.size());
  if (n == 0) return {};
  pad = std::clamp(pad, 0, n - 1);
  std::vector<double> ext;
  ext.reserve(size_t(n + 2 * pad));
  for (int k = pad; k >= 1; --k) ext.push_back(2.0 * x[0] - x[k]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int k = 1; k <= pad; ++k) ext.push_back(2.0 * x[n - 1] - x[n - 1 - k]);
  std::vector<double> y = filter_forward(f, ext);
  std::reverse(y.begin(), y.end());
  y = filter_forward(f, y);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + pad, y.begin() + pad + n);
}

Status ButterworthFilter::run(const OrientationTrack& in, OrientationTrack* out) const {
  const Status st = check_track(in);
  if (st != Status::kOk) return st;
  if (!valid(cutoff_hz_, in.rate_hz)) return Status::kBadArgument;
  *out = output_like(in);
  const Biquad f = butterworth_lowpass_for_filtfilt(cutoff_hz_, in.rate_hz);
  // Pad by two periods of the cutoff: the section settles well within that.
  const int pad = static_cast<int>(std::ceil(2.0 * in.rate_hz / cutoff_hz_));
  const int frames = in.frame_count();
  std::vector<double> channel[4];
  for (auto& c : channel) c.resize(size_t(frames));
  for (int s = 0; s < in.segment_count; ++s) {
    // Missing samples hold the last one; signs follow the previous sample so no channel jumps.
    Quat<double> last = quat_identity<double>();
    bool seen = false;
    for (int t = 0; t < frames; ++t) {
      if (in.has(t, s)) {
        const Quat<double> q = normalized(in.at(t, s));
        last = seen ? nearest_sign(q, last) : q;
        seen = true;
      }
      for (int c = 0; c < 4; ++c) channel[c][size_t(t)] = last[c];
    }
    for (auto& c : channel) c = filtfilt(f, c, pad);
    for (int t = 0; t < frames; ++t) {
      const Quat<double> q(channel[0][t], channel[1][t], channel[2][t], channel[3][t]);
      out->at(t, s) = normalized(q);
    }
  }
  return Status::kOk;
}

}  // namespace suitkf::baselines
