// libFuzzer target: the suit-recording CSV parser, io::parse_suit_recording
// (host-tools/include/suitkf/io/suit_recording.hpp), its in-memory entry point (the same parser
// load_suit_recording runs on a file).
//
// Input: the text of a recording.
// Properties:
// - a rejection names a line of the text (1 .. the number of '\n'-separated lines, 1 for an empty
//   text), says why, and leaves the recording empty;
// - an accepted recording has at least one segment, distinct non-empty names, one time per
//   non-blank line after the header, segment_count() samples per row, and every number finite;
// - every number is the one in its column: the harness splits the header and the rows itself,
//   maps each column to its segment and field, and reads the field with strtod;
// - written back as CSV (the harness's writer: "t" and every segment's ten fields in order, numbers
//   in the shortest form that reads back exactly), it parses to the same names, times and samples,
//   bit for bit.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace {

using suitkf::io::LoadError;
using suitkf::io::parse_suit_recording;
using suitkf::io::SuitRecording;

constexpr const char* kFields[10] = {"qw",    "qx",    "qy",    "qz",    "gyr_x",
                                     "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z"};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const double* field(const SuitRecording::Sample& s, int f) {
  return f < 4 ? &s.q_wxyz[f] : f < 7 ? &s.gyr_rad_s[f - 4] : &s.acc_m_s2[f - 7];
}

void append_number(std::string* out, double v) {
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  FUZZ_CHECK(ec == std::errc());
  out->append(buf, p);
}

// Whether the recording has field f of segment seg (the gyro and accelerometer are optional).
bool has_field(const SuitRecording& r, int seg, int f) {
  return f < 4 ||
         (f < 7 ? r.has_gyro[static_cast<size_t>(seg)] : r.has_acc[static_cast<size_t>(seg)]);
}

int field_count(const SuitRecording& r) {
  int n = 0;
  for (int seg = 0; seg < r.segment_count(); ++seg)
    for (int f = 0; f < 10; ++f) n += has_field(r, seg, f);
  return n;
}

std::string write_csv(const SuitRecording& r) {
  std::string out = "t";
  for (int seg = 0; seg < r.segment_count(); ++seg) {
    for (int f = 0; f < 10; ++f)
      if (has_field(r, seg, f))
        out += "," + r.segment_names[static_cast<size_t>(seg)] + "." + kFields[f];
  }
  out += "\n";
  for (int row = 0; row < r.row_count(); ++row) {
    append_number(&out, r.time_s[static_cast<size_t>(row)]);
    for (int seg = 0; seg < r.segment_count(); ++seg) {
      for (int f = 0; f < 10; ++f) {
        if (!has_field(r, seg, f)) continue;
        out += ",";
        append_number(&out, *field(r.at(row, seg), f));
      }
    }
    out += "\n";
  }
  return out;
}

// Blank as the format means it: nothing but spaces and tabs once a CRLF's CR is dropped.
bool blank(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  for (char c : line) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

// Lines as std::getline splits them, and the non-blank ones after the first non-blank one
// (the rows of an accepted recording, whose header is line 1).
void count_lines(const std::string& text, int* lines, int* rows) {
  *lines = 0;
  *rows = 0;
  bool header = false;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++*lines;
    const std::string line = text.substr(start, end - start);
    if (!blank(line)) {
      if (header) ++*rows;
      header = true;
    }
    start = end + 1;
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// The harness's own reading of an accepted text: header line 1, then the non-blank lines.
void check_columns(const std::string& text, const SuitRecording& rec) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    const bool skip = blank(line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!skip) lines.push_back(line);
    start = end + 1;
  }
  FUZZ_CHECK(!lines.empty());
  const std::vector<std::string> header = split(lines[0]);
  std::vector<std::pair<int, int>> columns;  // segment, field
  for (size_t c = 1; c < header.size(); ++c) {
    const std::string name = trim(header[c]);
    const size_t dot = name.rfind('.');
    FUZZ_CHECK(dot != std::string::npos);
    const int seg = rec.segment_index(name.substr(0, dot));
    int f = -1;
    for (int k = 0; k < 10; ++k) {
      if (name.substr(dot + 1) == kFields[k]) f = k;
    }
    FUZZ_CHECK(seg >= 0 && f >= 0);
    columns.emplace_back(seg, f);
  }
  FUZZ_CHECK(columns.size() == static_cast<size_t>(field_count(rec)));
  FUZZ_CHECK(lines.size() == static_cast<size_t>(rec.row_count()) + 1);
  for (int row = 0; row < rec.row_count(); ++row) {
    const std::vector<std::string> fields = split(lines[static_cast<size_t>(row) + 1]);
    FUZZ_CHECK(fields.size() == columns.size() + 1);
    const std::string t = trim(fields[0]);
    FUZZ_CHECK(same_bits(std::strtod(t.c_str(), nullptr), rec.time_s[static_cast<size_t>(row)]));
    for (size_t c = 0; c < columns.size(); ++c) {
      const std::string v = trim(fields[c + 1]);
      FUZZ_CHECK(same_bits(std::strtod(v.c_str(), nullptr),
                           *field(rec.at(row, columns[c].first), columns[c].second)));
    }
  }
}

bool empty(const SuitRecording& r) {
  return r.segment_names.empty() && r.time_s.empty() && r.samples.empty();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  SuitRecording rec;
  rec.segment_names = {"stale"};  // the parser clears what was there
  rec.time_s = {1.0};
  rec.samples.resize(1);
  LoadError err;
  int lines = 0, rows = 0;
  count_lines(text, &lines, &rows);
  if (!parse_suit_recording(text, &rec, &err)) {
    FUZZ_CHECK(err.line >= 1 && err.line <= (lines < 1 ? 1 : lines));
    FUZZ_CHECK(!err.message.empty());
    FUZZ_CHECK(empty(rec));
    return 0;
  }
  FUZZ_CHECK(rec.segment_count() >= 1);
  const std::set<std::string> names(rec.segment_names.begin(), rec.segment_names.end());
  FUZZ_CHECK(names.size() == rec.segment_names.size());
  FUZZ_CHECK(names.count("") == 0);
  FUZZ_CHECK(rec.row_count() == rows);
  FUZZ_CHECK(rec.has_gyro.size() == rec.segment_names.size());
  FUZZ_CHECK(rec.has_acc.size() == rec.segment_names.size());
  FUZZ_CHECK(rec.samples.size() ==
             static_cast<size_t>(rec.row_count()) * static_cast<size_t>(rec.segment_count()));
  for (int row = 0; row < rec.row_count(); ++row) {
    FUZZ_CHECK(std::isfinite(rec.time_s[static_cast<size_t>(row)]));
    for (int seg = 0; seg < rec.segment_count(); ++seg) {
      for (int f = 0; f < 10; ++f) {
        FUZZ_CHECK(std::isfinite(*field(rec.at(row, seg), f)));
        if (!has_field(rec, seg, f)) FUZZ_CHECK(*field(rec.at(row, seg), f) == 0.0);
      }
    }
  }

  check_columns(text, rec);

  SuitRecording back;
  LoadError back_err;
  const std::string csv = write_csv(rec);
  FUZZ_CHECK(parse_suit_recording(csv, &back, &back_err));
  FUZZ_CHECK(back.segment_names == rec.segment_names);
  FUZZ_CHECK(back.has_gyro == rec.has_gyro && back.has_acc == rec.has_acc);
  FUZZ_CHECK(back.row_count() == rec.row_count());
  for (int row = 0; row < rec.row_count(); ++row) {
    FUZZ_CHECK(
        same_bits(back.time_s[static_cast<size_t>(row)], rec.time_s[static_cast<size_t>(row)]));
    for (int seg = 0; seg < rec.segment_count(); ++seg) {
      for (int f = 0; f < 10; ++f) {
        FUZZ_CHECK(same_bits(*field(back.at(row, seg), f), *field(rec.at(row, seg), f)));
      }
    }
  }
  return 0;
}
