#include "suitkf/simrun/resample.hpp"

#include <cmath>

namespace suitkf::simrun {

std::vector<Eigen::Quaterniond> sample_at(const OrientationSeq& in, double rate_hz, double t_s) {
  if (in.empty()) return {};
  const int last = static_cast<int>(in.size()) - 1;
  const double x = t_s * rate_hz;
  if (x <= 0) return in[0];
  if (x >= last) return in[last];
  const int f = static_cast<int>(std::floor(x));
  const double u = x - f;
  std::vector<Eigen::Quaterniond> out(in[f].size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = in[f][i].slerp(u, in[f + 1][i]).normalized();
  return out;
}

OrientationSeq resample(const OrientationSeq& in, double from_hz, double to_hz, int count) {
  OrientationSeq out;
  out.reserve(count);
  for (int k = 0; k < count; ++k) out.push_back(sample_at(in, from_hz, k / to_hz));
  return out;
}

int resampled_count(int frames, double from_hz, double to_hz) {
  if (frames <= 0) return 0;
  // The small margin keeps an exact multiple (1 s at 120 Hz -> 100 Hz) from losing its last frame.
  return static_cast<int>(std::floor((frames - 1) / from_hz * to_hz + 1e-9)) + 1;
}

}  // namespace suitkf::simrun
