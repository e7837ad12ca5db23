// The simulated suit's sensors: what a body-worn orientation sensor reports for a segment whose
// true orientation is known (a mocap clip's ground truth). Seeded and reproducible: the same
// parameters, seed and input give the same readings, bit for bit.
//
// Per sensor, in this order: the true orientation delayed by the latency; the fixed mounting
// rotation (q_world_sensor = q_world_segment * q_sensor_segment^-1); a slowly drifting bias
// (a random walk of a world-frame rotation vector); white noise (a world-frame rotation vector,
// Gaussian per axis); spikes (a single sample rotated far off, random axis) and twists (a burst
// of samples rotated about the segment's long axis, the capture errors of the paper's figure 8);
// dropouts (no sample); a heading error (a turn about the world's vertical, +Y: a constant offset,
// a random walk and magnetic disturbances, as a sensor without a magnetometer or near steel errs
// while its accelerometer keeps the tilt); and quantisation of the quaternion components as the
// wire carries them. The gyro (optional) sees the true rate in the sensor frame plus white noise.
//
// Heading, for scale: the BNO080's game rotation vector (no magnetometer) drifts 0.5 deg/min in
// heading in motion, and its magnetometer-aided rotation vector is "typically accurate to 5 deg"
// in practice, "highly dependent on the environmental conditions" (Hillcrest Labs, BNO080
// Datasheet 1000-3927, Oct. 2017, 6.7, figure 6-12). A heading walk of w deg/sqrt(s) is off by
// w sqrt(t) RMS after t s: 0.3 gives 7 deg after ten minutes.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::sim {

struct SensorModelParams {
  double mounting_deg = 0.0;              // magnitude of each sensor's mounting rotation
  double noise_deg = 0.5;                 // white orientation noise, std per axis
  double bias_walk_deg_per_sqrt_s = 0.0;  // orientation bias random walk
  double spike_rate_hz = 0.0;             // single-sample outliers per second per sensor
  double spike_deg = 25.0;
  double twist_rate_hz = 0.0;  // twist bursts per second per sensor
  double twist_deg = 40.0;
  double twist_duration_s = 0.1;
  double dropout_rate_hz = 0.0;  // dropouts per second per sensor
  double dropout_duration_s = 0.05;
  double latency_s = 0.0;
  int quantization_bits = 14;  // fraction bits of the quaternion components; 0: none
  bool gyro = false;
  double gyro_noise_rad_s = 0.02;
  // Heading (about the world's vertical; none by default). Each sensor's constant offset is drawn
  // uniformly within +-heading_offset_deg.
  double heading_offset_deg = 0.0;
  double heading_walk_deg_per_sqrt_s = 0.0;
  // Magnetic disturbances: the heading turns by +-heading_disturbance_deg (sign drawn per episode),
  // ramping in and out over heading_disturbance_ramp_s, for heading_disturbance_s in all; Poisson
  // at heading_disturbance_rate_hz, and one at heading_disturbance_at_s (0: none).
  double heading_disturbance_rate_hz = 0.0;
  double heading_disturbance_at_s = 0.0;
  double heading_disturbance_deg = 30.0;
  double heading_disturbance_s = 10.0;
  double heading_disturbance_ramp_s = 1.0;
};

struct SensorReading {
  bool present = false;
  Eigen::Quaterniond q_world_sensor = Eigen::Quaterniond::Identity();
  bool has_rate = false;
  Eigen::Vector3d rate_sensor_rad_s = Eigen::Vector3d::Zero();
  // What went wrong in this sample on purpose (for reports): 0 none, or the kFault* bits.
  uint8_t faults = 0;
};

inline constexpr uint8_t kFaultSpike = 0x01;
inline constexpr uint8_t kFaultTwist = 0x02;
inline constexpr uint8_t kFaultDropout = 0x04;
inline constexpr uint8_t kFaultHeadingDisturbance = 0x08;

// One segment with a sensor: the axis a twist turns about (the bone's direction in the segment
// frame, unit length).
struct SensorSite {
  int segment = 0;
  Eigen::Vector3d twist_axis_segment = Eigen::Vector3d::UnitY();
};

struct SensorStream {
  std::vector<Eigen::Quaterniond> q_sensor_segment;  // per site: the mounting drawn for it
  // frames x sites
  std::vector<std::vector<SensorReading>> readings;
};

// q_world_segment: frames x segments of ground truth at a fixed frame time.
SensorStream simulate_sensors(const std::vector<std::vector<Eigen::Quaterniond>>& q_world_segment,
                              const std::vector<SensorSite>& sites, double frame_time_s,
                              const SensorModelParams& params, uint64_t seed);

// Sets one parameter by its name as in the sensor-model file ("noise_deg", ...; dashes and
// underscores alike). False with *error on an unknown name or a bad value.
bool set_sensor_param(const std::string& name, const std::string& value, SensorModelParams* p,
                      std::string* error);
// A sensor-model file: "name = value" lines, '#' comments, blank lines. False with *error
// ("line N: ...") on the first bad line.
bool parse_sensor_model(const std::string& text, SensorModelParams* p, std::string* error);
// The parameters as such a file (every parameter, so a run's report says exactly what was used).
std::string format_sensor_model(const SensorModelParams& p);

}  // namespace suitkf::sim
