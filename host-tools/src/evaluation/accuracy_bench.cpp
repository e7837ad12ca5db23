#include "suitkf/evaluation/accuracy_bench.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "filter_grid.hpp"
#include "suit_accuracy.hpp"
#include "suitkf/evaluation/accuracy_input.hpp"

namespace suitkf::evaluation {
namespace {

const char* const kClips[] = {"02_01", "02_03", "02_04", "02_05", "02_06", "07_01"};

std::vector<std::string> joint_names(const bvh::Clip& c) {
  std::vector<std::string> out;
  for (const bvh::Joint& j : c.joints) out.push_back(j.name);
  return out;
}

// Every setting over every clip at one noise level, pooled per setting.
bool run_grid(const std::vector<ClipCase>& clips, const NoiseLevel& noise, uint64_t seed,
              const std::vector<FilterSetting>& grid, std::vector<AccuracySums>* sums,
              AccuracySums* truth_sums, std::string* error) {
  sums->assign(grid.size(), AccuracySums{});
  for (size_t c = 0; c < clips.size(); ++c) {
    const ClipCase& cc = clips[c];
    const std::vector<std::string> names = joint_names(cc.truth);
    const std::vector<JointSpec> joints = model_joints(*cc.model);
    const double rate = 1.0 / cc.truth.frame_time_s;
    const baselines::OrientationTrack noisy = noisy_track(cc.truth, noise.params, seed + c);
    // Our filter finds foot contacts in its input, as suitkf edit --contact auto does.
    const edit::ClipContacts contacts =
        edit::detect_clip_contacts(clip_from_track(cc.truth, noisy, cc.parents), edit::ClipUnits{});
    truth_sums->add(
        measure(cc.truth_local, &cc.truth_local, names, joints, rate, &cc.truth, &cc.contacts));
    for (size_t s = 0; s < grid.size(); ++s) {
      baselines::OrientationTrack out;
      const Status st = grid[s].make(cc.model.get(), contacts)->run(noisy, &out);
      if (st != Status::kOk) {
        *error = std::string(family_name(grid[s].family)) + " on " + cc.name + ": " + to_string(st);
        return false;
      }
      const bvh::Clip out_clip = clip_from_track(cc.truth, out, cc.parents);
      (*sums)[s].add(measure(local_rotations(out, cc.parents), &cc.truth_local, names, joints, rate,
                             &out_clip, &cc.contacts));
    }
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
  AccuracyFigures sample_only{}, parent_estimate{}, gyro_unconstrained{};
  std::string sample_params, estimate_params, gyro_params;
  std::string ours_params, shipped_params;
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
      gyro = f, gyro_params = grid[s].params + ", gyro";
    if (grid[s].family == Family::kOursGyroUnconstrained) gyro_unconstrained = f;
    if (grid[s].family == Family::kOursSmoother && grid[s].is_default) smoother = f;
    if (grid[s].family == Family::kOursUnconstrained) unconstrained = f;
    if (grid[s].family == Family::kOursSampleOnly) sample_only = f, sample_params = grid[s].params;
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
  r.push_back(row("ours, causal (from the noise)", ours_params + ", constraints, contact auto",
                  true, ours));
  // The reference ablations, each against One Euro at its own jitter.
  const ResultRow oe_sample = at(oe, sample_only.jitter_deg_s2, " @ the no-blend row's jitter");
  r.push_back(oe_sample);
  r.push_back(row(family_name(Family::kOursSampleOnly), sample_params, true, sample_only));
  const ResultRow oe_estimate = at(oe, parent_estimate.jitter_deg_s2, " @ the paper row's jitter");
  r.push_back(oe_estimate);
  r.push_back(
      row(family_name(Family::kOursParentEstimate), estimate_params, true, parent_estimate));
  const ResultRow oe_shipped = at(oe, shipped.jitter_deg_s2, " @ the shipped defaults' jitter");
  r.push_back(oe_shipped);
  r.push_back(row("ours, causal, shipped defaults", shipped_params, true, shipped));
  // The gyro row: One Euro, SLERP and the Butterworth have no input for a rate.
  const ResultRow oe_gyro = at(oe, gyro.jitter_deg_s2, " @ our gyro row's jitter");
  r.push_back(oe_gyro);
  r.push_back(row("ours, causal, with the sensors' gyro", gyro_params, true, gyro));
  r.push_back(
      row(family_name(Family::kOursGyroUnconstrained), gyro_params, true, gyro_unconstrained));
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
  for (const char* name : kClips) {
    if (o.quick && std::string(name) != "02_01") continue;
    clips.emplace_back();
    if (!load_clip_case(o.data_dir, name, &clips.back(), error)) return false;
    report->clips.push_back(name);
    report->frames += clips.back().truth.frame_count;
  }
  SuitPicks picks;
  std::vector<FilterSetting> suit_grid;
  bool first = true;
  for (const NoiseLevel& noise : default_noise_levels()) {
    const std::vector<FilterSetting> grid =
        filter_grid(noise.params.noise_deg, noise.params.gyro_noise_rad_s, o.uncertainty_factor);
    if (first) suit_grid = grid;
    std::vector<AccuracySums> sums;
    AccuracySums truth;
    if (!run_grid(clips, noise, o.seed, grid, &sums, &truth, error)) return false;
    NoiseResult n;
    n.noise = noise.name;
    assemble(grid, sums, truth, &n, first ? &picks : nullptr);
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
