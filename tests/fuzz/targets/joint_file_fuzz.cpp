// libFuzzer target: the joint-constraint file, io::parse_joint_file and io::write_joint_file
// (host-tools/include/suitkf/io/joint_file.hpp), against the CMU skeleton's joint names with its
// default table pre-filled (what `suitkf edit --constraints FILE` does).
//
// Input: the text of a joint file.
// Properties:
// - a rejection names a line of the text (1 .. the number of '\n'-separated lines), says why, and
//   leaves every spec as it was;
// - on success the joints the file does not name keep their specs; a named one has dof 0..3, unit
//   allowed axes, finite ranges with min <= max, range 0 beyond dof, a finite rate >= 0, and
//   completion rows that are unit and, when the allowed axes are orthonormal, perpendicular to
//   every other row;
// - written back (write_joint_file), the table parses (over free ball joints) to the same dof,
//   allowed axes, ranges and rate for every joint and, for the joints the file named, the same
//   completion rows; writing that again gives the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/cmu31_joints.hpp"
#include "suitkf/io/joint_file.hpp"

namespace {

using namespace suitkf;
using io::parse_joint_file;
using io::ParseError;
using io::write_joint_file;

const std::vector<std::string>& names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const Segment& s : topologies::kCmu31) v.emplace_back(s.name);
    return v;
  }();
  return n;
}

// Every field, the rows beyond dof included (exact: the parser copies or computes floats).
bool same_spec(const JointSpec& a, const JointSpec& b) {
  if (a.dof != b.dof || a.max_rate_rad_s != b.max_rate_rad_s) return false;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (a.axes[r][c] != b.axes[r][c]) return false;
    }
    if (a.min_angle_rad[r] != b.min_angle_rad[r] || a.max_angle_rad[r] != b.max_angle_rad[r]) {
      return false;
    }
  }
  return true;
}

// The fields a file carries: dof, the allowed axes and their ranges, the rate.
bool same_allowed(const JointSpec& a, const JointSpec& b) {
  if (a.dof != b.dof || a.max_rate_rad_s != b.max_rate_rad_s) return false;
  for (int r = 0; r < a.dof && r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (a.axes[r][c] != b.axes[r][c]) return false;
    }
    if (a.min_angle_rad[r] != b.min_angle_rad[r] || a.max_angle_rad[r] != b.max_angle_rad[r]) {
      return false;
    }
  }
  return true;
}

double dot(const float* u, const float* v) {
  return static_cast<double>(u[0]) * v[0] + static_cast<double>(u[1]) * v[1] +
         static_cast<double>(u[2]) * v[2];
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The lines of the text and the first word of each, comments cut (the joints it names, if valid).
void scan(std::string_view text, int* lines, std::set<std::string>* named) {
  *lines = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    line = line.substr(0, line.find('#'));
    size_t a = 0;
    while (a < line.size() && is_space(line[a])) ++a;
    size_t b = a;
    while (b < line.size() && !is_space(line[b])) ++b;
    if (b > a) named->insert(std::string(line.substr(a, b - a)));
    ++*lines;
    pos = eol + 1;
  }
}

void check_named(const JointSpec& j) {
  FUZZ_CHECK(j.dof <= 3);
  bool orthonormal = true;
  for (int a = 0; a < j.dof; ++a) {
    FUZZ_CHECK(std::fabs(std::sqrt(dot(j.axes[a], j.axes[a])) - 1.0) <= 2e-6);
    FUZZ_CHECK(std::isfinite(j.min_angle_rad[a]) && std::isfinite(j.max_angle_rad[a]));
    FUZZ_CHECK(j.min_angle_rad[a] <= j.max_angle_rad[a]);
    for (int b = 0; b < a; ++b)
      orthonormal = orthonormal && std::fabs(dot(j.axes[a], j.axes[b])) <= 1e-6;
  }
  for (int a = j.dof; a < 3; ++a) {
    FUZZ_CHECK(j.min_angle_rad[a] == 0 && j.max_angle_rad[a] == 0);
    FUZZ_CHECK(std::fabs(std::sqrt(dot(j.axes[a], j.axes[a])) - 1.0) <= 1e-5);
    for (int b = 0; b < 3 && orthonormal; ++b) {
      if (b != a) FUZZ_CHECK(std::fabs(dot(j.axes[a], j.axes[b])) <= 1e-5);
    }
  }
  FUZZ_CHECK(std::isfinite(j.max_rate_rad_s) && j.max_rate_rad_s >= 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string>& n = names();
  const std::vector<JointSpec> defaults(std::begin(topologies::kCmu31Joints),
                                        std::end(topologies::kCmu31Joints));
  std::vector<JointSpec> specs = defaults;
  ParseError err;
  int lines = 0;
  std::set<std::string> named;
  scan(text, &lines, &named);
  if (!parse_joint_file(text, n, specs.data(), &err)) {
    FUZZ_CHECK(err.line >= 1 && err.line <= lines);
    FUZZ_CHECK(!err.message.empty());
    for (size_t i = 0; i < n.size(); ++i) FUZZ_CHECK(same_spec(specs[i], defaults[i]));
    return 0;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    if (named.count(n[i]) != 0) {
      check_named(specs[i]);
    } else {
      FUZZ_CHECK(same_spec(specs[i], defaults[i]));
    }
  }

  const std::string written = write_joint_file(n, specs.data());
  std::vector<JointSpec> back(n.size());  // library defaults: free ball joints
  ParseError back_err;
  FUZZ_CHECK(parse_joint_file(written, n, back.data(), &back_err));
  for (size_t i = 0; i < n.size(); ++i) {
    FUZZ_CHECK(same_allowed(back[i], specs[i]));
    if (named.count(n[i]) != 0) FUZZ_CHECK(same_spec(back[i], specs[i]));
  }
  FUZZ_CHECK(write_joint_file(n, back.data()) == written);
  return 0;
}
