#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "suitkf/sim/sensor_model.hpp"

namespace suitkf::sim {
namespace {

struct DoubleParam {
  const char* name;
  double SensorModelParams::*field;
  double min;
  double max;
};

const DoubleParam kDoubles[] = {
    {"mounting_deg", &SensorModelParams::mounting_deg, 0, 180},
    {"noise_deg", &SensorModelParams::noise_deg, 0, 90},
    {"bias_walk_deg_per_sqrt_s", &SensorModelParams::bias_walk_deg_per_sqrt_s, 0, 90},
    {"spike_rate_hz", &SensorModelParams::spike_rate_hz, 0, 1000},
    {"spike_deg", &SensorModelParams::spike_deg, 0, 180},
    {"twist_rate_hz", &SensorModelParams::twist_rate_hz, 0, 1000},
    {"twist_deg", &SensorModelParams::twist_deg, 0, 180},
    {"twist_duration_s", &SensorModelParams::twist_duration_s, 0, 60},
    {"dropout_rate_hz", &SensorModelParams::dropout_rate_hz, 0, 1000},
    {"dropout_duration_s", &SensorModelParams::dropout_duration_s, 0, 60},
    {"latency_s", &SensorModelParams::latency_s, 0, 10},
    {"gyro_noise_rad_s", &SensorModelParams::gyro_noise_rad_s, 0, 100},
    {"heading_offset_deg", &SensorModelParams::heading_offset_deg, 0, 180},
    {"heading_walk_deg_per_sqrt_s", &SensorModelParams::heading_walk_deg_per_sqrt_s, 0, 90},
    {"heading_disturbance_rate_hz", &SensorModelParams::heading_disturbance_rate_hz, 0, 1000},
    {"heading_disturbance_at_s", &SensorModelParams::heading_disturbance_at_s, 0, 1e6},
    {"heading_disturbance_deg", &SensorModelParams::heading_disturbance_deg, 0, 180},
    {"heading_disturbance_s", &SensorModelParams::heading_disturbance_s, 0, 3600},
    {"heading_disturbance_ramp_s", &SensorModelParams::heading_disturbance_ramp_s, 0, 3600},
};

std::string normalise(std::string name) {
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool parse_double(const std::string& text, double* out) {
  errno = 0;
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  // The whole value: a NUL in it must not end the number early.
  return !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(*out);
}

}  // namespace

bool set_sensor_param(const std::string& raw_name, const std::string& value, SensorModelParams* p,
                      std::string* error) {
  const std::string name = normalise(raw_name);
  double v = 0;
  for (const DoubleParam& d : kDoubles) {
    if (name != d.name) continue;
    if (!parse_double(value, &v) || v < d.min || v > d.max) {
      *error = name + ": '" + value + "' is not a number in [" + std::to_string(d.min) + ", " +
               std::to_string(d.max) + "]";
      return false;
    }
    p->*d.field = v;
    return true;
  }
  if (name == "quantization_bits") {
    if (!parse_double(value, &v) || v < 0 || v > 30 || v != std::floor(v)) {
      *error = "quantization_bits: '" + value + "' is not an integer in [0, 30]";
      return false;
    }
    p->quantization_bits = static_cast<int>(v);
    return true;
  }
  if (name == "gyro") {
    if (value != "true" && value != "false" && value != "1" && value != "0") {
      *error = "gyro: '" + value + "' is not true or false";
      return false;
    }
    p->gyro = value == "true" || value == "1";
    return true;
  }
  *error = "unknown sensor-model parameter '" + raw_name + "'";
  return false;
}

bool parse_sensor_model(const std::string& text, SensorModelParams* p, std::string* error) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    const size_t eq = content.find('=');
    std::string message;
    if (eq == std::string::npos) {
      message = "expected 'name = value'";
    } else if (set_sensor_param(trim(content.substr(0, eq)), trim(content.substr(eq + 1)), p,
                                &message)) {
      continue;
    }
    *error = "line " + std::to_string(number) + ": " + message;
    return false;
  }
  return true;
}

std::string format_sensor_model(const SensorModelParams& p) {
  std::ostringstream out;
  out.precision(17);
  for (const DoubleParam& d : kDoubles) out << d.name << " = " << p.*d.field << "\n";
  out << "quantization_bits = " << p.quantization_bits << "\n";
  out << "gyro = " << (p.gyro ? "true" : "false") << "\n";
  return out.str();
}

}  // namespace suitkf::sim
