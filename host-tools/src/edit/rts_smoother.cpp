#include "suitkf/edit/rts_smoother.hpp"

#include <Eigen/Cholesky>
#include <memory>

#include "suitkf/estimator/output_constraints.hpp"

namespace suitkf::edit {
namespace {

using Mat7d = Mat7<double>;
using Vec7d = Vec7<double>;

struct ForwardStep {
  bool initialized = false;
  Vec7d x;
  Mat7d p;
  double noise_factor = 1;  // on the rate's process noise, in the predict that follows
};

// The model's prediction from a filtered state: x(-) = f(x(+)), P(-) = F P F^T + Q, and F.
struct Prediction {
  Vec7d x;
  Mat7d p;
  Mat7d f;
};

Prediction predict(const ForwardStep& s, const RotationNoise<double>& noise, double dt) {
  Vec3<double> rate = s.x.tail<3>();
  const double max = kMaxRotationPerStepRad / dt;  // the filter's clamp
  if (rate.squaredNorm() > max * max) rate *= max / rate.norm();
  Prediction out;
  out.f = rotation_transition_jacobian<double>(s.x.head<4>(), rate, dt);
  Quat<double> q;
  rotation_transition<double>(s.x.head<4>(), rate, dt, &q);
  out.x << q, rate;
  out.p = out.f * s.p * out.f.transpose();
  for (int i = 0; i < 4; ++i) out.p(i, i) += noise.process_quat;
  for (int i = 4; i < 7; ++i) out.p(i, i) += noise.process_rate * s.noise_factor;
  return out;
}

// x_s(t) = x(+)(t) + C (x_s(t+1) - x(-)(t+1)), C = P(+)(t) F^T P(-)(t+1)^-1 (a Cholesky solve);
// with `covariances`, also P_s(t) = P(+)(t) + C (P_s(t+1) - P(-)(t+1)) C^T (for the constraints on
// the output, which weigh the smoothed estimate by its covariance).
void smooth_backward(const std::vector<ForwardStep>& forward, const RotationNoise<double>& noise,
                     double dt, std::vector<Vec7d>* smoothed,
                     std::vector<Mat7d>* covariances = nullptr) {
  const int frames = static_cast<int>(forward.size());
  smoothed->assign(frames, Vec7d::Zero());
  if (covariances != nullptr) covariances->assign(frames, Mat7d::Zero());
  if (frames == 0) return;
  (*smoothed)[frames - 1] = forward[frames - 1].x;
  if (covariances != nullptr) (*covariances)[frames - 1] = forward[frames - 1].p;
  for (int t = frames - 2; t >= 0; --t) {
    if (!forward[t].initialized || !forward[t + 1].initialized) {
      (*smoothed)[t] = forward[t].x;
      if (covariances != nullptr) (*covariances)[t] = forward[t].p;
      continue;
    }
    const Prediction next = predict(forward[t], noise, dt);
    const Eigen::LDLT<Mat7d> ldlt(next.p);
    const Mat7d gain = ldlt.solve(next.f * forward[t].p).transpose();
    Vec7d delta = (*smoothed)[t + 1] - next.x;
    Vec7d x = forward[t].x + gain * delta;
    x.head<4>() = normalized<double>(x.head<4>());
    (*smoothed)[t] = x;
    if (covariances != nullptr) {
      const Mat7d p = forward[t].p + gain * ((*covariances)[t + 1] - next.p) * gain.transpose();
      (*covariances)[t] = (p + p.transpose()) / 2;
    }
  }
}

}  // namespace

Status smooth_sequence(const BodyModel<kMaxSegments>& model, const FilterSettings& settings,
                       ConstraintTable<double, kMaxSegments>* constraints,
                       const std::vector<FrameInput<double, kMaxSegments>>& frames,
                       const std::vector<float>& frame_uncertainty, ClipRun* out) {
  auto filter = std::make_unique<SkeletonFilter<double, kMaxSegments>>();
  const Status st = filter->configure(&model, settings, constraints);
  if (st != Status::kOk) return st;
  const int n = model.count, frame_count = static_cast<int>(frames.size());
  const double dt = filter->period_s();
  out->joint_count = n;
  out->q_parent_segment.assign(size_t(frame_count) * n, quat_identity<double>());
  out->q_world_segment.assign(size_t(frame_count) * n, quat_identity<double>());
  out->root_position_m.assign(frame_count, Vec3<double>::Zero());
  std::vector<Vec3<double>> rate_world(size_t(frame_count) * n, Vec3<double>::Zero());
  // With the constraints on the output (FilterSettings::constraint_stage) the smoothed states run
  // unconstrained and are the children's references, as in the causal filter; what is published
  // is each smoothed posterior after its joint's rows (output_constraints.hpp).
  const bool on_output =
      constraints != nullptr && settings.constraint_stage == ConstraintStage::kOnOutput;
  std::vector<Quat<double>> state_world(on_output ? size_t(frame_count) * n : 0);
  std::vector<Quat<double>>& reference_world = on_output ? state_world : out->q_world_segment;

  std::vector<ForwardStep> forward(frame_count);
  std::vector<Vec7d> smoothed;
  std::vector<Mat7d> smoothed_p;
  for (int i = 0; i < n; ++i) {
    const int parent = model.segments[i].parent;
    for (int t = 0; t < frame_count; ++t) {
      if (t < int(frame_uncertainty.size()))
        filter->set_measurement_uncertainty(i, frame_uncertainty[t]);
      const size_t pi = size_t(t) * n + size_t(parent < 0 ? 0 : parent);
      filter->step_segment_with_parent(i, frames[t].sensors[i],
                                       parent < 0 ? quat_identity<double>() : reference_world[pi],
                                       parent < 0 ? Vec3<double>::Zero() : rate_world[pi]);
      forward[t] = ForwardStep{filter->report(i).initialized, filter->rotation_filter(i).state(),
                               filter->rotation_filter(i).covariance(),
                               filter->next_process_noise_factor(i)};
    }
    const bool project =
        on_output && has_output_rows(constraints->axes[i], constraints->weights[i]);
    smooth_backward(forward, filter->rotation_noise(), dt, &smoothed,
                    project ? &smoothed_p : nullptr);
    ConstraintAdaptation<double> adaptation;
    for (int t = 0; t < frame_count; ++t) {
      const size_t k = size_t(t) * n + size_t(i);
      const Quat<double> q = smoothed[t].head<4>();
      const Vec3<double> rate = smoothed[t].tail<3>();
      const Quat<double> published =
          project && forward[t].initialized
              ? constrained_output<double>(q, smoothed_p[t].topLeftCorner<4, 4>(),
                                           constraints->axes[i], constraints->weights[i], dt,
                                           &adaptation)
              : q;
      out->q_parent_segment[k] = published;
      if (parent < 0) {
        out->q_world_segment[k] = published;
        if (on_output) state_world[k] = q;
        rate_world[k] = rate;
      } else {
        const size_t pk = size_t(t) * n + size_t(parent);
        out->q_world_segment[k] = multiply(out->q_world_segment[pk], published);
        if (on_output) state_world[k] = multiply(state_world[pk], q);
        rate_world[k] = rate + rotate_inverse(q, rate_world[pk]);
      }
    }
  }

  // The root translation, forward with the measured positions and the contacts on the smoothed
  // rotations, then backward (F_T = [[I, dt I], [0, I]]).
  const double process_position = settings.process_noise_position;
  const double process_velocity =
      double(settings.process_noise_velocity) * settings.rate_hz * settings.rate_hz;
  const double position_variance = settings.position_uncertainty_m2;
  TranslationFilter<double> translation;
  std::vector<Vec6<double>> xs(frame_count);
  std::vector<Mat6<double>> ps(frame_count);
  bool started = false;
  if (constraints != nullptr)
    for (bool& a : constraints->anchored) a = false;
  for (int t = 0; t < frame_count; ++t) {
    const FrameInput<double, kMaxSegments>& in = frames[t];
    if (started) translation.predict(process_position, process_velocity, dt);
    if (in.has_root_position) {
      if (!started) {
        translation.reset(in.root_position_m, position_variance, process_velocity);
        started = true;
      } else {
        translation.update_position(in.root_position_m, position_variance);
      }
    }
    if (constraints != nullptr && started)
      apply_contacts(model, &out->q_world_segment[size_t(t) * n], in.contacts, constraints,
                     &translation);
    xs[t] = translation.state();
    ps[t] = translation.covariance();
  }
  Mat6<double> f = Mat6<double>::Identity();
  f.topRightCorner<3, 3>() = Mat3<double>::Identity() * dt;
  Mat6<double> q = Mat6<double>::Zero();
  q.topLeftCorner<3, 3>() = Mat3<double>::Identity() * process_position;
  q.bottomRightCorner<3, 3>() = Mat3<double>::Identity() * process_velocity;
  Vec6<double> next_smoothed = frame_count > 0 ? xs[frame_count - 1] : Vec6<double>::Zero();
  for (int t = frame_count - 1; t >= 0; --t) {
    if (t < frame_count - 1) {
      const Mat6<double> p_pred = f * ps[t] * f.transpose() + q;
      const Mat6<double> gain = Eigen::LDLT<Mat6<double>>(p_pred).solve(f * ps[t]).transpose();
      next_smoothed = xs[t] + gain * (next_smoothed - f * xs[t]);
    }
    out->root_position_m[t] = next_smoothed.head<3>();
  }
  return Status::kOk;
}

}  // namespace suitkf::edit
