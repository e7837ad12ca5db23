#include "suit_accuracy.hpp"

#include <chrono>
#include <memory>

#include "suitkf/edit/clip_axis_fit.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/evaluation/accuracy_input.hpp"
#include "suitkf/evaluation/accuracy_metrics.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::evaluation {
namespace {

constexpr double kSuitRateHz = 100.0;  // data/suit/README.md
constexpr int kQuickFrames = 2000;

// kSuit23 with the recording's sensors and the suit's default joint constraints.
void suit_model(const std::vector<bool>& sensed, BodyModel<kMaxSegments>* m) {
  m->assign(topologies::kSuit23, topologies::kSuit23Count);
  for (int i = 0; i < topologies::kSuit23Count; ++i) {
    m->segments[i].has_sensor = sensed[i];
    m->segments[i].joint = topologies::kSuit23Joints[i];
  }
}

}  // namespace

bool run_suit_accuracy(const std::string& data_dir, const std::vector<FilterSetting>& grid,
                       const SuitPicks& picks, bool quick, std::vector<SuitRow>* rows,
                       int* frames_out, std::string* error) {
  io::SuitRecording rec;
  io::LoadError err;
  const std::string path = data_dir + "/suit/qmt_fullbody_16imu_100hz.csv";
  if (!io::load_suit_recording(path, &rec, &err)) {
    *error = path + ":" + std::to_string(err.line) + ": " + err.message;
    return false;
  }
  const int n = topologies::kSuit23Count;
  const int frames = quick ? std::min(kQuickFrames, rec.row_count()) : rec.row_count();
  std::vector<int> source(n, -1);  // recording column per segment
  for (int s = 0; s < rec.segment_count(); ++s) {
    const int seg = io::suit23_segment_for(rec.segment_names[s]);
    if (seg >= 0) source[seg] = s;
  }
  std::vector<bool> sensed(n);
  std::vector<int> parents(n);
  std::vector<std::string> names(n);
  for (int i = 0; i < n; ++i) {
    sensed[i] = source[i] >= 0;
    parents[i] = topologies::kSuit23[i].parent;
    names[i] = topologies::kSuit23[i].name;
  }
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  suit_model(sensed, model.get());
  const std::vector<JointSpec> joints = model_joints(*model);
  // Segments without a sensor turn with their parent (identity joint), as the filter predicts.
  baselines::OrientationTrack in;
  in.segment_count = n;
  in.rate_hz = kSuitRateHz;
  in.q_world.assign(size_t(frames) * n, quat_identity<double>());
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      if (sensed[i]) {
        const double* q = rec.at(f, source[i]).q_wxyz;
        in.at(f, i) = normalized(Quat<double>(q[0], q[1], q[2], q[3]));
      } else if (parents[i] >= 0) {
        in.at(f, i) = in.at(f, parents[i]);
      }
    }
  std::vector<std::pair<std::string, FilterSetting>> filters;
  for (const FilterSetting& s : grid) {
    if (s.family == Family::kRaw || s.family == Family::kOneEuroAuthors)
      filters.emplace_back(family_name(s.family), s);
  }
  // Ours with the shipped defaults: the recording states no sensor noise, and without a
  // sensor-to-segment calibration its joint angles are far off any noise model (a gate set from
  // 1 degree rejects most of its samples).
  for (Family f : {Family::kOursUnconstrained, Family::kOurs, Family::kOursSmoother})
    filters.emplace_back(family_name(f), shipped_setting(f));
  filters.emplace_back("One Euro (CMU 1 deg pick)", picks.one_euro);
  filters.emplace_back("SLERP smoothing (CMU 1 deg pick)", picks.slerp);
  filters.emplace_back("Butterworth filtfilt (CMU 1 deg pick)", picks.butterworth);
  rows->clear();
  for (const auto& [label, setting] : filters) {
    const auto filter =
        setting.make(ClipModels{model.get(), model.get(), edit::output_stage_constraint_settings()},
                     edit::ClipContacts{});
    baselines::OrientationTrack out;
    const auto t0 = std::chrono::steady_clock::now();
    const Status st = filter->run(in, &out);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (st != Status::kOk) {
      *error = label + " on the suit recording: " + to_string(st);
      return false;
    }
    const AccuracyFigures f = summarize(measure(local_rotations(out, parents), nullptr, names,
                                                joints, kSuitRateHz, nullptr, nullptr));
    rows->push_back(SuitRow{label, setting.params, f.jitter_deg_s2, f.dof_deg,
                            f.range_violation_pct, 1e6 * s / frames});
  }
  *frames_out = frames;
  return true;
}

}  // namespace suitkf::evaluation
