// The simulated suit's sensor model, one sim::SensorModelParams per segment of the suit (the
// segments without a sensor keep theirs, unused). Set from a file and from the command line; the
// later setting wins:
//   - a file: "name = value" lines ('#' comments) before any section apply to every segment;
//     after a "[Segment]" line (a suit segment name, e.g. [LeftForeArm]) to that segment only;
//   - a parameter by name: "noise_deg" for every segment, "LeftForeArm.noise_deg" for one
//     (dashes and underscores alike).
// format_suit_sensor_model writes every sensed segment's parameters as such a file, so a run's
// report says exactly what was used and the file reproduces it.
#pragma once

#include <string>
#include <vector>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/sim/sensor_model.hpp"

namespace suitkf::simrun {

struct SuitSensorModel {
  const log::KnownTopology* suit = nullptr;
  std::vector<sim::SensorModelParams> segment;  // per suit segment, in the suit's order
};

SuitSensorModel uniform_sensor_model(const log::KnownTopology& suit,
                                     const sim::SensorModelParams& params);

// False with *error ("line N: ...") on the first bad line or an unknown segment.
bool parse_suit_sensor_model(const std::string& text, SuitSensorModel* model, std::string* error);

// False with *error on an unknown segment or parameter or a bad value.
bool set_suit_sensor_param(const std::string& name, const std::string& value,
                           SuitSensorModel* model, std::string* error);

std::string format_suit_sensor_model(const SuitSensorModel& model);

}  // namespace suitkf::simrun
