#include "suitkf/evaluation/accuracy_bench.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "filter_grid.hpp"
#include "held_out_figures.hpp"
#include "suit_accuracy.hpp"
#include "suitkf/edit/clip_axis_fit.hpp"
#include "suitkf/evaluation/accuracy_input.hpp"
#include "suitkf/evaluation/leave_one_subject_out.hpp"

namespace suitkf::evaluation {
namespace {

// Six subjects: 2 (walk, run, jump, punches, bends), 3, 5, 6, 7 and 8 (data/mocap/README.md).
const char* const kClips[] = {"02_01", "02_03", "02_04", "02_05", "02_06",
                              "03_01", "05_01", "06_01", "07_01", "08_02"};
// --quick: two subjects, so that the held-out choice has another subject to learn from.
const char* const kQuickClips[] = {"02_01", "07_01"};

std::vector<std::string> joint_names(const bvh::Clip& c) {
  std::vector<std::string> out;
  for (const bvh::Joint& j : c.joints) out.push_back(j.name);
  return out;
}

// Every setting over every clip at one noise level, one ClipSums per clip. Every filter gets the
// whole file (the T-pose frame 0 too); its output is measured from frame 1 on.
bool run_grid(const std::vector<ClipCase>& clips, const NoiseLevel& noise, uint64_t seed,
              const std::vector<FilterSetting>& grid, std::vector<ClipSums>* per_clip,
              AccuracySums* truth_sums, std::string* error) {
  per_clip->clear();
  for (size_t c = 0; c < clips.size(); ++c) {
    const ClipCase& cc = clips[c];
    const std::vector<std::string> names = joint_names(cc.truth);
    const std::vector<JointSpec> joints = model_joints(*cc.model);
    const double rate = 1.0 / cc.truth.frame_time_s;
    const baselines::OrientationTrack noisy = noisy_input(cc.input, noise, seed + c);
    const metrics::QuatSeq input_local = local_rotations(drop_leading_frames(noisy, 1), cc.parents);
    // Our filter finds foot contacts in its input, as suitkf edit --contact auto does, and fits
    // the joints' axes to it.
    const bvh::Clip input_clip = clip_from_track(cc.input, noisy, cc.parents);
    const edit::ClipContacts contacts = edit::detect_clip_contacts(input_clip, edit::ClipUnits{});
    const edit::ClipConstraintDefaults fitted =
        edit::clip_constraint_defaults(input_clip, edit::ClipUnits{});
    BodyModel<kMaxSegments> fitted_model;
    if (edit::body_model_from_clip(cc.truth, edit::ClipUnits{}, &fitted_model, fitted.joints) !=
        Status::kOk) {
      *error = cc.name + ": the fitted joints make no valid body model";
      return false;
    }
    const ClipModels models{cc.model.get(), &fitted_model, fitted.settings};
    truth_sums->add(measure(cc.truth_local, &cc.truth_local, names, joints, rate, &cc.truth,
                            &cc.contacts, nullptr, &cc.truth_glitch));
    ClipSums sums;
    sums.clip = cc.name;
    sums.subject = cc.subject;
    sums.settings.resize(grid.size());
    for (size_t s = 0; s < grid.size(); ++s) {
      baselines::OrientationTrack out;
      const Status st = grid[s].make(models, contacts)->run(noisy, &out);
      if (st != Status::kOk) {
        *error = std::string(family_name(grid[s].family)) + " on " + cc.name + ": " + to_string(st);
        return false;
      }
      out = drop_leading_frames(out, 1);
      const bvh::Clip out_clip = clip_from_track(cc.truth, out, cc.parents);
      sums.settings[s] = measure(local_rotations(out, cc.parents), &cc.truth_local, names, joints,
                                 rate, &out_clip, &cc.contacts, &input_local, &cc.truth_glitch);
    }
    per_clip->push_back(std::move(sums));
  }
  return true;
}

ResultRow row(const std::string& filter, const std::string& params, bool causal,
              const AccuracyFigures& f) {
  ResultRow r;
  r.filter = filter, r.params = params, r.causal = causal, r.fig = f;
  return r;
}

// A family's figures at `jitter`, read off its front (or marked unavailable).
ResultRow at(const Curve& c, double jitter, const std::string& suffix) {
  ResultRow r = row(c.filter + suffix, "", c.causal, AccuracyFigures{});
  std::string between;
  r.available = at_jitter(c.front, jitter, &r.fig, &between);
  r.params = r.available ? "interpolated: " + between : "outside the grid";
  if (!r.available)
    for (double& e : r.fig.error_deg) e = std::numeric_limits<double>::quiet_NaN();
  return r;
}

double gain_pct(double ours, double theirs) { return 100.0 * (1.0 - ours / theirs); }

void assemble(const std::vector<FilterSetting>& grid, const std::vector<AccuracySums>& sums,
              const AccuracySums& truth, NoiseResult* out, SuitPicks* picks) {
  std::map<Family, Curve> curves;
  AccuracyFigures ours{}, smoother{}, unconstrained{}, raw{}, authors{}, shipped{}, gyro{};
  AccuracyFigures sample_only{}, parent_estimate{}, gyro_unconstrained{}, table_in_filter{};
  std::string sample_params, estimate_params, gyro_params;
  std::string ours_params, shipped_params;
  bool has_gyro = false, has_sample_only = false;
  for (size_t s = 0; s < grid.size(); ++s) {
    const AccuracyFigures f = summarize(sums[s]);
    Curve& c = curves[grid[s].family];
    c.filter = family_name(grid[s].family);
    c.causal = grid[s].family != Family::kButterworth && grid[s].family != Family::kOursSmoother;
    c.points.push_back(GridPoint{grid[s].params, f, int(s)});
    if (grid[s].family == Family::kOurs && grid[s].is_default)
      ours = f, ours_params = grid[s].params;
    if (grid[s].family == Family::kOursShipped) shipped = f, shipped_params = grid[s].params;
    if (grid[s].family == Family::kOursGyro && grid[s].is_default)
      gyro = f, gyro_params = grid[s].params + ", gyro", has_gyro = true;
    if (grid[s].family == Family::kOursGyroUnconstrained) gyro_unconstrained = f;
    if (grid[s].family == Family::kOursSmoother && grid[s].is_default) smoother = f;
    if (grid[s].family == Family::kOursUnconstrained) unconstrained = f;
    if (grid[s].family == Family::kOursTableInFilter) table_in_filter = f;
    if (grid[s].family == Family::kOursSampleOnly)
      sample_only = f, sample_params = grid[s].params, has_sample_only = true;
    if (grid[s].family == Family::kOursParentEstimate)
      parent_estimate = f, estimate_params = grid[s].params;
    if (grid[s].family == Family::kRaw) raw = f;
    if (grid[s].family == Family::kOneEuroAuthors) authors = f;
  }
  for (auto& [family, c] : curves) c.front = pareto_front(c.points);
  out->causal_jitter = ours.jitter_deg_s2;
  out->smoother_jitter = smoother.jitter_deg_s2;
  const Curve &oe = curves[Family::kOneEuro], &sl = curves[Family::kSlerp],
              &bw = curves[Family::kButterworth];
  std::vector<ResultRow>& r = out->rows;
  r.push_back(row("clean clip (the truth)", "-", true, summarize(truth)));
  r.push_back(row("raw input", "-", true, raw));
  r.push_back(
      row("One Euro, authors' start", "min_cutoff 1 Hz, beta 0, d_cutoff 1 Hz", true, authors));
  const ResultRow oe_causal = at(oe, ours.jitter_deg_s2, " @ our causal jitter");
  r.push_back(oe_causal);
  r.push_back(
      row("One Euro, lowest error on the grid", oe.front.back().params, true, oe.front.back().fig));
  r.push_back(at(sl, ours.jitter_deg_s2, " @ our causal jitter"));
  r.push_back(row("ours, constraints off", ours_params, true, unconstrained));
  r.push_back(row("ours, causal (from the noise)",
                  ours_params + ", constraints as suitkf edit, contact auto", true, ours));
  r.push_back(row(family_name(Family::kOursTableInFilter), ours_params, true, table_in_filter));
  // The reference ablations, each against One Euro at its own jitter.
  const ResultRow oe_sample = at(oe, sample_only.jitter_deg_s2, " @ the no-blend row's jitter");
  if (has_sample_only) {  // with the joints' noise the parent's sample alone is the main row
    r.push_back(oe_sample);
    r.push_back(row(family_name(Family::kOursSampleOnly), sample_params, true, sample_only));
  }
  const ResultRow oe_estimate = at(oe, parent_estimate.jitter_deg_s2, " @ the paper row's jitter");
  r.push_back(oe_estimate);
  r.push_back(
      row(family_name(Family::kOursParentEstimate), estimate_params, true, parent_estimate));
  const ResultRow oe_shipped = at(oe, shipped.jitter_deg_s2, " @ the shipped defaults' jitter");
  r.push_back(oe_shipped);
  r.push_back(row("ours, causal, shipped defaults", shipped_params, true, shipped));
  // The gyro row: One Euro, SLERP and the Butterworth have no input for a rate.
  ResultRow oe_gyro = row("One Euro @ our gyro row's jitter", "", true, AccuracyFigures{});
  if (has_gyro) {
    oe_gyro = at(oe, gyro.jitter_deg_s2, " @ our gyro row's jitter");
    r.push_back(oe_gyro);
    r.push_back(row("ours, causal, with the sensors' gyro", gyro_params, true, gyro));
    r.push_back(
        row(family_name(Family::kOursGyroUnconstrained), gyro_params, true, gyro_unconstrained));
  } else {
    for (double& e : gyro.error_deg) e = std::numeric_limits<double>::quiet_NaN();
    gyro.jitter_deg_s2 = std::numeric_limits<double>::quiet_NaN();
  }
  const ResultRow oe_offline = at(oe, smoother.jitter_deg_s2, " @ our smoother's jitter");
  r.push_back(oe_offline);
  r.push_back(at(sl, smoother.jitter_deg_s2, " @ our smoother's jitter"));
  r.push_back(at(bw, smoother.jitter_deg_s2, " @ our smoother's jitter"));
  r.push_back(row("Butterworth, lowest error on the grid", bw.front.back().params, false,
                  bw.front.back().fig));
  r.push_back(row("ours, RTS smoother (from the noise)", ours_params, false, smoother));
  out->causal_vs_one_euro_pct = gain_pct(ours.error_deg[kAll], oe_causal.fig.error_deg[kAll]);
  out->gyro_jitter = gyro.jitter_deg_s2;
  out->shipped_jitter = shipped.jitter_deg_s2;
  out->gyro_vs_one_euro_pct = gain_pct(gyro.error_deg[kAll], oe_gyro.fig.error_deg[kAll]);
  out->shipped_vs_one_euro_pct = gain_pct(shipped.error_deg[kAll], oe_shipped.fig.error_deg[kAll]);
  out->sample_only_vs_one_euro_pct =
      gain_pct(sample_only.error_deg[kAll], oe_sample.fig.error_deg[kAll]);
  out->parent_estimate_vs_one_euro_pct =
      gain_pct(parent_estimate.error_deg[kAll], oe_estimate.fig.error_deg[kAll]);
  out->smoother_vs_one_euro_pct =
      gain_pct(smoother.error_deg[kAll], oe_offline.fig.error_deg[kAll]);
  // The DOF goal against every baseline row (not ours, not the truth).
  double lowest = std::numeric_limits<double>::infinity();
  for (const ResultRow& x : r)
    if (x.available && x.filter.rfind("ours", 0) != 0 && x.filter.rfind("clean", 0) != 0)
      lowest = std::min(lowest, x.fig.dof_deg);
  out->dof_vs_baselines_pct = gain_pct(ours.dof_deg, lowest);
  out->smoother_dof_vs_baselines_pct = gain_pct(smoother.dof_deg, lowest);
  for (auto& [family, c] : curves) out->curves.push_back(c);
  if (picks != nullptr) {
    // Concrete settings for the suit recording, where ours runs with the shipped defaults: the
    // grid points nearest their jitter (the Butterworth: nearest our smoother's).
    picks->one_euro = grid[nearest_in_jitter(oe.front, shipped.jitter_deg_s2)->id];
    picks->slerp = grid[nearest_in_jitter(sl.front, shipped.jitter_deg_s2)->id];
    picks->butterworth = grid[nearest_in_jitter(bw.front, smoother.jitter_deg_s2)->id];
  }
}

}  // namespace

bool run_accuracy(const AccuracyOptions& o, AccuracyReport* report, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  *report = AccuracyReport{};
  std::vector<ClipCase> clips;
  std::vector<std::string> names(std::begin(kClips), std::end(kClips));
  if (o.quick) names.assign(std::begin(kQuickClips), std::end(kQuickClips));
  for (const std::string& name : names) {
    clips.emplace_back();
    if (!load_clip_case(o.data_dir, name, &clips.back(), error)) return false;
    report->clips.push_back(name);
    report->frames += clips.back().truth.frame_count;
    for (uint8_t g : clips.back().truth_glitch) report->glitch_joint_frames += g;
  }
  SuitPicks picks;
  std::vector<FilterSetting> suit_grid;
  bool first = true;
  for (const NoiseLevel& noise : default_noise_levels()) {
    const bool joint_noise = noise.model == NoiseModel::kJointLocal;
    const std::vector<FilterSetting> grid = filter_grid(
        noise.noise_deg, noise.params.gyro_noise_rad_s, o.uncertainty_factor, joint_noise);
    if (first) suit_grid = grid;
    std::vector<ClipSums> per_clip;
    AccuracySums truth;
    if (!run_grid(clips, noise, o.seed, grid, &per_clip, &truth, error)) return false;
    NoiseResult n;
    n.noise = noise.name;
    const std::vector<AccuracySums> sums =
        pool_clips(per_clip, [](const ClipSums&) { return true; });
    assemble(grid, sums, truth, &n, first ? &picks : nullptr);
    n.held_out = held_out_figures(grid, per_clip, joint_names(clips.front().truth));
    report->noise.push_back(std::move(n));
    first = false;
  }
  if (!run_suit_accuracy(o.data_dir, suit_grid, picks, o.quick, &report->suit, &report->suit_frames,
                         error))
    return false;
  report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace suitkf::evaluation
