#include "suitkf/simrun/heading_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/json/json_string.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/board_runner.hpp"
#include "suitkf/simrun/simulation.hpp"
#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::simrun {
namespace {

int suit_segment(const std::string& name) {
  for (int i = 0; i < topologies::kSuit23Count; ++i)
    if (name == topologies::kSuit23[i].name) return i;
  return -1;
}

double disturbance_at_s(const HeadingBenchOptions& o) {
  return o.disturbance_at_s >= 0 ? o.disturbance_at_s : 0.5 * o.seconds;
}

bool set_param(const std::string& name, double value, SuitSensorModel* model, std::string* error) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return set_suit_sensor_param(name, text, model, error);
}

// One `suitkf sim` capture of `clip` looped to o.seconds, at the boards' defaults.
bool simulate(const HeadingBenchOptions& o, const std::string& clip, const BoardInfo& board,
              bool errors, bool alignment, SimResult* out, std::string* error) {
  sim::SensorModelParams params;
  params.noise_deg = o.noise_deg;
  params.gyro = o.gyro;
  SimOptions s;
  s.input = clip;
  s.board = board.name;
  s.model = uniform_sensor_model(*log::find_topology("suit23"), params);
  s.seed = o.seed;
  s.loop_s = o.seconds;
  if (errors) {
    if (!set_param("heading-walk-deg-per-sqrt-s", o.walk_deg_per_sqrt_s, &s.model, error) ||
        !set_param("heading-offset-deg", o.offset_deg, &s.model, error))
      return false;
    for (const std::string& seg : o.disturbed) {
      if (!set_param(seg + ".heading-disturbance-at-s", disturbance_at_s(o), &s.model, error) ||
          !set_param(seg + ".heading-disturbance-deg", o.disturbance_deg, &s.model, error) ||
          !set_param(seg + ".heading-disturbance-s", o.disturbance_s, &s.model, error))
        return false;
    }
  }
  s.run.elf = default_image_path(o.build_dir, board);
  s.run.work_dir = o.work_dir;
  s.run.heading_alignment = alignment;
  // QEMU runs the suit's loop about 8 times slower than its clock here (measured: 3 614 frames
  // of the mps2-an386 image in 300 s).
  s.run.timeout_s = 20 * o.seconds + 120;
  s.log_path = o.work_dir + "/heading-bench.skflog";
  const bool ok = run_simulation(s, out, error);
  std::remove(s.log_path.c_str());
  return ok;
}

double rms(const std::vector<double>& e, size_t begin, size_t end) {
  double sum = 0;
  for (size_t k = begin; k < end; ++k) sum += e[k] * e[k];
  return end > begin ? std::sqrt(sum / double(end - begin)) : 0.0;
}

// Seconds from frame `from` until the error's 0.25-s running RMS stays within
// kRecoveredWithinDeg of the clean run's for kRecoveryHoldS; -2 if it never does.
double recovery_s(const std::vector<double>& e, const std::vector<double>& clean, size_t from,
                  double rate_hz) {
  const size_t w = std::max<size_t>(1, size_t(0.25 * rate_hz));
  const size_t hold = size_t(kRecoveryHoldS * rate_hz);
  size_t held = 0;
  for (size_t k = std::max(from, w); k < e.size(); ++k) {
    const double d = std::fabs(rms(e, k - w, k) - rms(clean, k - w, k));
    held = d <= kRecoveredWithinDeg ? held + 1 : 0;
    if (held > hold) return double(k - hold - from) / rate_hz;
  }
  return -2;
}

int sensed_ancestor(const SimResult& r, int joint) {
  const std::vector<int>& sensed = r.input.map.sensor_joints;
  for (int p = r.input.clip.joints[joint].parent; p >= 0; p = r.input.clip.joints[p].parent)
    if (std::find(sensed.begin(), sensed.end(), p) != sensed.end()) return p;
  return -1;
}

bool capture(const HeadingBenchOptions& o, const std::string& clip, const BoardInfo& board,
             HeadingCapture* out, std::string* error, void (*progress)(const std::string&)) {
  const std::string name = clip_name(clip);
  const bool host = board.name == std::string("host");
  auto say = [&](const char* what) {
    if (progress != nullptr) progress(name + " on " + board.name + ": " + what);
  };
  SimResult clean, on, off;
  say("no heading error");
  if (!simulate(o, clip, board, false, true, &clean, error)) return false;
  say("heading errors, the boards' loop");
  if (!simulate(o, clip, board, true, true, &on, error)) return false;
  if (host) {
    say("heading errors, the heading alignment off");
    if (!simulate(o, clip, board, true, false, &off, error)) return false;
  }
  const bvh::Clip& truth = clean.input.clip;
  const int first = clean.input.first_frame;
  const auto series = [&](const bvh::Clip& c) {
    return joint_error_series_deg(truth, c, clean.input.map, first);
  };
  const auto e_clean = series(clean.out_clip), e_raw = series(on.raw_clip),
             e_on = series(on.out_clip);
  const auto e_off = host ? series(off.out_clip) : decltype(e_on){};
  if (e_clean.empty() || e_on.size() != e_clean.size() || e_raw.size() != e_clean.size()) {
    *error = name + ": the captures do not compare frame for frame";
    return false;
  }
  const double rate = 1.0 / truth.frame_time_s;
  const size_t frames = e_clean[0].size();
  const size_t window = std::min(frames, size_t(o.window_s * rate));
  const size_t end_frame = size_t((disturbance_at_s(o) + o.disturbance_s) * rate);
  std::vector<int> disturbed;
  for (const std::string& s : o.disturbed) disturbed.push_back(suit_segment(s));
  const sim::SuitRetarget& map = clean.input.map;
  HeadingCapture c;
  c.clip = name;
  c.board = board.name;
  c.seconds = double(frames) / rate;
  c.window_s = double(window) / rate;
  c.disturbance_end_s = disturbance_at_s(o) + o.disturbance_s;
  for (size_t i = 0; i < map.sensor_joints.size(); ++i) {
    const int j = map.sensor_joints[i];
    const int seg = map.segment_of_clip_joint[size_t(j)];
    if (seg < 0) continue;  // a sensed joint always drives a suit segment
    const int ancestor = sensed_ancestor(clean, j);
    HeadingJoint h;
    h.joint = truth.joints[size_t(j)].name;
    h.dof = topologies::kSuit23[seg].parent == kNoParent ? 3 : topologies::kSuit23Joints[seg].dof;
    const auto both = [&](const std::vector<double>& e, double* f, double* l) {
      *f = rms(e, 0, window);
      *l = rms(e, frames - window, frames);
    };
    both(e_clean[i], &h.clean_first, &h.clean_last);
    both(e_raw[i], &h.raw_first, &h.raw_last);
    both(e_on[i], &h.on_first, &h.on_last);
    if (host) both(e_off[i], &h.off_first, &h.off_last);
    const int ancestor_seg = ancestor < 0 ? -1 : map.segment_of_clip_joint[size_t(ancestor)];
    const bool touched = std::count(disturbed.begin(), disturbed.end(), seg) > 0 ||
                         std::count(disturbed.begin(), disturbed.end(), ancestor_seg) > 0;
    if (touched && end_frame < frames) {
      h.recovery_on_s = recovery_s(e_on[i], e_clean[i], end_frame, rate);
      if (host) h.recovery_off_s = recovery_s(e_off[i], e_clean[i], end_frame, rate);
    }
    c.joints.push_back(h);
  }
  *out = std::move(c);
  return true;
}

std::string recovery_text(double s) {
  char b[16];
  if (s == -1) return "-";
  if (s == -2) return "never";
  std::snprintf(b, sizeof b, "%.2f", s);
  return b;
}

std::string number_or_null(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

}  // namespace

bool run_heading_bench(const HeadingBenchOptions& o, std::vector<HeadingCapture>* captures,
                       std::string* error, void (*progress)(const std::string&)) {
  const BoardInfo* board = find_board(o.board);
  if (board == nullptr) {
    *error = "unknown board '" + o.board + "'";
    return false;
  }
  if (board->name != std::string("host")) {
    *error = "board '" + o.board +
             "': the images do not run the heading alignment (off on the "
             "boards); bench heading runs board host";
    return false;
  }
  for (const std::string& s : o.disturbed) {
    if (suit_segment(s) < 0) {
      *error = "unknown suit segment '" + s + "'";
      return false;
    }
  }
  for (const std::string& clip : o.clips) {
    HeadingCapture c;
    if (!capture(o, clip, *board, &c, error, progress)) return false;
    captures->push_back(std::move(c));
  }
  return true;
}

bool heading_goal_met(const HeadingJoint& j) {
  return j.dof <= 2 ? j.on_last <= kHeadingGoalRatio * j.clean_last : j.on_last <= j.raw_last;
}

std::string heading_bench_table(const HeadingBenchOptions& o,
                                const std::vector<HeadingCapture>& captures) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "suitkf bench heading: the boards' defaults through suitkf sim, %.1f deg sensor "
                "noise, %s, seed %llu\nheading errors: a walk of %.2f deg/sqrt(s) on every "
                "sensor from an offset within +-%.0f deg; %.0f deg for %.0f s on",
                o.noise_deg, o.gyro ? "with the gyro" : "orientation only",
                static_cast<unsigned long long>(o.seed), o.walk_deg_per_sqrt_s, o.offset_deg,
                o.disturbance_deg, o.disturbance_s);
  out += line;
  for (const std::string& s : o.disturbed) out += " " + s;
  std::snprintf(line, sizeof line,
                "\njoint-angle RMS error (deg) over the first and the last window; 'clean': no "
                "heading error; 'off': the heading alignment off; recovery: s from the "
                "disturbance's end until within %.0f deg of clean (held %.0f s)\n",
                kRecoveredWithinDeg, kRecoveryHoldS);
  out += line;
  int hinge_met = 0, hinges = 0, ball_met = 0, balls = 0;
  for (const HeadingCapture& c : captures) {
    std::snprintf(line, sizeof line,
                  "\n%s on %s, %.0f s, windows of %.0f s, the disturbance ending at %.0f s\n"
                  "%-14s %3s %7s %15s %15s %15s %8s %13s\n",
                  c.clip.c_str(), c.board.c_str(), c.seconds, c.window_s, c.disturbance_end_s,
                  "joint", "dof", "clean", "raw first/last", "off first/last", "on first/last",
                  "on/clean", "recovery on/off");
    out += line;
    for (const HeadingJoint& j : c.joints) {
      const bool met = heading_goal_met(j);
      (j.dof <= 2 ? hinges : balls) += 1;
      (j.dof <= 2 ? hinge_met : ball_met) += met;
      char off[32] = "-";
      if (j.off_last >= 0) std::snprintf(off, sizeof off, "%6.2f /%6.2f", j.off_first, j.off_last);
      const std::string rec =
          recovery_text(j.recovery_on_s) + " / " + recovery_text(j.recovery_off_s);
      std::snprintf(line, sizeof line,
                    "%-14s %3d %7.2f %6.2f /%6.2f %15s %6.2f /%6.2f %7.2f%s %13s\n",
                    j.joint.c_str(), j.dof, j.clean_last, j.raw_first, j.raw_last, off, j.on_first,
                    j.on_last, j.clean_last > 0 ? j.on_last / j.clean_last : 0.0, met ? " " : "*",
                    rec == "- / -" ? "" : rec.c_str());
      out += line;
    }
  }
  std::snprintf(line, sizeof line,
                "\ngoals met (* marks a miss): hinges and two-axis joints at most %.2f x clean "
                "over the last window %d/%d; ball joints, spine, head and root no worse than raw "
                "%d/%d\n",
                kHeadingGoalRatio, hinge_met, hinges, ball_met, balls);
  out += line;
  return out;
}

std::string heading_bench_json(const HeadingBenchOptions& o,
                               const std::vector<HeadingCapture>& captures) {
  std::string out = "{\"noise_deg\": " + number_or_null(o.noise_deg) +
                    ", \"gyro\": " + (o.gyro ? "true" : "false") +
                    ", \"seed\": " + std::to_string(o.seed) +
                    ", \"walk_deg_per_sqrt_s\": " + number_or_null(o.walk_deg_per_sqrt_s) +
                    ", \"offset_deg\": " + number_or_null(o.offset_deg) +
                    ", \"disturbance_deg\": " + number_or_null(o.disturbance_deg) +
                    ", \"disturbance_s\": " + number_or_null(o.disturbance_s) +
                    ", \"goal_ratio\": " + number_or_null(kHeadingGoalRatio) + ", \"captures\": [";
  for (size_t k = 0; k < captures.size(); ++k) {
    const HeadingCapture& c = captures[k];
    out += std::string(k ? ", " : "") + "{\"clip\": " + json::json_string(c.clip) +
           ", \"board\": " + json::json_string(c.board) +
           ", \"seconds\": " + number_or_null(c.seconds) +
           ", \"window_s\": " + number_or_null(c.window_s) +
           ", \"disturbance_end_s\": " + number_or_null(c.disturbance_end_s) + ", \"joints\": [";
    for (size_t i = 0; i < c.joints.size(); ++i) {
      const HeadingJoint& j = c.joints[i];
      out += std::string(i ? ", " : "") + "{\"joint\": " + json::json_string(j.joint) +
             ", \"dof\": " + std::to_string(j.dof) +
             ", \"clean_first\": " + number_or_null(j.clean_first) +
             ", \"clean_last\": " + number_or_null(j.clean_last) +
             ", \"raw_first\": " + number_or_null(j.raw_first) +
             ", \"raw_last\": " + number_or_null(j.raw_last) +
             ", \"on_first\": " + number_or_null(j.on_first) +
             ", \"on_last\": " + number_or_null(j.on_last) +
             ", \"off_first\": " + (j.off_last >= 0 ? number_or_null(j.off_first) : "null") +
             ", \"off_last\": " + (j.off_last >= 0 ? number_or_null(j.off_last) : "null") +
             ", \"disturbed\": " + (j.recovery_on_s != -1 ? "true" : "false") +
             ", \"recovery_on_s\": " +
             (j.recovery_on_s >= 0 ? number_or_null(j.recovery_on_s) : "null") +
             ", \"recovery_off_s\": " +
             (j.recovery_off_s >= 0 ? number_or_null(j.recovery_off_s) : "null") +
             ", \"goal_met\": " + (heading_goal_met(j) ? "true" : "false") + "}";
    }
    out += "]}";
  }
  return out + "]}\n";
}

}  // namespace suitkf::simrun
