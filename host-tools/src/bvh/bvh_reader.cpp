// BVH parser: one pass over the text with a line counter, no recursion (the joint nesting is an
// explicit stack), no exceptions. See bvh.hpp for the accepted dialect.
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <unordered_set>
#include <utility>

#include "suitkf/bvh/bvh.hpp"

namespace suitkf::bvh {

std::string_view channel_name(Channel c) {
  switch (c) {
    case Channel::kXposition:
      return "Xposition";
    case Channel::kYposition:
      return "Yposition";
    case Channel::kZposition:
      return "Zposition";
    case Channel::kXrotation:
      return "Xrotation";
    case Channel::kYrotation:
      return "Yrotation";
    case Channel::kZrotation:
      return "Zrotation";
  }
  return "?";
}

bool is_rotation(Channel c) {
  return c == Channel::kXrotation || c == Channel::kYrotation || c == Channel::kZrotation;
}

int channel_axis(Channel c) {
  switch (c) {
    case Channel::kXposition:
    case Channel::kXrotation:
      return 0;
    case Channel::kYposition:
    case Channel::kYrotation:
      return 1;
    case Channel::kZposition:
    case Channel::kZrotation:
      return 2;
  }
  return 0;
}

int Clip::channel_count() const {
  long long n = 0;
  for (const Joint& j : joints) n += static_cast<long long>(j.channels.size());
  return n > INT_MAX ? INT_MAX : static_cast<int>(n);
}

const double* Clip::frame(int f) const {
  if (f < 0 || f >= frame_count) return nullptr;
  const size_t cc = static_cast<size_t>(channel_count());
  const size_t begin = static_cast<size_t>(f) * cc;
  if (begin + cc > values.size()) return nullptr;
  return values.data() + begin;
}

double* Clip::frame(int f) { return const_cast<double*>(std::as_const(*this).frame(f)); }

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// Splits the text into lines (LF, CRLF or lone CR) and each line into whitespace-separated
// tokens (views into the text).
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  // Reads the next line; false at the end of the text.
  bool next_line() {
    tokens_.clear();
    if (pos_ >= text_.size()) return false;
    if (line_ < INT_MAX) ++line_;
    const size_t n = text_.size();
    while (pos_ < n) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++pos_;
        break;
      }
      if (c == '\r') {
        ++pos_;
        if (pos_ < n && text_[pos_] == '\n') ++pos_;
        break;
      }
      if (is_blank(c)) {
        ++pos_;
        continue;
      }
      const size_t start = pos_;
      while (pos_ < n && !is_blank(text_[pos_]) && text_[pos_] != '\n' && text_[pos_] != '\r') {
        ++pos_;
      }
      tokens_.push_back(text_.substr(start, pos_ - start));
    }
    return true;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  int line() const { return line_; }
  // Line number for errors found at the end of the text: the last line (1 for an empty text).
  int eof_line() const { return line_ < 1 ? 1 : line_; }
  size_t remaining_chars() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
};

// 'token' for messages: at most 40 characters, non-printable bytes as \xNN.
std::string quote(std::string_view s) {
  static const char kHex[] = "0123456789abcdef";
  std::string out = "'";
  const size_t n = s.size() < 40 ? s.size() : 40;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (s.size() > n) out += "...";
  out += "'";
  return out;
}

enum class NumStatus { kOk, kNotANumber, kNonFinite, kOutOfRange };

// A decimal floating-point number, optionally with one leading '+'. Locale-independent.
NumStatus parse_double(std::string_view s, double* out) {
  if (!s.empty() && s[0] == '+') {
    s.remove_prefix(1);
    if (s.empty() || s[0] == '+' || s[0] == '-') return NumStatus::kNotANumber;
  }
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && p == end) return NumStatus::kOutOfRange;
  if (ec != std::errc() || p != end) return NumStatus::kNotANumber;
  if (!std::isfinite(v)) return NumStatus::kNonFinite;
  *out = v;
  return NumStatus::kOk;
}

bool parse_int(std::string_view s, int* out) {
  if (!s.empty() && s[0] == '+') {
    s.remove_prefix(1);
    if (s.empty() || s[0] == '+' || s[0] == '-') return false;
  }
  int v = 0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end) return false;
  *out = v;
  return true;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i];
    char y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

bool parse_channel(std::string_view s, Channel* out) {
  static const Channel kAll[] = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                                 Channel::kXrotation, Channel::kYrotation, Channel::kZrotation};
  for (Channel c : kAll) {
    if (iequals(s, channel_name(c))) {
      *out = c;
      return true;
    }
  }
  return false;
}

bool is_number_like(std::string_view s) {
  double v = 0.0;
  return parse_double(s, &v) != NumStatus::kNotANumber;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : lx_(text) {}

  ParseResult run() {
    ParseResult r;
    if (parse_hierarchy() && parse_motion()) {
      r.clip = std::move(clip_);
    } else {
      r.error = std::move(err_);
      if (r.error.message.empty()) r.error.message = "malformed BVH";  // not reached
    }
    return r;
  }

 private:
  struct Open {  // a joint whose '}' has not been seen yet
    int joint;
    int open_line;
    bool has_offset;
    bool has_channels;
    bool has_child_joint;
  };

  bool fail(int line, std::string message) {
    err_.line = line;
    err_.message = std::move(message);
    return false;
  }

  // Next token, reading further lines as needed; false at the end of the text.
  bool next(std::string_view* t) {
    while (ti_ >= lx_.tokens().size()) {
      if (!lx_.next_line()) return false;
      ti_ = 0;
    }
    *t = lx_.tokens()[ti_++];
    return true;
  }
  // Next token on the current line only.
  bool next_on_line(std::string_view* t) {
    if (ti_ >= lx_.tokens().size()) return false;
    *t = lx_.tokens()[ti_++];
    return true;
  }
  bool peek_on_line(std::string_view* t) const {
    if (ti_ >= lx_.tokens().size()) return false;
    *t = lx_.tokens()[ti_];
    return true;
  }

  bool number(std::string_view tok, const char* what, double* out) {
    switch (parse_double(tok, out)) {
      case NumStatus::kOk:
        return true;
      case NumStatus::kNotANumber:
        return fail(lx_.line(), std::string(what) + " " + quote(tok) + " is not a number");
      case NumStatus::kNonFinite:
        return fail(lx_.line(), std::string(what) + " " + quote(tok) + " is not finite");
      case NumStatus::kOutOfRange:
        return fail(lx_.line(),
                    std::string(what) + " " + quote(tok) + " is outside the range of a double");
    }
    return false;
  }

  bool read_offset(Eigen::Vector3d* offset) {
    for (int k = 0; k < 3; ++k) {
      std::string_view t;
      if (!next_on_line(&t)) {
        return fail(lx_.line(), "OFFSET needs 3 numbers on its line, found " + std::to_string(k));
      }
      if (!number(t, "OFFSET value", &(*offset)[k])) return false;
    }
    std::string_view t;
    if (peek_on_line(&t) && is_number_like(t)) {
      return fail(lx_.line(), "OFFSET has more than 3 numbers");
    }
    return true;
  }

  bool read_channels(Open* open) {
    Joint& j = clip_.joints[static_cast<size_t>(open->joint)];
    if (open->has_channels) return fail(lx_.line(), "second CHANNELS for joint " + quote(j.name));
    if (open->has_child_joint) {
      return fail(lx_.line(),
                  "CHANNELS of joint " + quote(j.name) + " after its first child JOINT");
    }
    open->has_channels = true;
    std::string_view t;
    if (!next_on_line(&t)) return fail(lx_.line(), "CHANNELS needs a channel count");
    int n = 0;
    if (!parse_int(t, &n))
      return fail(lx_.line(), "CHANNELS count " + quote(t) + " is not an integer");
    if (n < 0 || n > 6) {
      return fail(lx_.line(), "CHANNELS count " + std::to_string(n) + " is not in 0..6");
    }
    j.channels.clear();
    for (int k = 0; k < n; ++k) {
      if (!next_on_line(&t)) {
        return fail(lx_.line(), "CHANNELS " + std::to_string(n) + " lists only " +
                                    std::to_string(k) + " channel names");
      }
      Channel c{};
      if (!parse_channel(t, &c)) return fail(lx_.line(), "unknown channel " + quote(t));
      for (Channel prev : j.channels) {
        if (prev == c) {
          return fail(lx_.line(),
                      "channel " + std::string(channel_name(c)) + " listed twice in CHANNELS");
        }
      }
      j.channels.push_back(c);
    }
    Channel extra{};
    if (peek_on_line(&t) && parse_channel(t, &extra)) {
      return fail(lx_.line(), "CHANNELS " + std::to_string(n) + " lists more than " +
                                  std::to_string(n) + " channel names");
    }
    j.first_channel = channel_total_;
    channel_total_ += n;
    return true;
  }

  // After ROOT/JOINT: the name on the same line; appends the joint.
  bool new_joint(std::string_view keyword, int parent) {
    std::string_view name;
    if (!next_on_line(&name) || name == "{" || name == "}") {
      return fail(lx_.line(), std::string(keyword) + " needs a name on its line");
    }
    if (!names_.insert(name).second) {
      return fail(lx_.line(), "duplicate joint name " + quote(name));
    }
    if (clip_.joints.size() >= static_cast<size_t>(INT_MAX / 8)) {
      return fail(lx_.line(), "too many joints");
    }
    Joint j;
    j.name = std::string(name);
    j.parent = parent;
    j.first_channel = channel_total_;
    clip_.joints.push_back(std::move(j));
    return true;
  }

  bool parse_hierarchy() {
    std::string_view t;
    if (!next(&t)) return fail(lx_.eof_line(), "empty file: expected HIERARCHY");
    if (t != "HIERARCHY") return fail(lx_.line(), "expected HIERARCHY, found " + quote(t));
    if (!next(&t)) return fail(lx_.eof_line(), "unexpected end of file: expected ROOT");
    if (t != "ROOT") return fail(lx_.line(), "expected ROOT, found " + quote(t));
    if (!new_joint("ROOT", -1)) return false;

    enum class State { kJointOpen, kInJoint, kSiteOpen, kInSite };
    State state = State::kJointOpen;
    std::vector<Open> stack;
    bool site_has_offset = false;
    int site_line = 0;
    Eigen::Vector3d site_offset = Eigen::Vector3d::Zero();

    for (;;) {
      if (!next(&t)) {
        const int eof = lx_.eof_line();
        switch (state) {
          case State::kJointOpen:
            return fail(eof, "unexpected end of file: expected '{' after joint " +
                                 quote(clip_.joints.back().name));
          case State::kSiteOpen:
            return fail(eof, "unexpected end of file: expected '{' after End Site");
          case State::kInSite:
            return fail(eof,
                        "unexpected end of file: missing '}' for the End Site opened on line " +
                            std::to_string(site_line));
          case State::kInJoint: {
            const Open& o = stack.back();
            return fail(eof, "unexpected end of file: missing '}' for joint " +
                                 quote(clip_.joints[static_cast<size_t>(o.joint)].name) +
                                 " opened on line " + std::to_string(o.open_line));
          }
        }
      }
      const int line = lx_.line();
      switch (state) {
        case State::kJointOpen:
          if (t != "{") {
            return fail(line, "expected '{' after joint " + quote(clip_.joints.back().name) +
                                  ", found " + quote(t));
          }
          stack.push_back(
              Open{static_cast<int>(clip_.joints.size()) - 1, line, false, false, false});
          state = State::kInJoint;
          break;
        case State::kSiteOpen:
          if (t != "{") return fail(line, "expected '{' after End Site, found " + quote(t));
          site_line = line;
          site_has_offset = false;
          state = State::kInSite;
          break;
        case State::kInSite:
          if (t == "OFFSET") {
            if (site_has_offset) return fail(line, "second OFFSET in End Site");
            site_has_offset = true;
            if (!read_offset(&site_offset)) return false;
          } else if (t == "}") {
            if (!site_has_offset) return fail(line, "End Site has no OFFSET");
            clip_.joints[static_cast<size_t>(stack.back().joint)].end_sites.push_back(site_offset);
            state = State::kInJoint;
          } else {
            return fail(line, "unexpected " + quote(t) + " in End Site (only OFFSET is allowed)");
          }
          break;
        case State::kInJoint: {
          Open& o = stack.back();
          Joint& j = clip_.joints[static_cast<size_t>(o.joint)];
          if (t == "OFFSET") {
            if (o.has_offset) return fail(line, "second OFFSET for joint " + quote(j.name));
            o.has_offset = true;
            if (!read_offset(&j.offset)) return false;
          } else if (t == "CHANNELS") {
            if (!read_channels(&o)) return false;
          } else if (t == "JOINT") {
            o.has_child_joint = true;
            if (!new_joint("JOINT", o.joint)) return false;
            state = State::kJointOpen;
          } else if (t == "End") {
            std::string_view site;
            if (!next_on_line(&site) || site != "Site") {
              return fail(line, "expected 'End Site'");
            }
            state = State::kSiteOpen;
          } else if (t == "}") {
            if (!o.has_offset) return fail(line, "joint " + quote(j.name) + " has no OFFSET");
            stack.pop_back();
            if (stack.empty()) return expect_motion();
          } else if (t == "ROOT") {
            return fail(line, "second ROOT inside joint " + quote(j.name) +
                                  " (only one skeleton per file is supported)");
          } else if (t == "MOTION") {
            return fail(line, "MOTION before the hierarchy is closed: missing '}' for joint " +
                                  quote(j.name) + " opened on line " + std::to_string(o.open_line));
          } else if (t == "{") {
            return fail(line, "unexpected '{' (a '{' must follow ROOT, JOINT or End Site)");
          } else {
            return fail(line, "unknown keyword " + quote(t));
          }
          break;
        }
      }
    }
  }

  // After the root's '}': the MOTION keyword, alone on the rest of its line.
  bool expect_motion() {
    std::string_view t;
    if (!next(&t)) return fail(lx_.eof_line(), "unexpected end of file: expected MOTION");
    const int line = lx_.line();
    if (t == "ROOT") return fail(line, "second ROOT (only one skeleton per file is supported)");
    if (t == "}") return fail(line, "unmatched '}'");
    if (t != "MOTION") return fail(line, "unknown keyword " + quote(t) + " (expected MOTION)");
    if (peek_on_line(&t)) return fail(line, "unexpected " + quote(t) + " after MOTION");
    return true;
  }

  bool parse_motion() {
    int frames = -1;
    int frames_line = 0;
    bool has_time = false;
    while (frames < 0 || !has_time) {
      if (!lx_.next_line()) {
        return fail(lx_.eof_line(), frames < 0 ? "unexpected end of file: expected 'Frames:'"
                                               : "unexpected end of file: expected 'Frame Time:'");
      }
      const auto& toks = lx_.tokens();
      const int line = lx_.line();
      if (toks.empty()) continue;
      if (toks[0] == "Frames:") {
        if (frames >= 0) return fail(line, "second 'Frames:' line");
        if (toks.size() != 2) return fail(line, "expected 'Frames: <count>'");
        int n = 0;
        if (!parse_int(toks[1], &n)) {
          return fail(line, "frame count " + quote(toks[1]) + " is not an integer");
        }
        if (n < 0) return fail(line, "negative frame count " + std::to_string(n));
        frames = n;
        frames_line = line;
      } else if (toks[0] == "Frame" && toks.size() >= 2 && toks[1] == "Time:") {
        if (has_time) return fail(line, "second 'Frame Time:' line");
        if (toks.size() != 3) return fail(line, "expected 'Frame Time: <seconds>'");
        if (!number(toks[2], "frame time", &clip_.frame_time_s)) return false;
        if (clip_.frame_time_s < 0.0) return fail(line, "negative frame time");
        has_time = true;
      } else if (is_number_like(toks[0])) {
        return fail(line,
                    frames < 0 ? "frame data before 'Frames:'" : "frame data before 'Frame Time:'");
      } else {
        return fail(line,
                    "unknown keyword " + quote(toks[0]) + " (expected 'Frames:' or 'Frame Time:')");
      }
    }
    clip_.frame_count = frames;
    const size_t cc = static_cast<size_t>(channel_total_);
    // Reserve no more than the remaining text could hold (2 characters per value at least).
    const size_t want = static_cast<size_t>(frames) * cc;
    const size_t cap = lx_.remaining_chars() / 2 + 1;
    clip_.values.reserve(want < cap ? want : cap);
    const std::string declared =
        "'Frames: " + std::to_string(frames) + "' on line " + std::to_string(frames_line);
    int seen = 0;
    int blank_lines = 0;
    while (lx_.next_line()) {
      const auto& toks = lx_.tokens();
      const int line = lx_.line();
      if (toks.empty()) {  // blank line (a frame of a clip without channels, too)
        ++blank_lines;
        continue;
      }
      if (seen == frames) return fail(line, "more frame lines than " + declared + " declares");
      if (toks.size() != cc) {
        return fail(line, "frame " + std::to_string(seen) + " has " + std::to_string(toks.size()) +
                              " values, expected " + std::to_string(cc));
      }
      for (std::string_view tok : toks) {
        double v = 0.0;
        if (!number(tok, "frame value", &v)) return false;
        clip_.values.push_back(v);
      }
      ++seen;
    }
    if (seen < frames && cc > 0) {
      return fail(lx_.eof_line(), "file ends after " + std::to_string(seen) + " frame lines, but " +
                                      declared + " declares " + std::to_string(frames));
    }
    // Without channels a frame is a blank line: the file must hold them (give or take the final
    // newline), or a short file could claim a billion frames that every reader then walks.
    if (cc == 0 && frames > blank_lines + 1) {
      return fail(lx_.eof_line(), "a clip without channels: " + declared + " declares " +
                                      std::to_string(frames) + " frames, but only " +
                                      std::to_string(blank_lines) + " frame lines follow");
    }
    if (cc == 0) clip_.values.clear();
    return true;
  }

  Lexer lx_;
  size_t ti_ = 0;
  int channel_total_ = 0;
  Clip clip_;
  ParseError err_;
  std::unordered_set<std::string_view> names_;
};

}  // namespace

ParseResult parse(std::string_view text) { return Parser(text).run(); }

ParseResult read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ParseResult r;
    r.error = ParseError{0, "cannot open '" + path + "'"};
    return r;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    ParseResult r;
    r.error = ParseError{0, "cannot read '" + path + "'"};
    return r;
  }
  return parse(ss.str());
}

}  // namespace suitkf::bvh
