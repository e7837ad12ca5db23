#include "suitkf/simrun/suit_sensor_model.hpp"

#include <sstream>

namespace suitkf::simrun {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

int segment_index(const log::KnownTopology& suit, const std::string& name) {
  for (int s = 0; s < suit.count; ++s) {
    if (name == suit.segments[s].name) return s;
  }
  return -1;
}

// segment < 0: every segment.
bool set_for(int segment, const std::string& name, const std::string& value, SuitSensorModel* m,
             std::string* error) {
  for (size_t s = 0; s < m->segment.size(); ++s) {
    if (segment >= 0 && static_cast<int>(s) != segment) continue;
    if (!sim::set_sensor_param(name, value, &m->segment[s], error)) return false;
  }
  return true;
}

}  // namespace

SuitSensorModel uniform_sensor_model(const log::KnownTopology& suit,
                                     const sim::SensorModelParams& params) {
  SuitSensorModel m;
  m.suit = &suit;
  m.segment.assign(suit.count, params);
  return m;
}

bool set_suit_sensor_param(const std::string& name, const std::string& value, SuitSensorModel* m,
                           std::string* error) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return set_for(-1, name, value, m, error);
  const std::string segment = name.substr(0, dot);
  const int s = segment_index(*m->suit, segment);
  if (s < 0) {
    *error = "the suit has no segment '" + segment + "'";
    return false;
  }
  return set_for(s, name.substr(dot + 1), value, m, error);
}

bool parse_suit_sensor_model(const std::string& text, SuitSensorModel* m, std::string* error) {
  std::istringstream in(text);
  std::string line;
  int segment = -1;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    std::string message;
    if (content.front() == '[' && content.back() == ']') {
      const std::string name = trim(content.substr(1, content.size() - 2));
      segment = segment_index(*m->suit, name);
      if (segment >= 0) continue;
      message = "the suit has no segment '" + name + "'";
    } else if (content.find('=') == std::string::npos) {
      message = "expected 'name = value' or '[Segment]'";
    } else {
      const size_t eq = content.find('=');
      if (set_for(segment, trim(content.substr(0, eq)), trim(content.substr(eq + 1)), m,
                  &message)) {
        continue;
      }
    }
    *error = "line " + std::to_string(number) + ": " + message;
    return false;
  }
  return true;
}

std::string format_suit_sensor_model(const SuitSensorModel& m) {
  std::ostringstream out;
  for (int s = 0; s < m.suit->count; ++s) {
    if (!m.suit->segments[s].has_sensor) continue;
    out << "[" << m.suit->segments[s].name << "]\n" << sim::format_sensor_model(m.segment[s]);
  }
  return out.str();
}

}  // namespace suitkf::simrun
