#include "suitkf/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace suitkf::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Quaterniond exp_map(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Eigen::Vector3d log_map(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.axis() * aa.angle();
}

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.norm() > 1e-9 ? v.normalized() : Eigen::Vector3d::UnitX();
}

// Frames at which Poisson events of `rate_hz` start, each lasting `length` frames (>= 1):
// marks[f] = true while one is active.
std::vector<bool> poisson_windows(std::mt19937_64& rng, int frames, double rate_hz, double dt,
                                  int length) {
  std::vector<bool> marks(frames, false);
  if (rate_hz <= 0) return marks;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double p = 1.0 - std::exp(-rate_hz * dt);
  for (int f = 0; f < frames; ++f) {
    if (u(rng) >= p) continue;
    for (int k = f; k < frames && k < f + length; ++k) marks[k] = true;
  }
  return marks;
}

// The true orientation at fractional frame `t` (clamped), by slerp between neighbours.
Eigen::Quaterniond truth_at(const std::vector<std::vector<Eigen::Quaterniond>>& q, int segment,
                            double t) {
  const int last = static_cast<int>(q.size()) - 1;
  if (t <= 0) return q[0][segment];
  if (t >= last) return q[last][segment];
  const int f = static_cast<int>(t);
  return q[f][segment].slerp(t - f, q[f + 1][segment]);
}

Eigen::Quaterniond quantize(const Eigen::Quaterniond& q, int bits) {
  if (bits <= 0) return q;
  const double scale = std::ldexp(1.0, bits);
  Eigen::Quaterniond r;
  r.coeffs() = (q.coeffs() * scale).array().round().matrix() / scale;
  return r;
}

// Each frame's heading error (rad about the world's vertical), and whether a disturbance acts
// (sensor_model.hpp). Its own generator, so that the other errors draw as they did without it.
std::vector<double> heading_errors(std::mt19937_64& rng, int frames, double dt,
                                   const SensorModelParams& p, std::vector<bool>* disturbed) {
  std::vector<double> out(size_t(frames), 0.0);
  disturbed->assign(size_t(frames), false);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double offset = p.heading_offset_deg > 0 ? u(rng) * p.heading_offset_deg * kDegToRad : 0;
  double walk = 0;
  const double step = p.heading_walk_deg_per_sqrt_s * kDegToRad * std::sqrt(dt);
  std::vector<int> starts;
  if (p.heading_disturbance_at_s > 0 && dt > 0)
    starts.push_back(static_cast<int>(std::lround(p.heading_disturbance_at_s / dt)));
  if (p.heading_disturbance_rate_hz > 0) {
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    const double pr = 1.0 - std::exp(-p.heading_disturbance_rate_hz * dt);
    for (int f = 0; f < frames; ++f)
      if (chance(rng) < pr) starts.push_back(f);
  }
  std::vector<double> sign;
  for (size_t k = 0; k < starts.size(); ++k) sign.push_back(gauss(rng) < 0 ? -1.0 : 1.0);
  const double length = p.heading_disturbance_s,
               ramp = std::min(p.heading_disturbance_ramp_s, 0.5 * p.heading_disturbance_s);
  for (int f = 0; f < frames; ++f) {
    if (step > 0) walk += gauss(rng) * step;
    double disturbance = 0;
    for (size_t k = 0; k < starts.size(); ++k) {
      const double t = (f - starts[k]) * dt;
      if (t < 0 || t >= length) continue;
      const double share = ramp > 0 ? std::min({1.0, t / ramp, (length - t) / ramp}) : 1.0;
      disturbance += sign[k] * share * p.heading_disturbance_deg * kDegToRad;
      (*disturbed)[size_t(f)] = true;
    }
    out[size_t(f)] = offset + walk + disturbance;
  }
  return out;
}

bool has_heading_error(const SensorModelParams& p) {
  return p.heading_offset_deg > 0 || p.heading_walk_deg_per_sqrt_s > 0 ||
         ((p.heading_disturbance_rate_hz > 0 || p.heading_disturbance_at_s > 0) &&
          p.heading_disturbance_deg > 0 && p.heading_disturbance_s > 0);
}

}  // namespace

SensorStream simulate_sensors(const std::vector<std::vector<Eigen::Quaterniond>>& q_world_segment,
                              const std::vector<SensorSite>& sites, double frame_time_s,
                              const SensorModelParams& p, uint64_t seed) {
  SensorStream out;
  const int frames = static_cast<int>(q_world_segment.size());
  const int n = static_cast<int>(sites.size());
  out.readings.assign(frames, std::vector<SensorReading>(n));
  const double dt = frame_time_s;
  const double latency_frames = dt > 0 ? p.latency_s / dt : 0.0;
  const int twist_len = std::max(1, static_cast<int>(std::lround(p.twist_duration_s / dt)));
  const int dropout_len = std::max(1, static_cast<int>(std::lround(p.dropout_duration_s / dt)));
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int s = 0; s < n; ++s) {
    // One generator per sensor, seeded from (seed, index): adding a sensor changes no other.
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                      static_cast<uint32_t>(s)};
    std::mt19937_64 rng(seq);
    const Eigen::Quaterniond mount = exp_map(random_unit(rng) * p.mounting_deg * kDegToRad);
    out.q_sensor_segment.push_back(mount);
    const std::vector<bool> spikes = poisson_windows(rng, frames, p.spike_rate_hz, dt, 1);
    const std::vector<bool> twists = poisson_windows(rng, frames, p.twist_rate_hz, dt, twist_len);
    const std::vector<bool> drops =
        poisson_windows(rng, frames, p.dropout_rate_hz, dt, dropout_len);
    std::vector<double> heading;
    std::vector<bool> disturbed;
    if (has_heading_error(p)) {
      std::seed_seq heading_seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                                static_cast<uint32_t>(s), 0x48454144u /* "HEAD" */};
      std::mt19937_64 heading_rng(heading_seq);
      heading = heading_errors(heading_rng, frames, dt, p, &disturbed);
    }
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();
    double twist_sign = 1.0;
    const int seg = sites[s].segment;
    for (int f = 0; f < frames; ++f) {
      SensorReading& r = out.readings[f][s];
      const Eigen::Quaterniond truth = truth_at(q_world_segment, seg, f - latency_frames);
      Eigen::Quaterniond q_segment = truth;
      if (twists[f]) {
        if (f == 0 || !twists[f - 1]) twist_sign = gauss(rng) < 0 ? -1.0 : 1.0;
        q_segment =
            q_segment * exp_map(sites[s].twist_axis_segment * twist_sign * p.twist_deg * kDegToRad);
        r.faults |= kFaultTwist;
      }
      Eigen::Quaterniond q = q_segment * mount.conjugate();
      bias += Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) *
              (p.bias_walk_deg_per_sqrt_s * kDegToRad * std::sqrt(dt));
      const Eigen::Vector3d noise =
          Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * (p.noise_deg * kDegToRad);
      q = exp_map(noise) * exp_map(bias) * q;
      if (!heading.empty()) {
        q = Eigen::Quaterniond(Eigen::AngleAxisd(heading[size_t(f)], Eigen::Vector3d::UnitY())) * q;
        if (disturbed[size_t(f)]) r.faults |= kFaultHeadingDisturbance;
      }
      if (spikes[f]) {
        q = exp_map(random_unit(rng) * p.spike_deg * kDegToRad) * q;
        r.faults |= kFaultSpike;
      }
      r.q_world_sensor = quantize(q.normalized(), p.quantization_bits);
      if (p.gyro) {
        const Eigen::Quaterniond a =
            truth_at(q_world_segment, seg, f - latency_frames - 1) * mount.conjugate();
        const Eigen::Quaterniond b = truth * mount.conjugate();
        const Eigen::Vector3d w = f > 0 && dt > 0 ? Eigen::Vector3d(log_map(a.conjugate() * b) / dt)
                                                  : Eigen::Vector3d::Zero();
        r.rate_sensor_rad_s =
            w + Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * p.gyro_noise_rad_s;
        r.has_rate = true;
      }
      r.present = !drops[f];
      if (drops[f]) r.faults |= kFaultDropout;
    }
  }
  return out;
}

}  // namespace suitkf::sim
