#include "suitkf/io/sensor_map.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "suitkf/estimator/topologies/suit23.hpp"

namespace suitkf::io {
namespace {

bool fail(LoadError* err, int line, std::string message) {
  if (err != nullptr) {
    err->line = line;
    err->message = std::move(message);
  }
  return false;
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

bool parse_sensor_map(const std::string& text, SensorMap* out, LoadError* err) {
  SensorMap map;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_topology = false, have_up = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> w = words_of(line);
    if (w.empty()) continue;
    if (w[0] == "topology" && w.size() == 2) {
      if (have_topology) return fail(err, line_no, "topology given twice");
      map.topology = w[1];
      have_topology = true;
    } else if (w[0] == "up" && w.size() == 2) {
      if (have_up) return fail(err, line_no, "up given twice");
      if (w[1] != "x" && w[1] != "y" && w[1] != "z")
        return fail(err, line_no, "up takes x, y or z, not \"" + w[1] + "\"");
      map.up = w[1][0];
      have_up = true;
    } else if (w[0] == "sensor" && w.size() == 3) {
      for (const auto& [sensor, segment] : map.sensors) {
        if (sensor == w[1]) return fail(err, line_no, "sensor \"" + w[1] + "\" mapped twice");
        if (segment == w[2]) return fail(err, line_no, "segment \"" + w[2] + "\" has two sensors");
      }
      map.sensors.emplace_back(w[1], w[2]);
    } else {
      return fail(err, line_no,
                  "expected \"topology NAME\", \"up x|y|z\" or \"sensor NAME SEGMENT\"");
    }
  }
  if (map.sensors.empty()) return fail(err, line_no == 0 ? 1 : line_no, "no sensor lines");
  *out = std::move(map);
  return true;
}

bool load_sensor_map(const std::string& path, SensorMap* out, LoadError* err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(err, 0, "cannot open " + path + ": " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  return parse_sensor_map(text.str(), out, err);
}

SensorMap qmt_sensor_map() {
  SensorMap map;
  map.up = 'z';
  for (const char* name :
       {"hip", "lower_back", "upper_back", "head", "upper_arm_left", "forearm_left", "hand_left",
        "upper_arm_right", "forearm_right", "hand_right", "upper_leg_left", "lower_leg_left",
        "foot_left", "upper_leg_right", "lower_leg_right", "foot_right"})
    map.sensors.emplace_back(name, topologies::kSuit23[suit23_segment_for(name)].name);
  return map;
}

bool resolve_sensor_map(const SensorMap& map, const SuitRecording& recording,
                        const std::vector<std::string>& segment_names,
                        std::vector<int>* sensor_of_segment, std::string* error) {
  sensor_of_segment->assign(segment_names.size(), -1);
  for (const auto& [sensor, segment] : map.sensors) {
    const int s = recording.segment_index(sensor);
    if (s < 0) {
      *error = "the map's sensor \"" + sensor + "\" is not in the recording";
      return false;
    }
    int seg = -1;
    for (size_t i = 0; i < segment_names.size(); ++i)
      if (segment_names[i] == segment) seg = int(i);
    if (seg < 0) {
      *error = "the map's segment \"" + segment + "\" is not in " + map.topology;
      return false;
    }
    (*sensor_of_segment)[size_t(seg)] = s;
  }
  return true;
}

void model_from_recording_world(char up, double q[4]) {
  const double h = std::sqrt(0.5);
  q[0] = 1;
  q[1] = q[2] = q[3] = 0;
  if (up == 'z') {  // -90 deg about X: +Z -> +Y, +Y -> -Z
    q[0] = h;
    q[1] = -h;
  } else if (up == 'x') {  // +90 deg about Z: +X -> +Y, +Y -> -X
    q[0] = h;
    q[3] = h;
  }
}

}  // namespace suitkf::io
