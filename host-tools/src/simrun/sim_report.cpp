#include "suitkf/simrun/sim_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "suitkf/json/json_string.hpp"

namespace suitkf::simrun {
namespace {

std::string quoted(const std::string& s) { return json::json_string(s); }

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string three(double truth, double raw, double filtered) {
  return "{\"truth\": " + num(truth) + ", \"raw\": " + num(raw) +
         ", \"filtered\": " + num(filtered) + "}";
}

std::string cell(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The run's identity, its streams and the frames' accounting: the same for a clip and a recording.
void json_run(const SimOptions& o, const SimResult& r, std::ostringstream& j) {
  const log::PoseStream& s = r.logged.stream;
  j << "  \"board_rate_hz\": " << num(r.board_rate_hz)
    << ",\n  \"sensor_stream\": {\"frames\": " << r.board_frames
    << ", \"messages\": " << r.sensor_messages << ", \"bytes\": " << r.sensor_bytes
    << ", \"dropouts\": " << r.model_dropouts << ", \"spikes\": " << r.model_spikes
    << ", \"twists\": " << r.model_twists << "},\n";
  j << "  \"frames\": {\"sent_by_sensors\": " << r.board_frames
    << ", \"received\": " << r.frames_received << ", \"held\": " << r.frames_held
    << ", \"missed\": " << s.missed_frames << ", \"gaps\": " << s.gaps.size()
    << ", \"duplicates\": " << s.duplicate_frames << ", \"restarts\": " << s.restarts
    << ", \"undecodable\": " << s.undecodable << ", \"pose_frames_in_log\": " << s.poses.size()
    << ", \"log_records\": " << r.logged.read_report.records
    << ", \"corrupt_records\": " << r.logged.read_report.corrupt_records << "},\n";
  if (!s.diagnostics.empty()) {
    const protocol::Diagnostics& d = s.diagnostics.back();
    j << "  \"device_diagnostics\": {\"frame_rate_hz\": " << num(d.frame_rate_hz_x100 / 100.0)
      << ", \"dropped_samples\": " << d.dropped_samples
      << ", \"stale_samples\": " << d.stale_samples
      << ", \"filter_time_mean_us\": " << d.filter_time_mean_us
      << ", \"filter_time_max_us\": " << d.filter_time_max_us
      << ", \"link_frames_dropped\": " << d.link_frames_dropped << "},\n";
  }
}

void json_tail(const SimOptions& o, const SimResult& r, std::ostringstream& j) {
  j << "  \"wall_s\": " << num(r.board.wall_s)
    << ",\n  \"sensor_model\": " << quoted(format_suit_sensor_model(o.model)) << "\n}\n";
}

std::string json_head(const SimOptions& o) {
  return "{\n  \"input\": " + quoted(o.input) + ",\n  \"board\": " + quoted(o.board) +
         ",\n  \"protocol\": " + quoted(o.protocol) + ",\n  \"transport\": " + quoted(o.transport) +
         ",\n  \"seed\": " + std::to_string(o.seed) + ",\n  \"log\": " + quoted(o.log_path) + ",\n";
}

constexpr const char* kNoTruth =
    "a suit recording has no ground truth: joint-angle error, lag and foot skate need a clip "
    "(CLIP.bvh)";

std::string recording_json(const SimOptions& o, const SimResult& r) {
  const RecordingFigures& f = r.recording_figures;
  auto two = [](double raw, double filtered) {
    return "{\"raw\": " + num(raw) + ", \"filtered\": " + num(filtered) + "}";
  };
  std::ostringstream j;
  j << json_head(o) << "  \"recording\": {\"first_row\": " << r.input.first_frame
    << ", \"rate_hz\": " << num(r.input.clip_rate_hz) << ", \"recorded_segments\": [";
  const log::KnownTopology& suit = *o.model.suit;
  std::string silent;
  int n = 0;
  for (int s = 0; s < suit.count; ++s) {
    if (s < static_cast<int>(r.input.recorded.size()) && r.input.recorded[s]) {
      j << (n++ ? ", " : "") << quoted(suit.segments[s].name);
    } else if (suit.segments[s].has_sensor) {
      silent += (silent.empty() ? "" : ", ") + quoted(suit.segments[s].name);
    }
  }
  j << "], \"silent_sensors\": [" << silent << "]},\n";
  json_run(o, r, j);
  j << "  \"ground_truth\": false,\n  \"note\": " << quoted(kNoTruth) << ",\n";
  j << "  \"frames_compared\": " << f.frames << ",\n";
  j << "  \"jitter_deg_s2\": " << two(f.raw_jitter_deg_s2, f.filtered_jitter_deg_s2) << ",\n";
  j << "  \"jitter_by_segment\": [";
  for (size_t i = 0; i < f.segments.size(); ++i) {
    const RecordedSegmentJitter& e = f.segments[i];
    j << (i ? ",\n    " : "\n    ") << "{\"segment\": " << quoted(e.segment)
      << ", \"relative_to\": " << quoted(e.relative_to) << ", \"raw\": " << num(e.raw_deg_s2)
      << ", \"filtered\": " << num(e.filtered_deg_s2) << "}";
  }
  j << "\n  ],\n";
  j << "  \"dof_violation_deg\": " << two(f.raw_dof_violation_deg, f.filtered_dof_violation_deg)
    << ",\n";
  j << "  \"range_violation_pct\": "
    << two(f.raw_range_violation_pct, f.filtered_range_violation_pct) << ",\n";
  json_tail(o, r, j);
  return j.str();
}

std::string clip_json(const SimOptions& o, const SimResult& r) {
  const SimFigures& f = r.figures;
  const double ms_per_frame = f.rate_hz > 0 ? 1000.0 / f.rate_hz : 0;
  std::ostringstream j;
  j << json_head(o) << "  \"clip\": {\"frames\": " << r.input.clip.frame_count
    << ", \"rate_hz\": " << num(r.input.clip_rate_hz)
    << ", \"first_frame_compared\": " << f.first_frame << ", \"frames_compared\": " << f.frames
    << "},\n";
  json_run(o, r, j);
  j << "  \"joint_angle_rms_deg\": {\n    \"definition\": \"rotation of each joint that carries "
       "a sensor relative to its nearest ancestor that carries one (the root: world)\",\n"
    << "    \"all\": {\"raw\": " << num(f.raw_rms_deg)
    << ", \"filtered\": " << num(f.filtered_rms_deg) << "},\n    \"joints\": [";
  for (size_t i = 0; i < f.joints.size(); ++i) {
    const JointError& e = f.joints[i];
    j << (i ? ",\n      " : "\n      ") << "{\"joint\": " << quoted(e.joint)
      << ", \"relative_to\": " << quoted(e.relative_to) << ", \"raw\": " << num(e.raw_deg)
      << ", \"filtered\": " << num(e.filtered_deg) << "}";
  }
  j << "\n    ]\n  },\n";
  j << "  \"jitter_deg_s2\": "
    << three(f.truth.jitter_deg_s2, f.raw.jitter_deg_s2, f.filtered.jitter_deg_s2) << ",\n";
  j << "  \"lag_ms\": "
    << three(0, f.raw.lag_frames * ms_per_frame, f.filtered.lag_frames * ms_per_frame) << ",\n";
  j << "  \"dof_violation_deg\": "
    << three(f.truth.dof_violation_deg, f.raw.dof_violation_deg, f.filtered.dof_violation_deg)
    << ",\n";
  j << "  \"knee_elbow_dof_violation_deg\": "
    << three(f.truth.suit_hinge_dof_violation_deg, f.raw.suit_hinge_dof_violation_deg,
             f.filtered.suit_hinge_dof_violation_deg)
    << ",\n";
  j << "  \"range_violation_pct\": "
    << three(f.truth.range_violation_pct, f.raw.range_violation_pct, f.filtered.range_violation_pct)
    << ",\n";
  j << "  \"foot_skate_m_s\": "
    << three(f.truth.foot_skate_m_s, f.raw.foot_skate_m_s, f.filtered.foot_skate_m_s) << ",\n";
  if (o.calibrate) {
    j << "  \"calibration\": {\"log\": " << quoted(r.calibration_log)
      << ", \"facing_true_deg\": " << num(r.facing_true_deg)
      << ", \"facing_fitted_deg\": " << num(r.facing_fitted_deg)
      << ", \"facing_hinges\": " << r.facing_hinges << ", \"joints\": [";
    for (size_t i = 0; i < r.functional_joints.size(); ++i) {
      const FunctionalJoint& fj = r.functional_joints[i];
      j << (i ? ",\n      " : "\n      ")
        << "{\"segment\": " << quoted(o.model.suit->segments[fj.segment].name)
        << ", \"dof\": " << int(fj.truth.dof)
        << ", \"fit\": " << quoted(calibration::to_string(fj.fitted.outcome))
        << ", \"axis_error_deg\": " << num(fj.axis_error_deg)
        << ", \"uncertainty_deg\": " << num(fj.fitted.uncertainty_deg) << "}";
    }
    j << "\n    ]},\n";
  }
  json_tail(o, r, j);
  return j.str();
}

std::string table_head(const SimOptions& o, const SimResult& r) {
  char line[400];
  std::snprintf(line, sizeof line,
                "%s on %s: %d sensor frames at %.0f Hz (%ld %s messages, %ld bytes) -> %d pose "
                "frames logged, %llu missed, %d held; %.1f s\n",
                o.input.c_str(), o.board.c_str(), r.board_frames, r.board_rate_hz,
                r.sensor_messages, o.protocol.c_str(), r.sensor_bytes, r.frames_received,
                static_cast<unsigned long long>(r.logged.stream.missed_frames), r.frames_held,
                r.board.wall_s);
  return line;
}

std::string recording_table(const SimOptions& o, const SimResult& r) {
  const RecordingFigures& f = r.recording_figures;
  std::ostringstream t;
  char line[200];
  t << table_head(o, r) << "no ground truth (" << kNoTruth << ")\n";
  std::snprintf(line, sizeof line, "%-16s %-14s %10s %10s\n", "segment", "relative to", "raw",
                "filtered");
  t << "jitter (deg/s^2), " << f.frames << " frames at " << cell(f.rate_hz, "%.0f") << " Hz\n"
    << line;
  for (const RecordedSegmentJitter& e : f.segments) {
    std::snprintf(line, sizeof line, "%-16s %-14s %10.0f %10.0f\n", e.segment.c_str(),
                  e.relative_to.empty() ? "(world)" : e.relative_to.c_str(), e.raw_deg_s2,
                  e.filtered_deg_s2);
    t << line;
  }
  auto row = [&](const char* name, double a, double b, const char* format) {
    std::snprintf(line, sizeof line, "%-31s %10s %10s\n", name, cell(a, format).c_str(),
                  cell(b, format).c_str());
    t << line;
  };
  row("all recorded segments", f.raw_jitter_deg_s2, f.filtered_jitter_deg_s2, "%.0f");
  row("DOF violation, hinges (deg)", f.raw_dof_violation_deg, f.filtered_dof_violation_deg, "%.2f");
  row("range violations (%)", f.raw_range_violation_pct, f.filtered_range_violation_pct, "%.2f");
  return t.str();
}

// The functional calibration's joints: the axis found against the clip's, per joint.
std::string calibration_table(const SimOptions& o, const SimResult& r) {
  std::ostringstream t;
  char line[200];
  t << "\nfunctional calibration (" << r.calibration_log << "): axes sent as SetJointAxis\n";
  std::snprintf(
      line, sizeof line,
      "wearer's facing in the pose: %.2f deg, found %.2f deg from %d hinges (SetFacing)\n",
      r.facing_true_deg, r.facing_fitted_deg, r.facing_hinges);
  t << line;
  std::snprintf(line, sizeof line, "%-16s %4s %-9s %16s %10s\n", "joint", "dof", "fit",
                "axis error (deg)", "+- (deg)");
  t << line;
  for (const FunctionalJoint& fj : r.functional_joints) {
    const bool ok = fj.fitted.outcome == calibration::AxisFitOutcome::kFitted;
    std::snprintf(line, sizeof line, "%-16s %4d %-9s %16s %10.2f\n",
                  o.model.suit->segments[fj.segment].name, int(fj.truth.dof),
                  ok ? "fitted" : "refused", ok ? cell(fj.axis_error_deg, "%.2f").c_str() : "-",
                  fj.fitted.uncertainty_deg);
    t << line;
  }
  return t.str();
}

std::string clip_table(const SimOptions& o, const SimResult& r) {
  const SimFigures& f = r.figures;
  const double ms = f.rate_hz > 0 ? 1000.0 / f.rate_hz : 0;
  std::ostringstream t;
  char line[200];
  t << table_head(o, r);
  std::snprintf(line, sizeof line, "%-16s %-14s %10s %10s\n", "joint", "relative to", "raw",
                "filtered");
  t << "joint-angle RMS error (deg) against the clip, frames " << f.first_frame << ".."
    << f.first_frame + f.frames - 1 << " at " << cell(f.rate_hz, "%.0f") << " Hz\n"
    << line;
  for (const JointError& e : f.joints) {
    std::snprintf(line, sizeof line, "%-16s %-14s %10.2f %10.2f\n", e.joint.c_str(),
                  e.relative_to.empty() ? "(world)" : e.relative_to.c_str(), e.raw_deg,
                  e.filtered_deg);
    t << line;
  }
  std::snprintf(line, sizeof line, "%-31s %10.2f %10.2f\n", "all sensed joints", f.raw_rms_deg,
                f.filtered_rms_deg);
  t << line;
  std::snprintf(line, sizeof line, "\n%-31s %10s %10s %10s\n", "", "truth", "raw", "filtered");
  t << line;
  auto row = [&](const char* name, double a, double b, double c, const char* format) {
    std::snprintf(line, sizeof line, "%-31s %10s %10s %10s\n", name, cell(a, format).c_str(),
                  cell(b, format).c_str(), cell(c, format).c_str());
    t << line;
  };
  row("jitter (deg/s^2)", f.truth.jitter_deg_s2, f.raw.jitter_deg_s2, f.filtered.jitter_deg_s2,
      "%.0f");
  row("lag (ms)", 0, f.raw.lag_frames * ms, f.filtered.lag_frames * ms, "%.1f");
  row("DOF violation, hinges (deg)", f.truth.dof_violation_deg, f.raw.dof_violation_deg,
      f.filtered.dof_violation_deg, "%.2f");
  row("  at the knees and elbows (deg)", f.truth.suit_hinge_dof_violation_deg,
      f.raw.suit_hinge_dof_violation_deg, f.filtered.suit_hinge_dof_violation_deg, "%.2f");
  row("range violations (%)", f.truth.range_violation_pct, f.raw.range_violation_pct,
      f.filtered.range_violation_pct, "%.2f");
  row("foot skate (m/s)", f.truth.foot_skate_m_s, f.raw.foot_skate_m_s, f.filtered.foot_skate_m_s,
      "%.3f");
  if (o.calibrate) t << calibration_table(o, r);
  return t.str();
}

}  // namespace

std::string report_json(const SimOptions& o, const SimResult& r) {
  return r.input.recording ? recording_json(o, r) : clip_json(o, r);
}

std::string report_table(const SimOptions& o, const SimResult& r) {
  return r.input.recording ? recording_table(o, r) : clip_table(o, r);
}

}  // namespace suitkf::simrun
