#include "suitkf/io/suit_recording.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "suitkf/estimator/topologies/suit23.hpp"

namespace suitkf::io {
namespace {

constexpr int kFieldsPerSegment = 10;
constexpr const char* kFieldNames[kFieldsPerSegment] = {
    "qw", "qx", "qy", "qz", "gyr_x", "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z"};

struct Column {
  int segment;
  int field;  // index into kFieldNames
};

bool fail(LoadError* err, int line, std::string message) {
  if (err != nullptr) {
    err->line = line;
    err->message = std::move(message);
  }
  return false;
}

// Splits a line on commas (no quoting in this format).
void split(const std::string& line, std::vector<std::string>* fields) {
  fields->clear();
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    if (comma == std::string::npos) {
      fields->push_back(line.substr(start));
      return;
    }
    fields->push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

// A whole field as one finite decimal number.
bool parse_number(const std::string& field, double* v) {
  const std::string s = trim(field);
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(d)) return false;
  *v = d;
  return true;
}

bool parse_header(const std::string& line, SuitRecording* out, std::vector<Column>* columns,
                  LoadError* err) {
  std::vector<std::string> names;
  split(line, &names);
  if (names.empty() || trim(names[0]) != "t")
    return fail(err, 1, "header: first column must be \"t\"");
  std::vector<std::vector<bool>> seen;
  for (size_t c = 1; c < names.size(); ++c) {
    const std::string name = trim(names[c]);
    const size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0)
      return fail(
          err, 1,
          "header: column " + std::to_string(c + 1) + " \"" + name + "\" is not <segment>.<field>");
    const std::string seg = name.substr(0, dot), field = name.substr(dot + 1);
    int f = -1;
    for (int k = 0; k < kFieldsPerSegment; ++k)
      if (field == kFieldNames[k]) f = k;
    if (f < 0)
      return fail(
          err, 1,
          "header: column " + std::to_string(c + 1) + " has unknown field \"" + field + "\"");
    int s = out->segment_index(seg);
    if (s < 0) {
      s = out->segment_count();
      out->segment_names.push_back(seg);
      seen.emplace_back(kFieldsPerSegment, false);
    }
    if (seen[s][f]) return fail(err, 1, "header: duplicate column \"" + name + "\"");
    seen[s][f] = true;
    columns->push_back(Column{s, f});
  }
  if (out->segment_count() == 0) return fail(err, 1, "header: no segment columns");
  // The orientation is required; the gyro and the accelerometer are optional, each as a whole
  // triple (a suit that streams orientations only, as many do, is a valid recording).
  for (int s = 0; s < out->segment_count(); ++s) {
    for (int f = 0; f < 4; ++f)
      if (!seen[s][f])
        return fail(
            err, 1,
            "header: segment \"" + out->segment_names[s] + "\" lacks field " + kFieldNames[f]);
    for (int group = 4; group < kFieldsPerSegment; group += 3) {
      const int present = seen[s][group] + seen[s][group + 1] + seen[s][group + 2];
      if (present != 0 && present != 3)
        return fail(err, 1,
                    "header: segment \"" + out->segment_names[s] + "\" has only part of " +
                        (group == 4 ? "gyr_x,gyr_y,gyr_z" : "acc_x,acc_y,acc_z"));
    }
    out->has_gyro.push_back(seen[s][4] ? 1 : 0);
    out->has_acc.push_back(seen[s][7] ? 1 : 0);
  }
  return true;
}

bool parse_stream(std::istream& in, SuitRecording* out, LoadError* err) {
  *out = SuitRecording{};
  std::string line;
  int line_no = 0;
  std::vector<Column> columns;
  std::vector<std::string> fields;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (!have_header) {
      if (line_no != 1) return fail(err, line_no, "header must be on line 1");
      if (!parse_header(line, out, &columns, err)) {
        *out = SuitRecording{};
        return false;
      }
      have_header = true;
      continue;
    }
    split(line, &fields);
    if (fields.size() != columns.size() + 1) {
      const int line_copy = line_no;
      *out = SuitRecording{};
      return fail(err, line_copy,
                  "expected " + std::to_string(columns.size() + 1) + " fields, found " +
                      std::to_string(fields.size()));
    }
    double t = 0;
    if (!parse_number(fields[0], &t)) {
      *out = SuitRecording{};
      return fail(err, line_no, "column 1 (t): not a finite number: \"" + fields[0] + "\"");
    }
    const size_t base = out->samples.size();
    out->samples.resize(base + out->segment_names.size());
    for (size_t c = 0; c < columns.size(); ++c) {
      double v = 0;
      if (!parse_number(fields[c + 1], &v)) {
        const std::string what = "column " + std::to_string(c + 2) + " (" +
                                 out->segment_names[columns[c].segment] + "." +
                                 kFieldNames[columns[c].field] + "): not a finite number: \"" +
                                 fields[c + 1] + "\"";
        *out = SuitRecording{};
        return fail(err, line_no, what);
      }
      SuitRecording::Sample& s = out->samples[base + columns[c].segment];
      const int f = columns[c].field;
      if (f < 4) {
        s.q_wxyz[f] = v;
      } else if (f < 7) {
        s.gyr_rad_s[f - 4] = v;
      } else {
        s.acc_m_s2[f - 7] = v;
      }
    }
    out->time_s.push_back(t);
  }
  if (in.bad()) {
    *out = SuitRecording{};
    return fail(err, line_no, "read error");
  }
  if (!have_header) return fail(err, line_no == 0 ? 1 : line_no, "empty file: no header");
  return true;
}

}  // namespace

int SuitRecording::segment_index(const std::string& name) const {
  for (size_t i = 0; i < segment_names.size(); ++i)
    if (segment_names[i] == name) return static_cast<int>(i);
  return -1;
}

bool load_suit_recording(const std::string& path, SuitRecording* out, LoadError* err) {
  if (out == nullptr) return fail(err, 0, "no output recording given");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *out = SuitRecording{};
    return fail(err, 0, "cannot open " + path + ": " + std::strerror(errno));
  }
  return parse_stream(in, out, err);
}

bool parse_suit_recording(const std::string& text, SuitRecording* out, LoadError* err) {
  if (out == nullptr) return fail(err, 0, "no output recording given");
  std::istringstream in(text);
  return parse_stream(in, out, err);
}

int suit23_segment_for(const std::string& qmt_name) {
  struct Entry {
    const char* qmt;
    const char* suit;
  };
  static constexpr Entry kMap[] = {
      {"hip", "Pelvis"},
      {"lower_back", "L3"},
      {"upper_back", "T8"},
      {"head", "Head"},
      {"upper_arm_left", "LeftUpperArm"},
      {"forearm_left", "LeftForeArm"},
      {"hand_left", "LeftHand"},
      {"upper_arm_right", "RightUpperArm"},
      {"forearm_right", "RightForeArm"},
      {"hand_right", "RightHand"},
      {"upper_leg_left", "LeftUpperLeg"},
      {"lower_leg_left", "LeftLowerLeg"},
      {"foot_left", "LeftFoot"},
      {"upper_leg_right", "RightUpperLeg"},
      {"lower_leg_right", "RightLowerLeg"},
      {"foot_right", "RightFoot"},
  };
  for (const Entry& e : kMap) {
    if (qmt_name != e.qmt) continue;
    for (int i = 0; i < topologies::kSuit23Count; ++i)
      if (std::strcmp(topologies::kSuit23[i].name, e.suit) == 0) return i;
  }
  return -1;
}

}  // namespace suitkf::io
