// libFuzzer target: the sensor-model file, sim::parse_sensor_model and sim::format_sensor_model
// (host-tools/include/suitkf/sim/sensor_model.hpp).
//
// Input: the text of a sensor-model file, parsed over the default parameters.
// Properties:
// - a rejection says "line N: why" with N a line of the text (1 .. the number of lines);
// - accepted parameters are within the ranges set_sensor_param documents (the doubles finite and
//   within [0, max], quantization_bits an integer 0..30);
// - a value is the whole text after '=': a letter appended to any accepted line's value (before
//   its comment) makes that line, and no earlier one, the error;
// - format -> parse round trip: the formatted file parses, over parameters that differ in every
//   field, to the same parameters bit for bit, and formats to the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_check.hpp"
#include "suitkf/sim/sensor_model.hpp"

namespace {

using suitkf::sim::format_sensor_model;
using suitkf::sim::parse_sensor_model;
using suitkf::sim::SensorModelParams;

struct Range {
  double SensorModelParams::*field;
  double max;
};

// The limits of sensor_model_file.cpp's table (all minima are 0).
constexpr Range kRanges[] = {
    {&SensorModelParams::mounting_deg, 180},
    {&SensorModelParams::noise_deg, 90},
    {&SensorModelParams::bias_walk_deg_per_sqrt_s, 90},
    {&SensorModelParams::spike_rate_hz, 1000},
    {&SensorModelParams::spike_deg, 180},
    {&SensorModelParams::twist_rate_hz, 1000},
    {&SensorModelParams::twist_deg, 180},
    {&SensorModelParams::twist_duration_s, 60},
    {&SensorModelParams::dropout_rate_hz, 1000},
    {&SensorModelParams::dropout_duration_s, 60},
    {&SensorModelParams::latency_s, 10},
    {&SensorModelParams::gyro_noise_rad_s, 100},
    {&SensorModelParams::heading_offset_deg, 180},
    {&SensorModelParams::heading_walk_deg_per_sqrt_s, 90},
    {&SensorModelParams::heading_disturbance_rate_hz, 1000},
    {&SensorModelParams::heading_disturbance_at_s, 1e6},
    {&SensorModelParams::heading_disturbance_deg, 180},
    {&SensorModelParams::heading_disturbance_s, 3600},
    {&SensorModelParams::heading_disturbance_ramp_s, 3600},
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_params(const SensorModelParams& a, const SensorModelParams& b) {
  for (const Range& r : kRanges) {
    if (!same_bits(a.*r.field, b.*r.field)) return false;
  }
  return a.quantization_bits == b.quantization_bits && a.gyro == b.gyro;
}

// Lines as std::getline splits them.
int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n' ? 1 : 0);
}

// Every field different from the defaults, so that a parameter the formatted file does not set
// shows (unless the input happened to choose that very value).
SensorModelParams other_params() {
  SensorModelParams p;
  for (const Range& r : kRanges) p.*r.field = r.max / 3.0 + 0.125;
  p.quantization_bits = 29;
  p.gyro = true;
  return p;
}

// Appends 'x' to the value of each assignment line (the first 16) in turn: the parse must then
// fail on that line.
void check_values_are_whole(const std::string& text) {
  size_t start = 0;
  int number = 1;
  for (int checked = 0; start < text.size() && checked < 16; ++number) {
    size_t eol = text.find('\n', start);
    if (eol == std::string::npos) eol = text.size();
    const std::string line = text.substr(start, eol - start);
    const std::string content = line.substr(0, line.find('#'));
    const size_t last = content.find_last_not_of(" \t\r");
    if (last != std::string::npos) {
      ++checked;
      std::string changed = text;
      changed.insert(start + last + 1, "x");
      SensorModelParams p;
      std::string error;
      FUZZ_CHECK(!parse_sensor_model(changed, &p, &error));
      FUZZ_CHECK(error.compare(0, 5 + std::to_string(number).size() + 1,
                               "line " + std::to_string(number) + ":") == 0);
    }
    start = eol + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  SensorModelParams p;
  std::string error;
  if (!parse_sensor_model(text, &p, &error)) {
    FUZZ_CHECK(error.compare(0, 5, "line ") == 0);
    char* end = nullptr;
    const long line = std::strtol(error.c_str() + 5, &end, 10);
    FUZZ_CHECK(end != error.c_str() + 5 && std::strncmp(end, ": ", 2) == 0 && end[2] != '\0');
    FUZZ_CHECK(line >= 1 && line <= line_count(text));
    return 0;
  }
  FUZZ_CHECK(error.empty());
  for (const Range& r : kRanges) {
    const double v = p.*r.field;
    FUZZ_CHECK(std::isfinite(v) && v >= 0 && v <= r.max);
  }
  FUZZ_CHECK(p.quantization_bits >= 0 && p.quantization_bits <= 30);
  check_values_are_whole(text);

  const std::string formatted = format_sensor_model(p);
  SensorModelParams back = other_params();
  FUZZ_CHECK(parse_sensor_model(formatted, &back, &error));
  FUZZ_CHECK(same_params(back, p));
  FUZZ_CHECK(format_sensor_model(back) == formatted);
  return 0;
}
