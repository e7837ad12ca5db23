// Which body segment each sensor of a recording sits on (docs/recording_format.md): the map that
// lets a recording of any suit, with any sensor names and any subset of the segments, be
// calibrated and edited on a known skeleton. Text, one statement a line, '#' starts a comment:
//   topology suit23          the skeleton (log/known_topologies.hpp); default suit23
//   up z                     the recording's world vertical axis, x, y or z (default y, the
//                            model's); the orientations' frame is turned so that it is Y up
//   sensor hip Pelvis        recording sensor name -> segment name, each at most once
// Host-side code: errors are values.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "suitkf/io/suit_recording.hpp"

namespace suitkf::io {

struct SensorMap {
  std::string topology = "suit23";
  char up = 'y';                                             // 'x', 'y' or 'z'
  std::vector<std::pair<std::string, std::string>> sensors;  // recording name, segment name
};

// Parses map text; on failure false with err (1-based line) filled.
bool parse_sensor_map(const std::string& text, SensorMap* out, LoadError* err);
bool load_sensor_map(const std::string& path, SensorMap* out, LoadError* err);

// The names of data/suit's recording (suit23_segment_for), world Z up: the map that
// data/suit/qmt_fullbody_16imu.map writes out.
SensorMap qmt_sensor_map();

// Per segment (in `segment_names`' order) the recording's sensor index on it, -1 where none.
// false, with the reason, when the map names a sensor the recording lacks or a segment the
// skeleton lacks, or maps nothing.
bool resolve_sensor_map(const SensorMap& map, const SuitRecording& recording,
                        const std::vector<std::string>& segment_names,
                        std::vector<int>* sensor_of_segment, std::string* error);

// The rotation (w, x, y, z) that turns the recording's world frame into the model's (Y up):
// identity for 'y'; for 'z' the -90 deg turn about X that takes +Z to +Y.
void model_from_recording_world(char up, double q_wxyz[4]);

}  // namespace suitkf::io
